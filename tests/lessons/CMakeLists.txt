# Every lesson folder under lessons/ is run headless with `sandbox run ID` (the same code path as
# the server: mcop::problem::runStep); the test passes when every check of every step passes
# (exit 0). A new lesson folder needs only a re-configure.
if(NOT TARGET sandbox)
  return()
endif()
# A lesson runs within 120 s on 2 cores (issue 15); the timeout leaves room, four times more in the
# sanitizer build.
set(MCOP_LESSON_TIMEOUT 300)
if(MCOP_SANITIZE)
  set(MCOP_LESSON_TIMEOUT 1200)
endif()
file(GLOB MCOP_LESSON_FILES CONFIGURE_DEPENDS ${MCOP_SOURCE_DIR}/lessons/*/lesson.yaml)
foreach(file IN LISTS MCOP_LESSON_FILES)
  file(STRINGS ${file} id_line REGEX "^id:" LIMIT_COUNT 1)
  string(REGEX REPLACE "^id:[ \t]*([^ \t#]+).*" "\\1" id "${id_line}")
  if(id STREQUAL "")
    message(FATAL_ERROR "${file}: no top-level 'id:' line")
  endif()
  add_test(NAME lessons.${id} COMMAND $<TARGET_FILE:sandbox> run ${id}
           --lessons ${MCOP_SOURCE_DIR}/lessons)
  set_tests_properties(lessons.${id} PROPERTIES TIMEOUT ${MCOP_LESSON_TIMEOUT} LABELS lessons)
endforeach()
add_test(NAME lessons.list COMMAND $<TARGET_FILE:sandbox> list --lessons ${MCOP_SOURCE_DIR}/lessons)
set_tests_properties(lessons.list PROPERTIES TIMEOUT 60 LABELS lessons
                     FAIL_REGULAR_EXPRESSION "sandbox list: ")
# A check target that follows its parameter ({param: target} in 01-bellman's final_frame_near):
# the mass is asked to go to 2 m and the check measures the distance to 2 m, not to the default 1 m
# (it would fail, and `sandbox run` exit 1, if the target stayed at 1 m).
add_test(NAME lessons.01-bellman.target2
         COMMAND $<TARGET_FILE:sandbox> run 01-bellman --param target=2 --lessons ${MCOP_SOURCE_DIR}/lessons)
set_tests_properties(lessons.01-bellman.target2 PROPERTIES TIMEOUT 60 LABELS lessons)
