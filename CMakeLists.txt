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
# The solver alone (Eigen only): no protobuf, gRPC, SQLite or CLI11 needed.
option(SWINGPLATE_SOLVER_ONLY "Build only the solver library, its tests and benchmarks" OFF)
# libFuzzer targets (tests/fuzz) with ASan and UBSan; needs clang
# (scripts/fuzz.sh configures build-fuzz/ with clang++-14).
option(SWINGPLATE_FUZZ "Build the libFuzzer targets; every target instrumented" OFF)

# The solver's hot loop (dense 12x6 products, eq 14) profits from AVX2/FMA.
# Default: x86-64-v3 when the configuring machine runs it; -DSWINGPLATE_ARCH=
# (empty) builds for baseline x86-64 (e.g. for images that run elsewhere).
if(NOT DEFINED SWINGPLATE_ARCH)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  check_cxx_source_runs("#include <immintrin.h>
    int main() { __m256d a = _mm256_set1_pd(1.0); a = _mm256_fmadd_pd(a, a, a); return _mm256_cvtsd_f64(a) == 2.0 ? 0 : 1; }"
    SWINGPLATE_HOST_HAS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(SWINGPLATE_HOST_HAS_X86_64_V3)
    set(SWINGPLATE_ARCH x86-64-v3)
  else()
    set(SWINGPLATE_ARCH "")
  endif()
endif()
set(SWINGPLATE_ARCH "${SWINGPLATE_ARCH}" CACHE STRING "-march for the solver (empty: compiler default)")
if(SWINGPLATE_ARCH)
  add_compile_options(-march=${SWINGPLATE_ARCH})
endif()
message(STATUS "swingplate: -march=${SWINGPLATE_ARCH}")

if(SWINGPLATE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWINGPLATE_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  # Every library the targets link gets coverage feedback and the sanitizers;
  # the targets add -fsanitize=fuzzer (libFuzzer's main) at link time.
  set(SWINGPLATE_FUZZ_SANITIZERS -fsanitize=address,undefined,float-cast-overflow
                                 -fno-sanitize-recover=all)
  add_compile_options(-fsanitize=fuzzer-no-link ${SWINGPLATE_FUZZ_SANITIZERS}
                      -fno-omit-frame-pointer -g)
  add_link_options(${SWINGPLATE_FUZZ_SANITIZERS})
endif()

# Warnings for the project's own code only (generated protobuf code and system
# headers are compiled without them).
set(SWINGPLATE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
if(SWINGPLATE_SOLVER_ONLY)
  add_subdirectory(server/solver)
  add_subdirectory(common)
  add_subdirectory(server/reproduction)
  add_subdirectory(server/tools/reproduce)
else()
  find_package(Protobuf REQUIRED)            # CMake's FindProtobuf (Debian ships no config)
  find_package(gRPC CONFIG REQUIRED)         # /usr/lib/x86_64-linux-gnu/cmake/grpc
  find_package(SQLite3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)  # Debian's libpq-dev
  find_package(CLI11 CONFIG REQUIRED)
  add_subdirectory(proto)
  add_subdirectory(common)
  add_subdirectory(server)
  add_subdirectory(client)
endif()

if(SWINGPLATE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# The Python tests, benchmarks and client stubs run under Debian's interpreter
# (its python3-* packages: grpcio, pytest, pandas, selenium); another python3
# first on PATH lacks them. -DPython3_EXECUTABLE=... picks another.
if(NOT SWINGPLATE_SOLVER_ONLY OR SWINGPLATE_BUILD_TESTS)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()

if(SWINGPLATE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWINGPLATE_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()

include(cmake/SwingplateInstall.cmake)
