# Readings and commands as JSON lines, and the host: a controller run with
# no world, over a pipe. The standard library only (and dlopen), so that
# the swarmsim-host program runs on a robot without swarmsim's simulator.
add_library(swarmsim_trace codec.cpp host.cpp)
target_include_directories(swarmsim_trace PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_trace PUBLIC swarmsim_control swarmsim_common PRIVATE swarmsim_plugins)
