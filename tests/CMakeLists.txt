# One test program per library, mirroring src/.
function(swarmsim_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWARMSIM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(control)
add_subdirectory(world)
add_subdirectory(robots)
add_subdirectory(behaviours)
add_subdirectory(scenario)
add_subdirectory(simulation)
