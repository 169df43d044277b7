# Scenario YAML -> validated ScenarioDefinition; libpng reads height map images.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_scenario ${sources})
target_include_directories(swarmsim_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_scenario
  PUBLIC swarmsim_world_geometry swarmsim_common swarmsim_control swarmsim_tasks swarmsim_plugins
  PRIVATE PkgConfig::YAMLCPP PkgConfig::LIBPNG)
swarmsim_precompile(swarmsim_scenario <Eigen/Geometry> <yaml-cpp/yaml.h>)
