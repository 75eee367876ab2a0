# Server tests: server_test.py starts `sandbox serve --port 0` per case and drives sandbox/API.md
# over HTTP and SSE (python3, standard library only); one CTest test per case (server.CASE, see
# cmake/McopPythonCases.cmake). load_test.py is the bounded load smoke run (server.load).
if(NOT TARGET sandbox)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the server tests are not registered")
  return()
endif()
include(${PROJECT_SOURCE_DIR}/cmake/McopPythonCases.cmake)
mcop_add_python_cases(${CMAKE_CURRENT_SOURCE_DIR}/server_test.py server server 180
  ARGS --sandbox $<TARGET_FILE:sandbox> --source ${MCOP_SOURCE_DIR})
add_test(NAME server.load
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/load_test.py
                 --sandbox $<TARGET_FILE:sandbox> --source ${MCOP_SOURCE_DIR})
set_tests_properties(server.load PROPERTIES TIMEOUT 300 LABELS "server;load")
# The soak run (issue 14): 6 000 + 20 000 random valid and invalid requests and vanishing
# streams; afterwards the server answers, its threads are back and its memory is steady (resident
# size and heap within 10 % of the warm-up's). Opt-in (-DMCOP_SOAK=ON): it takes 6 to 13 minutes
# on 2 cores, and a resident-size criterion wants a machine that is not running other tests.
option(MCOP_SOAK "Register the server soak run (server.soak)" OFF)
if(MCOP_SOAK)
  add_test(NAME server.soak
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/soak_test.py
                   --sandbox $<TARGET_FILE:sandbox> --source ${MCOP_SOURCE_DIR})
  set_tests_properties(server.soak PROPERTIES TIMEOUT 900 LABELS "server;soak")
endif()
