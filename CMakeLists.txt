cmake_minimum_required(VERSION 3.25)
project(swingplate VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solver's speed targets are measured in Release.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SWINGPLATE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SWINGPLATE_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)

# Warnings for the project's own code only (generated protobuf code and system
# headers are compiled without them).
set(SWINGPLATE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Protobuf REQUIRED)            # CMake's FindProtobuf (Debian ships no config)
find_package(gRPC CONFIG REQUIRED)         # /usr/lib/x86_64-linux-gnu/cmake/grpc
find_package(SQLite3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(proto)
add_subdirectory(server)
add_subdirectory(client)

if(SWINGPLATE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWINGPLATE_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
