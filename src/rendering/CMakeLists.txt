# Offscreen rendering (OSMesa), text overlays (FreeType), PNG stills and H.264
# videos (the ffmpeg program). Draws from recording::Scene and Frame only.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_rendering ${sources})
target_include_directories(swarmsim_rendering PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_rendering
  PUBLIC swarmsim_recording
  PRIVATE swarmsim_world_geometry PkgConfig::OSMESA PkgConfig::FREETYPE PkgConfig::LIBPNG)
swarmsim_precompile(swarmsim_rendering <Eigen/Geometry>)
