# One GoogleTest executable for every suite; ctest lists each test case.
add_executable(wfc_tests
  test_meshes.cpp
  roundtrip_test.cpp
  mesh_io_test.cpp
  stream_robustness_test.cpp
  reconstruction_test.cpp
)
# codec/src too: the robustness tests forge headers and need the library's
# own crc32 to do it (white-box, on purpose).
target_include_directories(wfc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/codec/src)
# wfc_codec brings ${PROJECT_SOURCE_DIR}/codec/include as a PUBLIC include dir.
target_link_libraries(wfc_tests PRIVATE wfc_codec GTest::gtest_main)
target_compile_options(wfc_tests PRIVATE -Wall -Wextra)

include(GoogleTest)
gtest_discover_tests(wfc_tests)

# Fuzz targets (tests/fuzz). In every build, a replay driver runs each target
# over its committed corpus as an ordinary test; with WFC_FUZZ=ON (clang) the
# same targets also build as libFuzzer binaries.
foreach(target decode roundtrip)
  add_executable(fuzz_replay_${target} fuzz/${target}_fuzzer.cpp fuzz/fuzz_replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE wfc_codec)
  add_test(NAME fuzz_replay_${target}
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
  if(WFC_FUZZ)
    add_executable(fuzz_${target} fuzz/${target}_fuzzer.cpp)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE wfc_codec)
  endif()
endforeach()
