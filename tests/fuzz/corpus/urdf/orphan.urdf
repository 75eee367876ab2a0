<robot name="m"><link name="base"/><joint name="j" type="continuous"><parent link="nowhere"/><child link="base"/></joint></robot>
