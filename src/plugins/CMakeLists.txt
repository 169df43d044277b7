# Plugin libraries (dlopen): their stamps checked, their controllers and
# observers merged with swarmsim's own into a catalogue.
add_library(swarmsim_plugins catalogue.cpp)
target_include_directories(swarmsim_plugins PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_plugins
  PUBLIC swarmsim_control swarmsim_common PRIVATE ${CMAKE_DL_LIBS})
