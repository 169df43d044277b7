# What a video needs of a run (scene and frames), kept in a recording file;
# simulation/capture.h takes them from a running simulation. No rendering
# code: the core stays headless.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_recording ${sources})
target_include_directories(swarmsim_recording PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_recording PUBLIC swarmsim_scenario swarmsim_world_geometry Eigen3::Eigen)
