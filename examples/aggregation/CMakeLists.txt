# An out-of-tree swarmsim plugin: a controller and an observer of our own,
# built against an installed swarmsim (README.md).
cmake_minimum_required(VERSION 3.20)
project(aggregation LANGUAGES CXX)

find_package(swarmsim 0.2 REQUIRED)

swarmsim_add_plugin(aggregation SOURCES aggregation.cpp)
