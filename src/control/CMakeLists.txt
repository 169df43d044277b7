# The public controller API: readings, commands, parameters, registries,
# observers and the plugin entry point. Depends on nothing but the standard
# library; installed for plugins (position-independent, as they link it).
add_library(swarmsim_control params.cpp)
target_include_directories(swarmsim_control PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(swarmsim_control PUBLIC cxx_std_20)
set_target_properties(swarmsim_control PROPERTIES POSITION_INDEPENDENT_CODE ON)
