# Robot models (URDF via urdfdom, meshes via assimp), sensors and actuators.
add_library(swarmsim_robots
  model_loader.cpp
)
target_include_directories(swarmsim_robots PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_robots
  PUBLIC swarmsim_world swarmsim_control swarmsim_common
  PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML PkgConfig::ASSIMP)
