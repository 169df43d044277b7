# Controllers and switching rules: readings in, commands out. Links the
# control API only; a Bullet or world include here fails the build.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_behaviours ${sources})
target_include_directories(swarmsim_behaviours PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_behaviours PUBLIC swarmsim_control)
swarmsim_precompile(swarmsim_behaviours)
