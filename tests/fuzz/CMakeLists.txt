# libFuzzer targets (MCOP_FUZZ=ON, clang, with MCOP_SANITIZE=ON: ASan + UBSan find what the
# inputs break). Each stops at parse and build — nothing is solved — so it runs fast. ctest runs
# each briefly (fuzz.NAME, label fuzz): first the structural extremes of extremes.py one by one,
# then MCOP_FUZZ_SECONDS of fuzzing from the kept corpus (corpus/NAME) and the seeds from assets/
# and lessons/, with the dictionary of its format. tests/fuzz/README.md says how to run them longer.
set(MCOP_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzzer runs under ctest")
find_package(Python3 REQUIRED COMPONENTS Interpreter)

function(mcop_fuzzer name)
  cmake_parse_arguments(F "" "DICT" "LIBS;SEEDS" ${ARGN})
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE MCOP_SOURCE_DIR="${MCOP_SOURCE_DIR}")
  add_test(NAME fuzz.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.py
                   --fuzzer $<TARGET_FILE:fuzz_${name}> --name ${name} --seconds ${MCOP_FUZZ_SECONDS}
                   --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   --dict ${CMAKE_CURRENT_SOURCE_DIR}/${F_DICT}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work/${name}
                   --seeds ${F_SEEDS}
           WORKING_DIRECTORY ${MCOP_SOURCE_DIR})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 900)
endfunction()

mcop_fuzzer(urdf DICT urdf.dict LIBS mcop SEEDS "assets/robots/*.urdf")
mcop_fuzzer(srdf DICT urdf.dict LIBS mcop SEEDS "assets/robots/*.srdf")
mcop_fuzzer(problem DICT yaml.dict LIBS mcop_problem SEEDS "assets/problems/*.yaml" "lessons/*/*.yaml")
mcop_fuzzer(lesson DICT yaml.dict LIBS mcop_problem SEEDS "lessons/*/lesson.yaml")
if(TARGET sandbox_core)
  mcop_fuzzer(http DICT json.dict LIBS sandbox_core SEEDS "tests/fuzz/corpus/http/*")
  mcop_fuzzer(cli DICT cli.dict LIBS sandbox_core SEEDS "tests/fuzz/corpus/cli/*")
endif()
