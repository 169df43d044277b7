add_executable(swarmsim swarmsim.cpp)
target_link_libraries(swarmsim PRIVATE swarmsim_simulation)

add_executable(swarmsim_bench bench.cpp)
target_link_libraries(swarmsim_bench PRIVATE swarmsim_simulation)
