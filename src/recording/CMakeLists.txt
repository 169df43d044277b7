# What a video needs of a run (scene and frames), captured from a simulation
# or kept in a recording file. No rendering code: the core stays headless.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_recording ${sources})
target_include_directories(swarmsim_recording PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_recording PUBLIC swarmsim_simulation Eigen3::Eigen)
