cmake_minimum_required(VERSION 3.22)
project(hexproof VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXPROOF_WERROR "Treat compiler warnings as errors" OFF)
option(HEXPROOF_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(HEXPROOF_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
option(HEXPROOF_TESTS "Build the test suite" ON)

# Warnings every target of ours uses.
add_library(hexproof_warnings INTERFACE)
target_compile_options(hexproof_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 at -O3 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hexproof_warnings INTERFACE -Wno-restrict)
endif()
if(HEXPROOF_WERROR)
  target_compile_options(hexproof_warnings INTERFACE -Werror)
endif()
if(HEXPROOF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(ZLIB REQUIRED)
# libdeflate (Debian's libdeflate-dev ships a pkg-config file only): the explorer page's gzip.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)

# Paths tests and benchmarks read data from.
set(HEXPROOF_SHARED_CORPUS "${CMAKE_SOURCE_DIR}/../shared/corpus" CACHE PATH "The shared corpus, when present")
add_library(hexproof_paths INTERFACE)
target_compile_definitions(hexproof_paths INTERFACE
  HEXPROOF_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HEXPROOF_SHARED_CORPUS="${HEXPROOF_SHARED_CORPUS}")

# Before any add_subdirectory: the fuzz harnesses register ctest tests even when the test
# suite itself is not built.
enable_testing()

add_subdirectory(reference)
add_subdirectory(generators)
add_subdirectory(validators)
add_subdirectory(properties)
add_subdirectory(tour)
add_subdirectory(cli)
add_subdirectory(python)
# Benchmarks time the Release build; a sanitized copy of them would only lengthen that build.
if(NOT HEXPROOF_SANITIZE)
  add_subdirectory(bench)
endif()
if(HEXPROOF_FUZZ)
  add_subdirectory(fuzz)
endif()
if(HEXPROOF_TESTS)
  add_subdirectory(tests)
endif()

# cmake --install: headers, libraries, the hexproof command and find_package(hexproof).
include(cmake/install.cmake)
