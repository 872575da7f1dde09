# A project that uses an installed hexproof: configure it with
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<hexproof install prefix>
cmake_minimum_required(VERSION 3.22)
project(hexproof_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(hexproof 0.1 REQUIRED)
add_executable(structure_summary structure_summary.cpp)
target_link_libraries(structure_summary PRIVATE hexproof::reference)
