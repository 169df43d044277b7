# Tiers 1 and 2 of the sequential-task experiments, models of
# harvester_storer: what the scenario's geometry and switching rule predict
# without running anything (docs/model.md), the abstract agents, and
# building a scenario's run at the tier it asks for (docs/tiers.md).
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_model ${sources})
target_include_directories(swarmsim_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_model PUBLIC swarmsim_simulation swarmsim_behaviours)
