# Located diagnostics, Result, hashing and a JSON reader, shared by every loader.
add_library(swarmsim_common diagnostic.cpp json.cpp)
target_include_directories(swarmsim_common PUBLIC ${PROJECT_SOURCE_DIR}/src)
