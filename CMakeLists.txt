cmake_minimum_required(VERSION 3.16)
project(wfc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# What gets built. The codec library (wfc::wfc), the mesh-file library
# (wfc::io) and the CLI need the C++ standard library only (wfc::io also the
# headers of tinygltf and nlohmann JSON, compiled in, to read glTF); the tests need
# GoogleTest and OpenMesh (an independent reader to compare ours with); the
# benchmark needs Draco, zstd and OpenMesh (its peers and subdivision) and
# optionally meshoptimizer.
# -DWFC_CODEC_ONLY=ON builds the codec library alone.
option(WFC_CODEC_ONLY "Build only the codec library" OFF)
if(WFC_CODEC_ONLY)
  set(wfc_more OFF)
else()
  set(wfc_more ON)
endif()
option(WFC_BUILD_IO "Build the mesh-file library and the wfc CLI" ${wfc_more})
option(WFC_BUILD_TESTS "Build the GoogleTest suites" ${wfc_more})
option(WFC_BUILD_BENCH "Build the benchmark against Draco" ${wfc_more})
option(WFC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WFC_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(BUILD_SHARED_LIBS "Build the wfc libraries as shared libraries" OFF)
if((WFC_BUILD_TESTS OR WFC_BUILD_BENCH) AND NOT WFC_BUILD_IO)
  message(FATAL_ERROR "the tests and the benchmark need WFC_BUILD_IO=ON")
endif()

if(WFC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# The fuzz build instruments everything for coverage (the fuzz targets add
# -fsanitize=fuzzer at link time) and, unless WFC_SANITIZE already does,
# runs under ASan + UBSan.
if(WFC_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(NOT WFC_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
  endif()
endif()

add_subdirectory(codec)

if(WFC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(WFC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
