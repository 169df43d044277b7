# Located diagnostics, Result, hashing, a JSON reader and UTF-8, shared by every loader.
add_library(swarmsim_common diagnostic.cpp json.cpp utf8.cpp)
target_include_directories(swarmsim_common PUBLIC ${PROJECT_SOURCE_DIR}/src)
