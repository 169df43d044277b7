# The arena as plain geometry (shapes, the world's definition, the ground's
# height): Eigen only, a leaf that the scenario, recordings and rendering
# read without the physics.
add_library(swarmsim_world_geometry geometry.cpp world_definition.cpp terrain.cpp)
target_include_directories(swarmsim_world_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_world_geometry PUBLIC Eigen3::Eigen)

# The physical world: the only target that links Bullet. Its public headers
# include Eigen only.
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/geometry.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/world_definition.cpp ${CMAKE_CURRENT_SOURCE_DIR}/terrain.cpp)
add_library(swarmsim_world ${sources})
target_link_libraries(swarmsim_world PUBLIC swarmsim_world_geometry PRIVATE PkgConfig::BULLET)
swarmsim_precompile(swarmsim_world <Eigen/Geometry> <btBulletDynamicsCommon.h>)
