add_executable(swarmsim swarmsim.cpp)
target_link_libraries(swarmsim PRIVATE swarmsim_rendering swarmsim_experiment swarmsim_trace)

# The host alone, for a robot's computer: the control API, plugins and the
# JSON lines, none of the simulator's libraries.
add_executable(swarmsim-host swarmsim_host.cpp)
target_link_libraries(swarmsim-host PRIVATE swarmsim_trace)

add_executable(swarmsim_bench bench.cpp)
target_link_libraries(swarmsim_bench PRIVATE swarmsim_simulation)
target_compile_definitions(swarmsim_bench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(swarmsim_render_bench render_bench.cpp)
target_link_libraries(swarmsim_render_bench PRIVATE swarmsim_rendering)
target_compile_definitions(swarmsim_render_bench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(swarmsim_sweep_bench sweep_bench.cpp)
target_link_libraries(swarmsim_sweep_bench PRIVATE swarmsim_experiment)
target_compile_definitions(swarmsim_sweep_bench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# `cmake --build build --target bench` runs the benchmarks.
add_custom_target(bench
  COMMAND swarmsim_bench COMMAND swarmsim_render_bench COMMAND swarmsim_sweep_bench
  COMMAND swarmsim_tier_bench
  DEPENDS swarmsim_bench swarmsim_render_bench swarmsim_sweep_bench swarmsim_tier_bench
  USES_TERMINAL)
add_executable(swarmsim_tier_bench tier_bench.cpp)
target_link_libraries(swarmsim_tier_bench PRIVATE swarmsim_simulation)
target_compile_definitions(swarmsim_tier_bench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
