# The codec library wfc::wfc (src/, by stage: common -> prepare ->
# reconstruction -> streams -> container, with encoder.cpp and decoder.cpp
# on top), the mesh-file library wfc::io (io/) and the wfc CLI (cli/).
# Nothing here links anything but the C++ standard library (wfc::io
# compiles in tinygltf's header-only glTF parser: see below).
include(GNUInstallDirs)

set(wfc_codec_sources
  src/common/byte_io.cpp
  src/common/raw_bits.cpp
  src/common/crc32.cpp
  src/common/errors.cpp
  src/attributes/attribute_types.cpp
  src/attributes/attribute_coding.cpp
  src/attributes/octahedral.cpp
  src/prepare/quantization.cpp
  src/prepare/canonical_order.cpp
  src/prepare/traversal_order.cpp
  src/prepare/weld.cpp
  src/reconstruction/edge_graph.cpp
  src/reconstruction/candidate_listing.cpp
  src/reconstruction/reconstruction.cpp
  src/reconstruction/paper_stages.cpp
  src/reconstruction/propagation.cpp
  src/reconstruction/face_model.cpp
  src/reconstruction/corrections.cpp
  src/reconstruction/orientation.cpp
  src/streams/vertex_stream.cpp
  src/streams/vertex_prediction_order.cpp
  src/streams/edge_stream.cpp
  src/streams/correction_stream.cpp
  src/streams/winding_stream.cpp
  src/streams/order_stream.cpp
  src/streams/hint_stream.cpp
  src/streams/attribute_stream.cpp
  src/container/container.cpp
  src/encoder.cpp
  src/decoder.cpp
  src/verify.cpp
  src/default_mesh.cpp
  src/version.cpp
)

# One compilation of the sources, linked twice: into wfc (static or shared,
# exporting the public API only) and, for the white-box tests and tools that
# reach into the stages, into the static wfc_internal, which keeps every
# symbol.
add_library(wfc_objects OBJECT ${wfc_codec_sources})
target_include_directories(wfc_objects PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# -ffp-contract=off: dequantization is two roundings (format-spec 4); a fused
# multiply-add would decode other floats on FMA targets.
target_compile_options(wfc_objects PRIVATE -Wall -Wextra -ffp-contract=off)
# Position-independent for a shared build, and for a static one that goes
# into a shared object (the Python extension sets CMAKE_POSITION_INDEPENDENT_CODE).
if(BUILD_SHARED_LIBS OR CMAKE_POSITION_INDEPENDENT_CODE)
  set(wfc_pic ON)
else()
  set(wfc_pic OFF)
endif()
set_target_properties(wfc_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                             POSITION_INDEPENDENT_CODE ${wfc_pic})
if(BUILD_SHARED_LIBS)
  target_compile_definitions(wfc_objects PRIVATE WFC_BUILDING_SHARED)
endif()

add_library(wfc $<TARGET_OBJECTS:wfc_objects>)
add_library(wfc::wfc ALIAS wfc)
target_include_directories(wfc PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(wfc PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME wfc)

if(WFC_BUILD_TESTS OR WFC_BUILD_BENCH)
  add_library(wfc_internal STATIC $<TARGET_OBJECTS:wfc_objects>)
  target_include_directories(wfc_internal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()

include(CMakePackageConfigHelpers)
set(wfc_install_targets wfc)

if(WFC_BUILD_IO)
  add_library(wfc_io
    io/src/text_cursor.cpp
    io/src/file_content.cpp
    io/src/notices.cpp
    io/src/ply_header.cpp
    io/src/ply_reader.cpp
    io/src/obj_reader.cpp
    io/src/off_reader.cpp
    io/src/stl_reader.cpp
    io/src/mesh_writers.cpp
    io/src/gltf_library.cpp
    io/src/gltf_checks.cpp
    io/src/gltf_document.cpp
    io/src/gltf_wfc_primitives.cpp
    io/src/gltf_reader.cpp
    io/src/gltf_container.cpp
    io/src/gltf_writer.cpp
    io/src/gltf_compress.cpp
    io/src/mesh_file.cpp
  )
  add_library(wfc::io ALIAS wfc_io)
  target_include_directories(wfc_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/io/src)
  target_link_libraries(wfc_io PUBLIC wfc)
  target_compile_options(wfc_io PRIVATE -Wall -Wextra)
  # glTF: tinygltf (libtinygltf-dev) and the nlohmann JSON it parses with
  # (nlohmann-json3-dev), both headers only. gltf_library.cpp compiles
  # tinygltf's implementation into wfc_io (with images and tinygltf's own
  # file access switched off), rather than linking Debian's libtinygltf.so,
  # which is built with stb_image and its file functions: so wfc_io adds no
  # library to link and no image decoder to its attack surface.
  find_path(WFC_TINYGLTF_INCLUDE_DIR tiny_gltf.h)
  find_path(WFC_NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp)
  if(NOT WFC_TINYGLTF_INCLUDE_DIR OR NOT WFC_NLOHMANN_JSON_INCLUDE_DIR)
    message(FATAL_ERROR "wfc::io reads glTF with tinygltf: install libtinygltf-dev and nlohmann-json3-dev "
                        "(./setup.sh does)")
  endif()
  target_include_directories(wfc_io SYSTEM PRIVATE ${WFC_TINYGLTF_INCLUDE_DIR} ${WFC_NLOHMANN_JSON_INCLUDE_DIR})
  set_source_files_properties(io/src/gltf_library.cpp PROPERTIES COMPILE_OPTIONS "-w")
  set_target_properties(wfc_io PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                          VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                          EXPORT_NAME io)
  if(BUILD_SHARED_LIBS)
    target_compile_definitions(wfc_io PRIVATE WFC_BUILDING_SHARED)
  endif()

  add_executable(wfc_cli cli/main.cpp cli/file_io.cpp)
  set_target_properties(wfc_cli PROPERTIES OUTPUT_NAME wfc)
  target_link_libraries(wfc_cli PRIVATE wfc_io wfc)
  # `wfc --version`: the project's version from here, the format's from the library.
  target_compile_definitions(wfc_cli PRIVATE WFC_VERSION="${PROJECT_VERSION}")
  target_compile_options(wfc_cli PRIVATE -Wall -Wextra)
  list(APPEND wfc_install_targets wfc_io wfc_cli)
endif()

# cmake --install: headers, libraries, the CLI, a CMake package
# (find_package(wfc CONFIG) -> wfc::wfc, wfc::io) and pkg-config files.
install(TARGETS ${wfc_install_targets} EXPORT wfcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES include/wfc/wfc.h include/wfc/export.h include/wfc/verify.h include/wfc/default_mesh.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wfc)
if(WFC_BUILD_IO)
  install(FILES io/include/wfc/mesh_io.h io/include/wfc/gltf_compression.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wfc)
endif()
set(wfc_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/wfc)
install(EXPORT wfcTargets NAMESPACE wfc:: DESTINATION ${wfc_cmake_dir})
configure_package_config_file(wfcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/wfcConfig.cmake
                              INSTALL_DESTINATION ${wfc_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wfcConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wfcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/wfcConfigVersion.cmake
        DESTINATION ${wfc_cmake_dir})
configure_file(wfc.pc.in ${CMAKE_CURRENT_BINARY_DIR}/wfc.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wfc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(WFC_BUILD_IO)
  configure_file(wfc-io.pc.in ${CMAKE_CURRENT_BINARY_DIR}/wfc-io.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wfc-io.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
