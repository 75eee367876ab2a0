# CLI tests of `sandbox inspect` and `sandbox solve` (python3, standard library only): the scripts
# run build/bin/sandbox as a subprocess, one CTest test per case (sandbox.inspect.CASE,
# sandbox.solve.CASE; see cmake/McopPythonCases.cmake). For inspect, exit code 77 (every selected
# case skipped: ../shared absent) shows as skipped.
if(NOT TARGET sandbox)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the sandbox CLI tests are not registered")
  return()
endif()
include(${PROJECT_SOURCE_DIR}/cmake/McopPythonCases.cmake)
mcop_add_python_cases(${CMAKE_CURRENT_SOURCE_DIR}/inspect_cli_test.py sandbox.inspect sandbox 120
  SKIP_CODE 77
  ARGS --sandbox $<TARGET_FILE:sandbox> --source ${MCOP_SOURCE_DIR} --shared ${MCOP_SHARED_DIR})
mcop_add_python_cases(${CMAKE_CURRENT_SOURCE_DIR}/solve_cli_test.py sandbox.solve sandbox 300
  ARGS --sandbox $<TARGET_FILE:sandbox> --source ${MCOP_SOURCE_DIR})
