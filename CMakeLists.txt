cmake_minimum_required(VERSION 3.16)
project(wfc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WFC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(WFC_BUILD_BENCH "Build the benchmark against Draco" ON)
option(WFC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WFC_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

if(WFC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(zstd CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)

add_subdirectory(codec)

if(WFC_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()

if(WFC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
