cmake_minimum_required(VERSION 3.25)
project(swarmsim VERSION 0.2.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()

# A second build for the tests under AddressSanitizer and
# UndefinedBehaviorSanitizer (tools/test does both), and with SWARMSIM_FUZZ,
# under clang, the coverage that libFuzzer's fuzzers need (tools/fuzz).
option(SWARMSIM_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWARMSIM_FUZZ "also build the libFuzzer fuzzers (clang; implies SWARMSIM_SANITIZE)" OFF)
if(SWARMSIM_SANITIZE OR SWARMSIM_FUZZ)
  # -O1: the tests run a few times slower than optimised, not tens of times;
  # line tables only: reports name lines, and the build takes half as long.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SWARMSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
# Double-precision Bullet: float rays are millimetres off for 0.15 m IR rays
# (shared notes). The define and the libraries must match; a test checks it.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math's distributions
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

# Precompiled headers in clang builds (the sanitized one): each library's
# files parse the standard library, and the heavy headers the library may
# use, once instead of each (a quarter off the build). A target gets only the
# headers it may include, so a stray Bullet include in a controller still
# fails. GCC 12 forgets that a precompiled standard header is a system
# header and warns inside it (-Warray-bounds, -Wstringop-overflow), so GCC
# builds go without.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(SWARMSIM_PCH ON)
endif()
set(swarmsim_pch_std <algorithm> <cmath> <functional> <map> <memory> <optional> <span> <string> <vector>)
function(swarmsim_precompile target)
  if(SWARMSIM_PCH)
    target_precompile_headers(${target} PRIVATE ${swarmsim_pch_std} ${ARGN})
  endif()
endfunction()

include(GNUInstallDirs)
set(SWARMSIM_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/swarmsim)
set(SWARMSIM_INSTALL_PLUGINDIR ${CMAKE_INSTALL_LIBDIR}/swarmsim/plugins)
configure_file(src/version.h.in ${CMAKE_BINARY_DIR}/generated/swarmsim/version.h)
# Plugins include <swarmsim/control/...>: in the build tree as installed.
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/control ${CMAKE_BINARY_DIR}/generated/swarmsim/control SYMBOLIC)

# Library targets mirror the data flow: behaviours link only the control API,
# so a stray Bullet include in a controller fails the build.
add_subdirectory(src/common)
add_subdirectory(src/control)
add_subdirectory(src/world)
add_subdirectory(src/robots)
add_subdirectory(src/behaviours)
add_subdirectory(src/plugins)
add_subdirectory(src/trace)
add_subdirectory(src/tasks)
add_subdirectory(src/scenario)
add_subdirectory(src/model)
add_subdirectory(src/simulation)
add_subdirectory(src/experiment)
add_subdirectory(src/recording)
add_subdirectory(src/rendering)
add_subdirectory(tools)
include(tools/package/install.cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
