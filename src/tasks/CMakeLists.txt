# Task dependency graphs: their shape, rank, expression and DOT drawing.
add_library(swarmsim_tasks task_graph.cpp)
target_include_directories(swarmsim_tasks PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmsim_tasks PUBLIC swarmsim_common swarmsim_control)
