# Located diagnostics and Result, shared by every loader.
add_library(swarmsim_common diagnostic.cpp)
target_include_directories(swarmsim_common PUBLIC ${PROJECT_SOURCE_DIR}/src)
