# mcop_add_python_cases(SCRIPT PREFIX LABEL TIMEOUT [SKIP_CODE n] ARGS ...)
# Registers one CTest test per case of a python test script (unittest cases listed by
# `SCRIPT --list`, ';'-separated), named PREFIX.CASE and run as `python3 SCRIPT ARGS... CASE`.
# Adding a test_* method needs only a re-configure (the script is a configure dependency).
function(mcop_add_python_cases script prefix label timeout)
  cmake_parse_arguments(PARSE_ARGV 4 A "" "SKIP_CODE" "ARGS")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${script})
  execute_process(COMMAND ${Python3_EXECUTABLE} ${script} --list
                  OUTPUT_VARIABLE cases RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR cases STREQUAL "")
    message(FATAL_ERROR "${script} --list failed (${rc})")
  endif()
  if(MCOP_SANITIZE)
    math(EXPR timeout "${timeout} * 4")  # the sanitizer build runs the same cases 2-4 times slower
  endif()
  foreach(case IN LISTS cases)
    add_test(NAME ${prefix}.${case} COMMAND ${Python3_EXECUTABLE} ${script} ${A_ARGS} ${case})
    set_tests_properties(${prefix}.${case} PROPERTIES TIMEOUT ${timeout} LABELS ${label})
    if(A_SKIP_CODE)
      set_tests_properties(${prefix}.${case} PROPERTIES SKIP_RETURN_CODE ${A_SKIP_CODE})
    endif()
  endforeach()
endfunction()
