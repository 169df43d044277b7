# One run: world build, the step loop, prey handling, metrics and outputs,
# and the scene and frames captured from it for recordings and videos.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_simulation ${sources})
target_include_directories(swarmsim_simulation PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(swarmsim_simulation
  PUBLIC swarmsim_scenario swarmsim_robots swarmsim_world swarmsim_recording
  PRIVATE swarmsim_trace)
swarmsim_precompile(swarmsim_simulation <Eigen/Geometry>)
