# The public controller API: readings, commands, parameters, registry.
# Depends on nothing but the standard library.
add_library(swarmsim_control params.cpp)
target_include_directories(swarmsim_control PUBLIC ${PROJECT_SOURCE_DIR}/src)
