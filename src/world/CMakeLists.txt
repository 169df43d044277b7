# The only target that links Bullet. Its public headers include Eigen only.
add_library(swarmsim_world
  geometry.cpp
  world.cpp
  dynamic_robot.cpp
)
target_include_directories(swarmsim_world PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_world PUBLIC Eigen3::Eigen PRIVATE PkgConfig::BULLET)
