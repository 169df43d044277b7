add_executable(swarmsim swarmsim.cpp)
target_link_libraries(swarmsim PRIVATE swarmsim_rendering swarmsim_experiment swarmsim_trace swarmsim_behaviours)

# The host alone, for a robot's computer: the control API, the built-in
# controllers, plugins and the JSON lines, none of the simulator's libraries.
add_executable(swarmsim-host swarmsim_host.cpp)
target_link_libraries(swarmsim-host PRIVATE swarmsim_trace swarmsim_behaviours)

# harvester_storer compiled into a plugin from the behaviours' sources, as a
# user's controller would be, for swarmsim_bench to time against the built-in one.
file(GLOB behaviour_sources ${PROJECT_SOURCE_DIR}/src/behaviours/*.cpp)
list(FILTER behaviour_sources EXCLUDE REGEX "builtin_controllers\\.cpp$")
add_library(swarmsim_bench_plugin MODULE bench_plugin.cpp ${behaviour_sources})
target_link_libraries(swarmsim_bench_plugin PRIVATE swarmsim_control)
set_target_properties(swarmsim_bench_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_executable(swarmsim_bench bench.cpp)
target_link_libraries(swarmsim_bench PRIVATE swarmsim_simulation swarmsim_behaviours)
target_compile_definitions(swarmsim_bench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SWARMSIM_BENCH_PLUGIN="$<TARGET_FILE:swarmsim_bench_plugin>")
add_dependencies(swarmsim_bench swarmsim_bench_plugin)
add_executable(swarmsim_render_bench render_bench.cpp)
target_link_libraries(swarmsim_render_bench PRIVATE swarmsim_rendering swarmsim_simulation swarmsim_behaviours)
target_compile_definitions(swarmsim_render_bench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(swarmsim_sweep_bench sweep_bench.cpp)
target_link_libraries(swarmsim_sweep_bench PRIVATE swarmsim_experiment swarmsim_behaviours)
target_compile_definitions(swarmsim_sweep_bench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# `cmake --build build --target bench` runs the benchmarks.
add_custom_target(bench
  COMMAND swarmsim_bench COMMAND swarmsim_render_bench COMMAND swarmsim_sweep_bench
  COMMAND swarmsim_tier_bench
  DEPENDS swarmsim_bench swarmsim_render_bench swarmsim_sweep_bench swarmsim_tier_bench
  USES_TERMINAL)
add_executable(swarmsim_tier_bench tier_bench.cpp)
target_link_libraries(swarmsim_tier_bench PRIVATE swarmsim_model)
target_compile_definitions(swarmsim_tier_bench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
