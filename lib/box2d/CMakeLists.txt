# mcop_box2d: the Box2D mirror of planar models, replays and their deviations, and the lesson
# check `box2d_agrees`. The core library (mcop) does not depend on Box2D (DESIGN.md).
find_package(box2d 2.4 REQUIRED)
file(GLOB MCOP_BOX2D_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mcop_box2d ${MCOP_BOX2D_SOURCES})
add_library(mcop::box2d ALIAS mcop_box2d)
target_include_directories(mcop_box2d PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(mcop_box2d PUBLIC mcop mcop_problem PRIVATE box2d::box2d)
target_compile_features(mcop_box2d PUBLIC cxx_std_20)
