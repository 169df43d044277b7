# Tier 1 of the sequential-task experiments: what the scenario's geometry and
# switching rule predict, without running anything (docs/model.md).
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_model ${sources})
target_include_directories(swarmsim_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_model PUBLIC swarmsim_scenario swarmsim_behaviours)
