# Robot models (URDF via urdfdom, meshes via assimp), sensors and actuators.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_robots ${sources})
target_include_directories(swarmsim_robots PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_robots
  PUBLIC swarmsim_world swarmsim_control swarmsim_common
  PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML PkgConfig::ASSIMP)
swarmsim_precompile(swarmsim_robots <Eigen/Geometry>)
