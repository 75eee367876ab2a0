# Google Benchmark programs (DESIGN.md convention 13: benchmarks are not tests). See README.md.
find_package(benchmark REQUIRED)

add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE mcop mcop_problem benchmark::benchmark)

# The flags the program was compiled with, printed beside the results: the anchor figures in
# ../shared/ANCHORS.md were measured with the default Release flags, and like must be compared
# with like. (add_compile_options such as -Wall do not change code generation and are left out.)
if(CMAKE_BUILD_TYPE)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" MCOP_BENCH_BUILD_TYPE)
  set(MCOP_BENCH_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${MCOP_BENCH_BUILD_TYPE}}")
else()
  set(MCOP_BENCH_FLAGS "${CMAKE_CXX_FLAGS} (multi-config generator: see the configuration's flags)")
endif()
if(MCOP_NATIVE)
  string(APPEND MCOP_BENCH_FLAGS " -march=native (MCOP_NATIVE: compare with this build only)")
endif()
string(STRIP "${MCOP_BENCH_FLAGS}" MCOP_BENCH_FLAGS)
set(MCOP_BENCH_FLAGS
  "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_BUILD_TYPE}: ${MCOP_BENCH_FLAGS}")

target_compile_definitions(bench_dynamics PRIVATE
  MCOP_SOURCE_DIR="${MCOP_SOURCE_DIR}"
  MCOP_SHARED_DIR="${MCOP_SHARED_DIR}"
  MCOP_CXX_FLAGS="${MCOP_BENCH_FLAGS}")

# One quick smoke run, only to prove the program starts, loads its robots and times one
# benchmark; the timings themselves are never checked. benchmark 1.7.1 takes a plain number of
# seconds for --benchmark_min_time.
if(EXISTS "${MCOP_SHARED_DIR}/robots")
  set(MCOP_BENCH_SMOKE_FILTER "RNEA/solo12")
else()
  set(MCOP_BENCH_SMOKE_FILTER "RNEA/quadruped")
endif()
add_test(NAME bench_dynamics_smoke
  COMMAND bench_dynamics --benchmark_filter=${MCOP_BENCH_SMOKE_FILTER} --benchmark_min_time=0.01)
set_tests_properties(bench_dynamics_smoke PROPERTIES TIMEOUT 120)

# bench_server: streaming overhead of `sandbox serve` (solve time with 0 vs 4 SSE clients, and the
# delay from an iteration's end to its event at a client). It starts the sandbox executable.
if(TARGET sandbox)
  pkg_check_modules(BENCH_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(Threads REQUIRED)
  add_executable(bench_server bench_server.cpp)
  target_link_libraries(bench_server PRIVATE benchmark::benchmark PkgConfig::BENCH_HTTPLIB
                        nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(bench_server PRIVATE MCOP_SOURCE_DIR="${MCOP_SOURCE_DIR}"
                             MCOP_SANDBOX_BIN="$<TARGET_FILE:sandbox>")
  add_dependencies(bench_server sandbox)
  add_test(NAME bench_server_smoke
    COMMAND bench_server --benchmark_filter=BM_SolvePendulum/4 --benchmark_min_time=0.01)
  set_tests_properties(bench_server_smoke PROPERTIES TIMEOUT 120)
endif()
