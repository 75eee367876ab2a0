# Unit tests: one executable per module folder under tests/unit (tests/unit/<module>/*_test.cpp).
if(MCOP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)  # the reference files of ../shared are JSON
  include(GoogleTest)
  file(GLOB MCOP_TEST_MODULES LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
  foreach(dir ${MCOP_TEST_MODULES})
    if(IS_DIRECTORY ${dir})
      get_filename_component(module ${dir} NAME)
      file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*_test.cpp)
      if(srcs)
        add_executable(test_${module} ${srcs} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
        target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
        target_link_libraries(test_${module} PRIVATE mcop GTest::gtest GTest::gtest_main
          nlohmann_json::nlohmann_json)
        if(module STREQUAL "problem")
          target_link_libraries(test_problem PRIVATE mcop_problem mcop_box2d)
        endif()
        if(module STREQUAL "box2d")
          find_package(box2d 2.4 REQUIRED)
          target_link_libraries(test_box2d PRIVATE mcop_box2d mcop_problem box2d::box2d)
        endif()
        target_compile_definitions(test_${module} PRIVATE
          MCOP_SOURCE_DIR="${MCOP_SOURCE_DIR}" MCOP_SHARED_DIR="${MCOP_SHARED_DIR}")
        gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
      endif()
    endif()
  endforeach()
  add_subdirectory(sandbox)
  add_subdirectory(lessons)
  add_subdirectory(server)
endif()
if(MCOP_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The exported package: cmake --install, then find_package(mcop) from a separate project (not for
# sanitizer builds: the consumer would need the sanitizer runtime too).
if(MCOP_BUILD_TESTS AND NOT MCOP_SANITIZE)
  add_test(NAME install_find_package
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_find_package PROPERTIES TIMEOUT 300 LABELS install)
endif()
