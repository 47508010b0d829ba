# wfc_bench: wfc against Draco, meshoptimizer and a zstd baseline, in one
# process, on the same meshes, at the same quantization (see README.md).
find_package(draco CONFIG REQUIRED)
# zstd: the meshoptimizer and naive peers compress with it.
find_package(zstd CONFIG REQUIRED)
# OpenMesh: Loop subdivision of the large meshes (subdivision.cpp).
find_package(OpenMesh CONFIG REQUIRED)
# meshoptimizer is optional so that a machine without libmeshoptimizer-dev
# still builds the benchmark (and its ctest); the meshopt peer is then absent
# and RESULTS.md says so.
find_package(meshoptimizer CONFIG QUIET)

add_executable(wfc_bench
  main.cpp
  memory_tracker.cpp
  cell_grid.cpp
  mesh_comparison.cpp
  quantized_arrays.cpp
  generated_meshes.cpp
  families.cpp
  corpus.cpp
  subdivision.cpp
  runner.cpp
  results.cpp
  progress.cpp
  report.cpp
  peers/wfc_peer.cpp
  peers/draco_peer.cpp
  peers/naive_peer.cpp
  peers/meshopt_peer.cpp
)
target_include_directories(wfc_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(wfc_bench PRIVATE -Wall -Wextra)
# OpenMesh 9's PropertyT::push_back trips GCC 12's -Wmaybe-uninitialized when
# inlined into LoopT; the warning is in OpenMesh's header, not in our code.
set_source_files_properties(subdivision.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
target_link_libraries(wfc_bench PRIVATE wfc wfc_io draco::draco zstd::libzstd_shared OpenMeshCore OpenMeshTools)
if(meshoptimizer_FOUND)
  target_link_libraries(wfc_bench PRIVATE meshoptimizer::meshoptimizer)
  target_compile_definitions(wfc_bench PRIVATE WFC_BENCH_HAVE_MESHOPT=1)
else()
  message(STATUS "wfc_bench: meshoptimizer not found (apt-get install libmeshoptimizer-dev); the meshopt peer is left out")
endif()
# The heap counter replaces malloc; AddressSanitizer replaces it too, so the
# counter is compiled out under WFC_SANITIZE and memory columns read "n/a".
if(WFC_SANITIZE)
  target_compile_definitions(wfc_bench PRIVATE WFC_BENCH_NO_MEMORY_TRACKING=1)
endif()

# The top level enables testing only with WFC_BUILD_TESTS; enabling it here
# too makes `ctest --test-dir <build>/bench` work when the tests are off.
enable_testing()
add_test(NAME bench_quick COMMAND wfc_bench --quick --out ${CMAKE_CURRENT_BINARY_DIR}/quick)
set_tests_properties(bench_quick PROPERTIES FIXTURES_SETUP bench_quick_results)
add_test(NAME bench_quick_draco_split
         COMMAND ${CMAKE_COMMAND} -DCSV=${CMAKE_CURRENT_BINARY_DIR}/quick/results.csv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_draco_split.cmake)
set_tests_properties(bench_quick_draco_split PROPERTIES FIXTURES_REQUIRED bench_quick_results)

# Reconstruction throughput against mesh size (RECONSTRUCTION.md). It times
# the decoder's internal phases, so it links wfc_internal (codec/src).
add_executable(wfc_reconstruction_speed reconstruction_speed.cpp subdivision.cpp)
set_source_files_properties(subdivision.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
target_include_directories(wfc_reconstruction_speed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(wfc_reconstruction_speed PRIVATE -Wall -Wextra)
target_link_libraries(wfc_reconstruction_speed PRIVATE wfc_internal wfc_io OpenMeshCore OpenMeshTools)

# Per-stage decode time against Draco's (wfc_decode_profile --help); it reads
# the decoder's internal stage clock, so it links wfc_internal.
add_executable(wfc_decode_profile decode_profile.cpp peers/draco_peer.cpp cell_grid.cpp mesh_comparison.cpp)
target_include_directories(wfc_decode_profile PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(wfc_decode_profile PRIVATE -Wall -Wextra)
target_link_libraries(wfc_decode_profile PRIVATE wfc_internal wfc_io draco::draco)

# The large meshes as PLY files, for the browser race (web/bench/race.mjs).
add_executable(wfc_write_subdivided write_subdivided.cpp corpus.cpp subdivision.cpp)
target_include_directories(wfc_write_subdivided PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(wfc_write_subdivided PRIVATE -Wall -Wextra)
target_link_libraries(wfc_write_subdivided PRIVATE wfc_io wfc OpenMeshCore OpenMeshTools)

# Vertex attributes against Draco (ATTRIBUTES.md; README.md,
# "wfc_bench_attributes"). families.cpp needs subdivision.cpp (OpenMesh).
add_executable(wfc_bench_attributes
  attributes.cpp
  attribute_inputs.cpp
  attribute_check.cpp
  attribute_codecs.cpp
  attribute_runner.cpp
  attribute_report.cpp
  cell_grid.cpp
  mesh_comparison.cpp
  generated_meshes.cpp
  families.cpp
  corpus.cpp
  subdivision.cpp
  progress.cpp
)
target_include_directories(wfc_bench_attributes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(wfc_bench_attributes PRIVATE -Wall -Wextra)
target_link_libraries(wfc_bench_attributes PRIVATE wfc wfc_io draco::draco OpenMeshCore OpenMeshTools)
add_test(NAME bench_attributes_quick
         COMMAND wfc_bench_attributes --quick --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/attributes_quick)

# The coincident-vertex families (COINCIDENT.md; bench/coincident.sh runs them).
add_executable(wfc_coincident_meshes coincident.cpp)
target_compile_options(wfc_coincident_meshes PRIVATE -Wall -Wextra)
target_link_libraries(wfc_coincident_meshes PRIVATE wfc_io wfc)
