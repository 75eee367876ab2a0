#!/usr/bin/env python3
"""Runs one libFuzzer target briefly, as ctest's fuzz.NAME does (tests/fuzz/CMakeLists.txt).

1. The structural extremes of this input format (written here, see `extremes`) are run one by one:
   nesting far beyond the parsers' depth limit, a kinematic chain beyond the model-size limit, one
   element with tens of thousands of attributes, numbers of 1e308 and NaN, very long names.
2. Then the fuzzer runs for --seconds from a fresh working corpus: the kept corpus (tests/fuzz/
   corpus/NAME, committed) plus the seeds (files of assets/ and lessons/ matched by --seeds), with
   the format's dictionary. New inputs it finds stay in the working corpus (build tree); copy the
   interesting ones to corpus/NAME to keep them.
Exit status: the fuzzer's (non-zero when it found a crash, a leak, a sanitizer report or a timeout;
the reproducer is in --work, named crash-* / leak-* / timeout-*, and printed here).
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys

MAX_LEN = 65536


def deep_yaml(levels):
    return "robot: " + "[" * levels + "]" * levels + "\n"


def chain_urdf(links):
    out = ['<robot name="chain">']
    for i in range(links):
        out.append(f'<link name="l{i}"><inertial><mass value="1"/>'
                   f'<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>')
        if i:
            out.append(f'<joint name="j{i}" type="revolute"><parent link="l{i-1}"/><child link="l{i}"/>'
                       f'<axis xyz="0 0 1"/><limit effort="1" velocity="1" lower="-1" upper="1"/></joint>')
    out.append("</robot>")
    return "\n".join(out)


def extremes(name):
    """Inputs at the structural extremes of each format: {file name: bytes}."""
    big = "9" * 400
    if name == "urdf":
        attrs = " ".join(f'a{i}="{i}"' for i in range(50000))
        return {
            "chain_1500.urdf": chain_urdf(1500),
            "attributes_50000.urdf": f'<robot name="r"><link name="l" {attrs}/></robot>',
            "nested_20000.urdf": '<robot name="r">' + "<a>" * 20000 + "</a>" * 20000 + "</robot>",
            "huge_numbers.urdf": chain_urdf(3).replace('value="1"', f'value="{big}"').replace('"0.01"', '"1e308"'),
            "nan_mass.urdf": chain_urdf(3).replace('value="1"', 'value="nan"'),
            "zero_axis.urdf": chain_urdf(3).replace('xyz="0 0 1"', 'xyz="0 0 0"'),
            "long_name.urdf": chain_urdf(2).replace('name="l1"', 'name="' + "x" * 100000 + '"'),
        }
    if name == "srdf":
        return {
            "deep.srdf": '<robot name="arm7">' + "<group_state>" * 20000 + "</group_state>" * 20000 + "</robot>",
            "many_joints.srdf": '<robot name="arm7"><group_state name="p" group="all">' +
                                "".join(f'<joint name="j{i}" value="1"/>' for i in range(20000)) +
                                "</group_state></robot>",
            "huge_value.srdf": '<robot name="arm7"><group_state name="p" group="all"><joint name="joint1" value="' +
                               big + '"/></group_state></robot>',
        }
    if name in ("problem", "lesson"):
        return {
            "deep_flow.yaml": deep_yaml(200000),
            "deep_block.yaml": "".join("  " * i + f"k{i}:\n" for i in range(5000)) + "  " * 5000 + "v\n",
            "long_key.yaml": "x" * 500000 + ": 1\n",
            "index.yaml": "robot: {urdf: ../robots/arm7.urdf}\nhorizon: {knots: 10, dt: 0.01}\ncosts[99999999999999999999]: 1\n",
            "knots.yaml": "robot: {urdf: ../robots/arm7.urdf}\nhorizon: {knots: 99999999999, dt: 1e-300}\n",
            "numbers.yaml": "robot: {urdf: ../robots/arm7.urdf}\nhorizon: {knots: 10, dt: 0.01}\n"
                            "costs: [{type: state, weight: 1e308}, {type: control, weight: .nan}]\n",
            "devzero.yaml": "robot: {urdf: /dev/zero}\nhorizon: {knots: 10, dt: 0.01}\n",
        }
    if name == "http":
        deep = "[" * 500000 + "]" * 500000
        return {
            "deep_body": b"\x00" + b'{"lesson": ' + deep.encode()[:1000000] + b"}",
            "deep_params": b"\x01" + b'{"params": ' + ("{\"a\":" * 100000).encode() + b"1" + b"}" * 100000 + b"}",
            "big_number": b"\x00" + b'{"lesson": "02-backward-pass", "params": {"tip_weight": 1e308}}',
            "long_header": ("GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX: " + "a" * 200000 + "\r\n\r\n").encode(),
            "many_headers": ("GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n" +
                             "".join(f"X-{i}: {i}\r\n" for i in range(5000)) + "\r\n").encode(),
        }
    if name == "cli":
        return {
            "long_vector": b"\x00--urdf\x00assets/robots/arm7.urdf\x00--q\x00" + ",".join(["1e308"] * 10000).encode(),
            "many_flags": b"\x00" + b"\x00".join([b"--json"] * 60),
        }
    return {}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fuzzer", required=True)
    ap.add_argument("--name", required=True)
    ap.add_argument("--seconds", type=int, default=30)
    ap.add_argument("--corpus", required=True)
    ap.add_argument("--dict", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--seeds", nargs="*", default=[])
    a = ap.parse_args()

    shutil.rmtree(a.work, ignore_errors=True)
    corpus = os.path.join(a.work, "corpus")
    ext = os.path.join(a.work, "extremes")
    os.makedirs(corpus)
    os.makedirs(ext)
    n = 0
    for src in sorted(glob.glob(os.path.join(a.corpus, "*"))) + sorted(f for g in a.seeds for f in glob.glob(g)):
        if os.path.isfile(src):
            shutil.copy(src, os.path.join(corpus, f"{n:04d}-{os.path.basename(src)}"))
            n += 1
    files = []
    for fname, content in extremes(a.name).items():
        path = os.path.join(ext, fname)
        with open(path, "wb") as f:
            f.write(content.encode() if isinstance(content, str) else content)
        files.append(path)
    common = ["-rss_limit_mb=4096", "-timeout=30", f"-artifact_prefix={a.work}/"]
    print(f"fuzz.{a.name}: {n} seeds, {len(files)} structural extremes, {a.seconds} s", flush=True)
    if files:
        r = subprocess.run([a.fuzzer, *common, *files])
        if r.returncode != 0:
            print(f"fuzz.{a.name}: an extreme input failed (exit {r.returncode})", flush=True)
            return r.returncode
    r = subprocess.run([a.fuzzer, *common, f"-max_total_time={a.seconds}", f"-max_len={MAX_LEN}",
                        f"-dict={a.dict}", "-print_final_stats=1", corpus])
    if r.returncode != 0:
        for f in sorted(glob.glob(os.path.join(a.work, "crash-*")) + glob.glob(os.path.join(a.work, "leak-*")) +
                        glob.glob(os.path.join(a.work, "timeout-*"))):
            with open(f, "rb") as h:
                print(f"fuzz.{a.name}: reproducer {f}:\n{h.read(2000)!r}", flush=True)
    return r.returncode


if __name__ == "__main__":
    sys.exit(main())
