# Server tests: server_test.py starts `sandbox serve --port 0` per case and drives sandbox/API.md
# over HTTP and SSE (python3, standard library only); one CTest test per case (server.CASE), the
# list read from the script (--list). load_test.py is the bounded load smoke run (server.load).
if(NOT TARGET sandbox)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the server tests are not registered")
  return()
endif()
set(MCOP_SERVER_TEST ${CMAKE_CURRENT_SOURCE_DIR}/server_test.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MCOP_SERVER_TEST})
execute_process(COMMAND ${Python3_EXECUTABLE} ${MCOP_SERVER_TEST} --list
                OUTPUT_VARIABLE MCOP_SERVER_CASES RESULT_VARIABLE MCOP_SERVER_LIST_RC)
if(NOT MCOP_SERVER_LIST_RC EQUAL 0 OR MCOP_SERVER_CASES STREQUAL "")
  message(FATAL_ERROR "server_test.py --list failed (${MCOP_SERVER_LIST_RC})")
endif()
foreach(case IN LISTS MCOP_SERVER_CASES)
  add_test(NAME server.${case}
           COMMAND ${Python3_EXECUTABLE} ${MCOP_SERVER_TEST} --sandbox $<TARGET_FILE:sandbox>
                   --source ${MCOP_SOURCE_DIR} ${case})
  set_tests_properties(server.${case} PROPERTIES TIMEOUT 180 LABELS server)
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/load_test.py)
  add_test(NAME server.load
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/load_test.py
                   --sandbox $<TARGET_FILE:sandbox> --source ${MCOP_SOURCE_DIR})
  set_tests_properties(server.load PROPERTIES TIMEOUT 300 LABELS "server;load")
endif()
