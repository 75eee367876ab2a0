# The `sandbox` executable: headless CLI (inspect, solve, list, run) and the HTTP server (serve).
find_package(nlohmann_json 3 REQUIRED)
# Debian's cpp-httplib is a compiled library (not header-only): link it through pkg-config.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
# Everything but main() is the static library sandbox_core, which the fuzzers (tests/fuzz) link
# too: they drive the real CLI parsers and HTTP handlers.
file(GLOB SANDBOX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SANDBOX_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(sandbox_core STATIC ${SANDBOX_SOURCES})
target_include_directories(sandbox_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sandbox_core PUBLIC mcop mcop_problem mcop_box2d nlohmann_json::nlohmann_json
                      PkgConfig::HTTPLIB Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(sandbox_core PRIVATE MCOP_SOURCE_DIR="${MCOP_SOURCE_DIR}"
                           MCOP_BINARY_DIR="${PROJECT_BINARY_DIR}" MCOP_VERSION="${PROJECT_VERSION}")
add_executable(sandbox ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(sandbox PRIVATE sandbox_core)
target_compile_definitions(sandbox PRIVATE MCOP_SOURCE_DIR="${MCOP_SOURCE_DIR}"
                           MCOP_BINARY_DIR="${PROJECT_BINARY_DIR}" MCOP_VERSION="${PROJECT_VERSION}")
install(TARGETS sandbox RUNTIME DESTINATION bin)
# What `sandbox serve` finds next to an installed executable: PREFIX/share/mcop/{lessons,assets,web}.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lessons ${PROJECT_SOURCE_DIR}/assets DESTINATION share/mcop)
install(DIRECTORY ${PROJECT_BINARY_DIR}/web/ DESTINATION share/mcop/web OPTIONAL)
