# A downstream project of the installed solver package (tests/install): what
# a user's own CMake project does to run the model without the server.
cmake_minimum_required(VERSION 3.25)
project(swingplate_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(swingplate 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE swingplate::solver)
