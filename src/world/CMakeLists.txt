# The only target that links Bullet. Its public headers include Eigen only.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(swarmsim_world ${sources})
target_include_directories(swarmsim_world PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_world PUBLIC Eigen3::Eigen PRIVATE PkgConfig::BULLET)
swarmsim_precompile(swarmsim_world <Eigen/Geometry> <btBulletDynamicsCommon.h>)
