# Sweeps: many runs of scenarios over parameter grids, in parallel processes;
# their index, statistics and reports.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_experiment ${sources})
target_include_directories(swarmsim_experiment PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_experiment PUBLIC swarmsim_model PRIVATE PkgConfig::YAMLCPP Boost::headers)
target_compile_definitions(swarmsim_experiment PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
swarmsim_precompile(swarmsim_experiment <Eigen/Geometry>)
