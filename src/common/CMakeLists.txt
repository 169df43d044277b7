# Located diagnostics, Result, hashing, a JSON reader, UTF-8 and where
# swarmsim's own files are, shared by every loader.
add_library(swarmsim_common diagnostic.cpp json.cpp utf8.cpp install_paths.cpp)
target_include_directories(swarmsim_common PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(swarmsim_common PRIVATE
  SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SWARMSIM_INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}"
  SWARMSIM_INSTALL_DATADIR="${SWARMSIM_INSTALL_DATADIR}"
  SWARMSIM_INSTALL_PLUGINDIR="${SWARMSIM_INSTALL_PLUGINDIR}")
