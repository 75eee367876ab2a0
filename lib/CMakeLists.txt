# The mcop core library: spatial algebra, Lie groups, multibody models, algorithms.
file(GLOB_RECURSE MCOP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mcop ${MCOP_SOURCES})
add_library(mcop::mcop ALIAS mcop)
target_include_directories(mcop PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(mcop PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML2)
target_compile_features(mcop PUBLIC cxx_std_20)
if(MCOP_OPENMP)
  find_package(OpenMP REQUIRED)
  target_link_libraries(mcop PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(mcop PRIVATE MCOP_USE_OPENMP)
endif()

# ---- install and export: find_package(mcop) after cmake --install ---------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS mcop EXPORT mcopTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/mcop DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mcopTargets NAMESPACE mcop:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mcop)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mcopConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mcopConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mcop)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mcopConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mcopConfig.cmake ${PROJECT_BINARY_DIR}/mcopConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mcop)
add_subdirectory(problem)
add_subdirectory(box2d)
