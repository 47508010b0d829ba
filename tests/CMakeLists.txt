# One GoogleTest executable for every suite; ctest lists each test case.
add_executable(wfc_tests
  test_meshes.cpp
  roundtrip_test.cpp
  mesh_io_test.cpp
  stream_robustness_test.cpp
  reconstruction_test.cpp
  work_limit_test.cpp
  golden_test.cpp
  stream_forgery_test.cpp
  parallelogram_codec_test.cpp
  edge_front_codec_test.cpp
  fuzz/raw_container.cpp
)
# codec/src too: the robustness tests forge headers and need the library's
# own crc32 to do it (white-box, on purpose). zstd: the forgery tests
# decompress streams, damage the raw bytes and recompress them.
target_include_directories(wfc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
                                             ${PROJECT_SOURCE_DIR}/codec/src)
target_compile_definitions(wfc_tests PRIVATE WFC_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# wfc_codec brings ${PROJECT_SOURCE_DIR}/codec/include as a PUBLIC include dir.
target_link_libraries(wfc_tests PRIVATE wfc_codec GTest::gtest_main zstd::libzstd_shared)
target_compile_options(wfc_tests PRIVATE -Wall -Wextra)

include(GoogleTest)
gtest_discover_tests(wfc_tests)

# Writes tests/golden/must-decode/v4 (streams of the current format version
# with their meshes) and tests/golden/must-fail/v4; the v1 to v3 folders are
# frozen. Not run by ctest: the committed files are the test.
#   build/tests/wfc_make_golden tests/golden
#   build/tests/wfc_make_golden --spec-vectors format-spec/test-vectors/v4
add_executable(wfc_make_golden golden/make_golden.cpp fuzz/raw_container.cpp)
target_include_directories(wfc_make_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz ${PROJECT_SOURCE_DIR}/codec/src)
target_link_libraries(wfc_make_golden PRIVATE wfc_codec zstd::libzstd_shared)

# The CLI against bad mesh files and corrupt streams: exit codes, messages
# naming the file, and no output file (a pre-existing one left untouched).
add_test(NAME cli_bad_inputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_inputs.sh $<TARGET_FILE:wfc_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/golden)

# Fuzz targets (tests/fuzz, README there). In every build, a replay driver
# runs each target over its committed corpus as an ordinary test; with
# WFC_FUZZ=ON (clang) the same targets also build as libFuzzer binaries,
# with the library instrumented for coverage and ASan + UBSan everywhere.
if(WFC_FUZZ)
  target_compile_options(wfc_codec PRIVATE -fsanitize=fuzzer-no-link)
  if(NOT WFC_SANITIZE)
    target_compile_options(wfc_codec PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(wfc_codec INTERFACE -fsanitize=address,undefined)
  endif()
endif()
foreach(target decode roundtrip decode_raw)
  set(sources fuzz/${target}_fuzzer.cpp)
  if(target STREQUAL "decode_raw")
    list(APPEND sources fuzz/raw_container.cpp)
  endif()
  add_executable(fuzz_replay_${target} ${sources} fuzz/fuzz_replay_main.cpp)
  target_include_directories(fuzz_replay_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
                                                           ${PROJECT_SOURCE_DIR}/codec/src)
  target_link_libraries(fuzz_replay_${target} PRIVATE wfc_codec zstd::libzstd_shared)
  add_test(NAME fuzz_replay_${target}
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
  if(WFC_FUZZ)
    add_executable(fuzz_${target} ${sources})
    target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
                                                      ${PROJECT_SOURCE_DIR}/codec/src)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=all)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${target} PRIVATE wfc_codec zstd::libzstd_shared)
  endif()
endforeach()
# wfc streams <-> fuzz_decode_raw inputs (seeds, and crash inputs back to .wfc).
add_executable(fuzz_raw_convert fuzz/raw_convert_main.cpp fuzz/raw_container.cpp)
target_include_directories(fuzz_raw_convert PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz ${PROJECT_SOURCE_DIR}/codec/src)
target_link_libraries(fuzz_raw_convert PRIVATE wfc_codec zstd::libzstd_shared)
# Hostile streams for the allocation bound (tests/fuzz/README.md).
add_executable(wfc_alloc_probe fuzz/alloc_probe.cpp fuzz/raw_container.cpp)
target_include_directories(wfc_alloc_probe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz ${PROJECT_SOURCE_DIR}/codec/src)
target_link_libraries(wfc_alloc_probe PRIVATE wfc_codec zstd::libzstd_shared)
