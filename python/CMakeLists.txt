# The Python extension wfc._wfc, built by scikit-build-core (pyproject.toml).
# It links the codec (wfc::wfc) and the mesh-file library (wfc::io) of the
# repository's top-level project statically, compiled position-independent,
# so that the wheel carries no libwfc of its own.
cmake_minimum_required(VERSION 3.16)
project(wfc_python LANGUAGES CXX)

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)

set(WFC_BUILD_IO ON CACHE BOOL "" FORCE)
set(WFC_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(WFC_BUILD_BENCH OFF CACHE BOOL "" FORCE)
set(BUILD_SHARED_LIBS OFF CACHE BOOL "" FORCE)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# EXCLUDE_FROM_ALL: only what the extension needs is built; the codec's own
# install rules (headers, CMake package) are not in the "python" component
# that scikit-build-core installs.
add_subdirectory(.. wfc EXCLUDE_FROM_ALL)

# NB_STATIC: nanobind's runtime is linked into the module, not shared with
# other nanobind modules.
nanobind_add_module(_wfc NB_STATIC src/wfc_module.cpp)
target_link_libraries(_wfc PRIVATE wfc::io wfc::wfc)
target_compile_options(_wfc PRIVATE -Wall -Wextra)
# The static libraries' symbols stay inside the module: another extension in
# the same process may link another libwfc.
target_link_options(_wfc PRIVATE -Wl,--exclude-libs,ALL)


install(TARGETS _wfc LIBRARY DESTINATION wfc COMPONENT python)
