# One test program per library, mirroring src/: tests/<lib>/*.cpp.
add_library(swarmsim_test_main STATIC test_main.cpp)
target_link_libraries(swarmsim_test_main PUBLIC GTest::gtest PRIVATE swarmsim_plugins swarmsim_behaviours)
function(swarmsim_test dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_executable(${dir}_tests ${sources})
  target_link_libraries(${dir}_tests PRIVATE ${ARGN} swarmsim_test_main)
  target_include_directories(${dir}_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${dir}_tests PRIVATE
    SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWARMSIM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${dir}_tests DISCOVERY_TIMEOUT 60)
  # One precompiled GoogleTest for all test programs: each has few files.
  get_property(pch_owner GLOBAL PROPERTY swarmsim_test_pch)
  if(pch_owner)
    target_precompile_headers(${dir}_tests REUSE_FROM ${pch_owner})
  elseif(SWARMSIM_PCH)
    swarmsim_precompile(${dir}_tests <gtest/gtest.h>)
    set_property(GLOBAL PROPERTY swarmsim_test_pch ${dir}_tests)
  endif()
endfunction()

swarmsim_test(common swarmsim_common)
swarmsim_test(control swarmsim_control)
swarmsim_test(world swarmsim_world PkgConfig::BULLET)  # motion_check_test builds bodies
swarmsim_test(robots swarmsim_robots)
swarmsim_test(behaviours swarmsim_behaviours)
swarmsim_test(scenario swarmsim_scenario PkgConfig::LIBPNG)
swarmsim_test(model swarmsim_model)
swarmsim_test(simulation swarmsim_model)  # runs are built at their tier (model/tiers.h)
swarmsim_test(experiment swarmsim_experiment)
swarmsim_test(recording swarmsim_recording)
swarmsim_test(rendering swarmsim_rendering swarmsim_model)  # renderer_test draws captured runs

# Plugin libraries as users build them (tests/plugins/libraries), good and
# bad; the plugin tests load them by the paths given as TEST_PLUGIN_... .
swarmsim_test(plugins swarmsim_experiment)
swarmsim_test(trace swarmsim_model swarmsim_trace)
function(swarmsim_test_plugin name source)
  add_library(${name} MODULE plugins/libraries/${source})
  target_link_libraries(${name} PRIVATE swarmsim_control)
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_definitions(${name} PRIVATE ${ARGN})
  string(TOUPPER ${name} macro)
  foreach(tests plugins_tests trace_tests)
    target_compile_definitions(${tests} PRIVATE ${macro}="$<TARGET_FILE:${name}>")
    add_dependencies(${tests} ${name})
  endforeach()
endfunction()
swarmsim_test_plugin(test_plugin_good good.cpp)
swarmsim_test_plugin(test_plugin_good_rebuilt good.cpp REBUILT)  # the same plugin, another build
swarmsim_test_plugin(test_plugin_faulty faulty.cpp)
swarmsim_test_plugin(test_plugin_bad_registration bad_registration.cpp)
swarmsim_test_plugin(test_plugin_no_entry_point no_entry_point.cpp)
swarmsim_test_plugin(test_plugin_other_version other_version.cpp)
swarmsim_test_plugin(test_plugin_clash_builtin clash_builtin.cpp CONTROLLER_NAME="harvester_storer")
swarmsim_test_plugin(test_plugin_clash_plugin clash_builtin.cpp CONTROLLER_NAME="test_wanderer")
swarmsim_test_plugin(test_plugin_bad_name clash_builtin.cpp CONTROLLER_NAME="my,controller")
swarmsim_test_plugin(test_plugin_undefined_symbol undefined_symbol.cpp)
swarmsim_test_plugin(test_plugin_old_string_abi empty.cpp _GLIBCXX_USE_CXX11_ABI=0)
swarmsim_test_plugin(test_plugin_checked_containers empty.cpp _GLIBCXX_DEBUG)

# The command-line program, run as a user would.
swarmsim_test(tools swarmsim_common)
target_compile_definitions(tools_tests PRIVATE SWARMSIM_CLI="$<TARGET_FILE:swarmsim>"
  TEST_PLUGIN_GOOD="$<TARGET_FILE:test_plugin_good>" TEST_PLUGIN_FAULTY="$<TARGET_FILE:test_plugin_faulty>"
  TEST_PLUGIN_OTHER_VERSION="$<TARGET_FILE:test_plugin_other_version>")
add_dependencies(tools_tests swarmsim test_plugin_good test_plugin_faulty test_plugin_other_version)

# The benchmark still runs (its numbers are read by people, never asserted).
add_test(NAME bench_smoke COMMAND swarmsim_bench --runs 1 --quick)
add_test(NAME render_bench_smoke COMMAND swarmsim_render_bench --runs 1 --quick)
add_test(NAME sweep_bench_smoke COMMAND swarmsim_sweep_bench --runs 1 --quick)
add_test(NAME tier_bench_smoke COMMAND swarmsim_tier_bench --runs 1 --quick)

# Fuzz targets (tests/fuzz): each always builds into a replay program that the
# tests run over its regression corpus and the project's own files; with
# SWARMSIM_FUZZ (clang) each also builds into a libFuzzer fuzzer (tools/fuzz).
set(fuzz_targets
  scenario_loader swarmsim_scenario
  sweep_loader swarmsim_experiment
  robot_model swarmsim_robots
  recording_reader swarmsim_recording)
set(fuzz_inputs_scenario_loader ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/tests/data/scenario
    ${PROJECT_SOURCE_DIR}/tests/data/cli)
set(fuzz_inputs_sweep_loader ${PROJECT_SOURCE_DIR}/tests/data/experiment ${PROJECT_SOURCE_DIR}/scenarios)
set(fuzz_inputs_robot_model ${PROJECT_SOURCE_DIR}/models/urdf ${PROJECT_SOURCE_DIR}/tests/data/models)
set(fuzz_inputs_recording_reader)
while(fuzz_targets)
  list(POP_FRONT fuzz_targets target library)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${target}.cpp)
  add_executable(replay_${target} ${source} fuzz/replay_main.cpp)
  # The loaders' catalogues hold the built-in controllers.
  target_link_libraries(replay_${target} PRIVATE ${library} swarmsim_behaviours)
  target_compile_definitions(replay_${target} PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME fuzz_replay_${target}
           COMMAND replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}
                   ${fuzz_inputs_${target}})
  if(SWARMSIM_FUZZ)
    add_executable(fuzz_${target} ${source})
    target_link_libraries(fuzz_${target} PRIVATE ${library} swarmsim_behaviours)
    target_compile_definitions(fuzz_${target} PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endwhile()

# The reduced reliability soaks (docs/reliability.md): seeds run twice and
# compared byte for byte, and a sweep killed three times, resumed and
# compared with an uninterrupted one.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME reliability_soaks_quick
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/reliability --quick --no-report
                 --work ${CMAKE_BINARY_DIR}/reliability-quick --swarmsim $<TARGET_FILE:swarmsim>)

# The SDK as a newcomer uses it: install, the example built against the
# installed package and run, a trace replayed on the installed host, the
# Debian package (tools/sdk_check).
add_test(NAME sdk_install COMMAND ${PROJECT_SOURCE_DIR}/tools/sdk_check ${CMAKE_BINARY_DIR})
set_tests_properties(sdk_install PROPERTIES LABELS install)
