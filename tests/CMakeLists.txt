# The test programs, one ctest entry each (not one per case: a process per
# case cost more than the cases themselves). By what they reach:
#   wfc_codec_tests   the public API only (wfc::wfc): round trips,
#                     reconstruction, work limits
#   wfc_stream_tests  white-box (wfc_internal): each stream's writer and
#                     reader, the container, golden and forged streams, the
#                     propagation against the specification's pseudo-code
#   wfc_io_tests      the mesh-file library, and its readings against
#                     OpenMesh's readers (the only use of OpenMesh here)
#   wfc_memory_tests  the decoder's peak heap against format-spec 13's bound
#                     (a program of its own: it replaces operator new/delete)
find_package(GTest CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)

add_library(wfc_test_support STATIC test_meshes.cpp)
target_include_directories(wfc_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wfc_test_support PUBLIC wfc)

add_executable(wfc_codec_tests roundtrip_test.cpp reconstruction_test.cpp work_limit_test.cpp attribute_test.cpp
                               weld_test.cpp)
target_link_libraries(wfc_codec_tests PRIVATE wfc_test_support wfc GTest::gtest_main)

add_executable(wfc_stream_tests
  golden_test.cpp
  stream_forgery_test.cpp
  stream_robustness_test.cpp
  container_test.cpp
  correction_stream_test.cpp
  winding_stream_test.cpp
  rans_coder_test.cpp
  raw_bits_test.cpp
  hint_stream_test.cpp
  vertex_stream_test.cpp
  edge_stream_test.cpp
  propagation_test.cpp
  support/reference_faces.cpp
  fuzz/raw_container.cpp
)
target_include_directories(wfc_stream_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
target_compile_definitions(wfc_stream_tests PRIVATE WFC_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
target_link_libraries(wfc_stream_tests PRIVATE wfc_internal wfc_test_support GTest::gtest_main)

# openmesh_reference_test reads PLY headers as the reader does (white-box),
# so it compiles those two sources of wfc::io itself.
add_executable(wfc_io_tests mesh_io_test.cpp mesh_io_attributes_test.cpp mesh_io_gltf_test.cpp gltf_compress_test.cpp
                            openmesh_reference_test.cpp
                            ${PROJECT_SOURCE_DIR}/codec/io/src/ply_header.cpp
                            ${PROJECT_SOURCE_DIR}/codec/io/src/text_cursor.cpp)
target_include_directories(wfc_io_tests PRIVATE ${PROJECT_SOURCE_DIR}/codec/io/src)
target_link_libraries(wfc_io_tests PRIVATE wfc_io wfc_test_support GTest::gtest_main OpenMeshCore)

# Its own program: its global operator new and delete count the heap.
add_executable(wfc_memory_tests decode_memory_test.cpp)
target_link_libraries(wfc_memory_tests PRIVATE wfc_test_support wfc GTest::gtest_main)

foreach(program wfc_codec_tests wfc_stream_tests wfc_io_tests wfc_memory_tests)
  target_compile_options(${program} PRIVATE -Wall -Wextra)
  add_test(NAME ${program} COMMAND ${program} --gtest_brief=1)
endforeach()
# The longest program, in two halves, so that ctest -j2 keeps both cores busy.
set_tests_properties(wfc_codec_tests PROPERTIES ENVIRONMENT "GTEST_TOTAL_SHARDS=2;GTEST_SHARD_INDEX=0")
add_test(NAME wfc_codec_tests_2 COMMAND wfc_codec_tests --gtest_brief=1)
set_tests_properties(wfc_codec_tests_2 PROPERTIES ENVIRONMENT "GTEST_TOTAL_SHARDS=2;GTEST_SHARD_INDEX=1")

# Writes tests/golden/must-decode and must-fail and the specification's test
# vectors. Not run by ctest: the committed files are the test.
#   build/tests/wfc_make_golden tests/golden
#   build/tests/wfc_make_golden --spec-vectors format-spec/test-vectors
add_executable(wfc_make_golden golden/make_golden.cpp support/reference_faces.cpp fuzz/raw_container.cpp)
target_include_directories(wfc_make_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
target_link_libraries(wfc_make_golden PRIVATE wfc_internal)

# The CLI against bad mesh files and corrupt streams: exit codes, messages
# naming the file, and no output file (a pre-existing one left untouched).
add_test(NAME cli_bad_inputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_inputs.sh $<TARGET_FILE:wfc_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/golden)

# The CLI's usage contract: --version, --help against README.md, usage exit
# codes, stdin and stdout, warnings and --strict, messages, progress.
add_test(NAME cli_usage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_usage.sh $<TARGET_FILE:wfc_cli> ${PROJECT_SOURCE_DIR})

# glTF out of the CLI against Khronos' glTF-Validator (zero errors and
# warnings; installs nodejs/npm and the validator's lockfile when missing),
# and glTF back in: compare, stdin and stdout, --strict, Draco refused.
add_test(NAME cli_gltf
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_gltf.sh $<TARGET_FILE:wfc_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_gltf PROPERTIES TIMEOUT 600)

# A downstream project against an installed tree (find_package(wfc CONFIG)),
# configured with OpenMesh disabled: it must round-trip a mesh through
# wfc::wfc alone, and nothing it links may name OpenMesh.
# (It builds the codec twice more: left out of the sanitizer build.)
if(NOT WFC_SANITIZE AND NOT WFC_FUZZ)
  add_test(NAME install_consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/install_consumer ${PROJECT_BINARY_DIR})
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 900)
endif()

# Fuzz targets (tests/fuzz, README there). In every build, a replay driver
# runs each target over its committed corpus as an ordinary test; with
# WFC_FUZZ=ON (clang, which instruments everything: see the top level) the
# same targets also build as libFuzzer binaries.
foreach(target decode roundtrip decode_raw)
  set(sources fuzz/${target}_fuzzer.cpp)
  if(target STREQUAL "decode_raw")
    list(APPEND sources fuzz/raw_container.cpp)
  endif()
  add_executable(fuzz_replay_${target} ${sources} fuzz/fuzz_replay_main.cpp)
  target_include_directories(fuzz_replay_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
  target_link_libraries(fuzz_replay_${target} PRIVATE wfc_internal)
  add_test(NAME fuzz_replay_${target}
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
  if(WFC_FUZZ)
    add_executable(fuzz_${target} ${sources})
    target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE wfc_internal)
  endif()
endforeach()
# The mesh-file readers on hostile files: one source, compiled per format,
# so that each reader has its own corpus (fuzz/corpus/read_FORMAT).
foreach(format ply obj off stl gltf glb)
  string(SUBSTRING ${format} 0 1 first)
  string(SUBSTRING ${format} 1 -1 rest)
  string(TOUPPER ${first} first)
  set(define WFC_FUZZ_READ_FORMAT=k${first}${rest})
  set(programs fuzz_replay_read_${format})
  if(WFC_FUZZ)
    list(APPEND programs fuzz_read_${format})
  endif()
  foreach(program ${programs})
    if(program MATCHES "^fuzz_replay_")
      add_executable(${program} fuzz/read_mesh_fuzzer.cpp fuzz/fuzz_replay_main.cpp)
    else()
      add_executable(${program} fuzz/read_mesh_fuzzer.cpp)
      target_compile_options(${program} PRIVATE -fsanitize=fuzzer)
      target_link_options(${program} PRIVATE -fsanitize=fuzzer)
    endif()
    target_compile_definitions(${program} PRIVATE ${define})
    target_compile_options(${program} PRIVATE -Wall -Wextra)
    target_link_libraries(${program} PRIVATE wfc_io wfc)
  endforeach()
  add_test(NAME fuzz_replay_read_${format}
           COMMAND fuzz_replay_read_${format} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/read_${format})
endforeach()
# wfc streams <-> fuzz_decode_raw inputs (seeds, and crash inputs back to .wfc).
add_executable(fuzz_raw_convert fuzz/raw_convert_main.cpp fuzz/raw_container.cpp)
target_include_directories(fuzz_raw_convert PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
target_link_libraries(fuzz_raw_convert PRIVATE wfc_internal)
