# The wfc library: one file per concern (see ../shared STYLE: file -> mesh ->
# streams -> bytes). Only container.cpp talks to zstd; only mesh_io.cpp talks
# to OpenMesh.
add_library(wfc_codec STATIC
  src/errors.cpp
  src/byte_io.cpp
  src/crc32.cpp
  src/quantization.cpp
  src/canonical_order.cpp
  src/edge_graph.cpp
  src/triangle_enumeration.cpp
  src/reconstruction.cpp
  src/reconstruction_paper.cpp
  src/reconstruction_propagate.cpp
  src/hint_codec.cpp
  src/face_model.cpp
  src/corrections.cpp
  src/winding.cpp
  src/winding_v1.cpp
  src/vertex_codec.cpp
  src/parallelogram_codec.cpp
  src/edge_codec.cpp
  src/prediction_order.cpp
  src/traversal_order.cpp
  src/edge_front_codec.cpp
  src/order_codec.cpp
  src/container.cpp
  src/encoder.cpp
  src/decoder.cpp
  src/mesh_io.cpp
  src/verify.cpp
  src/default_mesh.cpp
)
set_target_properties(wfc_codec PROPERTIES OUTPUT_NAME wfc)
target_include_directories(wfc_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# -ffp-contract=off: dequantization is two roundings (format-spec 4); a fused
# multiply-add would decode other floats on FMA targets.
target_compile_options(wfc_codec PRIVATE -Wall -Wextra -ffp-contract=off)
# zstd and OpenMesh stay private: the public headers name none of their types.
target_link_libraries(wfc_codec PRIVATE zstd::libzstd_shared OpenMeshCore)

add_executable(wfc_cli cli/main.cpp cli/file_io.cpp)
set_target_properties(wfc_cli PROPERTIES OUTPUT_NAME wfc)
target_link_libraries(wfc_cli PRIVATE wfc_codec)
target_compile_options(wfc_cli PRIVATE -Wall -Wextra)
