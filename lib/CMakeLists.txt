# The mcop core library: spatial algebra, Lie groups, multibody models, algorithms.
file(GLOB_RECURSE MCOP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mcop ${MCOP_SOURCES})
add_library(mcop::mcop ALIAS mcop)
target_include_directories(mcop PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(mcop PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML2)
target_compile_features(mcop PUBLIC cxx_std_20)
# OpenMP only inside the library (the knot loops of shooting_problem.cpp); Eigen stays serial
# (EIGEN_DONT_PARALLELIZE: -fopenmp would otherwise let its large products spawn threads).
set(MCOP_WITH_OPENMP OFF)
if(MCOP_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(mcop PRIVATE OpenMP::OpenMP_CXX)
    target_compile_definitions(mcop PRIVATE MCOP_USE_OPENMP EIGEN_DONT_PARALLELIZE)
    set(MCOP_WITH_OPENMP ON)
  else()
    message(STATUS "mcop: no OpenMP for this compiler: the knots are evaluated on one thread")
  endif()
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
