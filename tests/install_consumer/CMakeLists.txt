# A downstream project: the codec from an installed wfc, nothing else.
cmake_minimum_required(VERSION 3.16)
project(wfc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(wfc 0.1 CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE wfc::wfc)
