// libFuzzer target: one mesh-file reader on arbitrary bytes. Compiled once
// per format (WFC_FUZZ_READ_FORMAT is a wfc::MeshFileFormat enumerator:
// fuzz_read_ply, fuzz_read_obj, fuzz_read_off, fuzz_read_stl, fuzz_read_gltf,
// fuzz_read_glb), so that each reader has a corpus and a coverage map of its
// own. readMesh reads from memory only: a .gltf's buffers must be data: URIs
// (an external file's URI is kMalformedFile before the loader opens
// anything), so the target never touches the file system.
//
// The reader's contract (wfc/mesh_io.h), each rule checked:
//   an error     is kMalformedFile or kInvalidMesh (glTF also
//                kUnsupportedFileFormat, kUnrepresentable and a wfc
//                stream's own errors), with a message, an empty mesh and no
//                notices;
//   a success    is a valid mesh (indices in range, finite positions, each
//                attribute's bytes = vertices x components x type size) and
//                every notice has a count and a message, one per kind;
//   written back (writeMesh, same format, binary and, for PLY and STL,
//                ASCII, dropping what the format cannot hold), it reads back
//                without notices to the same positions and triangles bit for
//                bit, and every attribute written reads back as itself;
//   small meshes encode losslessly and decode to themselves (verifyDecoded).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "wfc/mesh_io.h"
#include "wfc/verify.h"
#include "wfc/wfc.h"

#ifndef WFC_FUZZ_READ_FORMAT
#error "define WFC_FUZZ_READ_FORMAT as kPly, kObj, kOff, kStl, kGltf or kGlb"
#endif

namespace {

constexpr wfc::MeshFileFormat kFormat = wfc::MeshFileFormat::WFC_FUZZ_READ_FORMAT;

// Which rule broke (and the library's message, when there is one), then abort:
// libFuzzer and the replay driver report the input.
[[noreturn]] void fail(const char* rule, const std::string& detail = std::string()) {
  std::fprintf(stderr, "read_check: %s%s%s\n", rule, detail.empty() ? "" : ": ", detail.c_str());
  std::abort();
}

void checkValid(const wfc::Mesh& mesh, const char* which) {
  const std::string context = which;
  if (mesh.positions.size() % 3 != 0 || mesh.triangles.size() % 3 != 0)
    fail("array sizes are not multiples of 3", context);
  for (uint32_t v : mesh.triangles)
    if (v >= mesh.vertexCount()) fail("a triangle index is not below the vertex count", context);
  for (float x : mesh.positions)
    if (!std::isfinite(x)) fail("a position is not finite", context);
  for (const wfc::VertexAttribute& a : mesh.attributes) {
    if (uint8_t(a.kind) > uint8_t(wfc::AttributeKind::kGeneric) || uint8_t(a.type) > uint8_t(wfc::AttributeType::kUint32))
      fail("an attribute of unknown kind or type", a.name);
    if (a.components < 1 || a.components > 4) fail("an attribute with components outside 1..4", a.name);
    if (a.data.size() != mesh.vertexCount() * a.components * wfc::attributeTypeSize(a.type))
      fail("an attribute's data size is not vertices x components x type size", a.name);
    if (a.kind == wfc::AttributeKind::kNormal && (a.components != 3 || a.type != wfc::AttributeType::kFloat32))
      fail("a normal that is not 3 float32", a.name);
  }
}

bool isText(wfc::MeshFileFormat format, bool ascii) {
  return format == wfc::MeshFileFormat::kObj || format == wfc::MeshFileFormat::kOff || ascii;
}

// An attribute read back from what the writer made of `original`: the same
// bytes, but for what mesh_io.h says text cannot keep (a NaN's payload: "nan"
// reads back as the default NaN) and OBJ's texture set of 3 whose third
// values are all 0, which reads back with 2.
bool sameAttribute(const wfc::VertexAttribute& original, const wfc::VertexAttribute& back, bool text, size_t vertices) {
  if (original.type != back.type) return false;
  const bool float_values = original.type == wfc::AttributeType::kFloat32;
  uint32_t components = original.components;
  if (back.components != components) {
    if (!(kFormat == wfc::MeshFileFormat::kObj && original.kind == wfc::AttributeKind::kTexCoord &&
          components == 3 && back.components == 2))
      return false;
    for (size_t v = 0; v < vertices; ++v) {
      float w;
      std::memcpy(&w, original.data.data() + 4 * (3 * v + 2), 4);
      if (w != 0) return false;
    }
    components = 2;
  }
  const size_t size = wfc::attributeTypeSize(original.type);
  for (size_t v = 0; v < vertices; ++v) {
    for (uint32_t c = 0; c < components; ++c) {
      const uint8_t* a = original.data.data() + (v * original.components + c) * size;
      const uint8_t* b = back.data.data() + (v * back.components + c) * size;
      if (std::memcmp(a, b, size) == 0) continue;
      if (!float_values || !text) return false;
      float x, y;
      std::memcpy(&x, a, 4);
      std::memcpy(&y, b, 4);
      if (!(std::isnan(x) && std::isnan(y))) return false;
    }
  }
  return true;
}

void checkWrittenBack(const wfc::Mesh& mesh, bool ascii) {
  wfc::MeshWriteOptions options;
  options.ascii = ascii;
  options.drop_unrepresentable_attributes = true;
  std::string bytes;
  std::vector<wfc::MeshNotice> dropped;
  wfc::Status st = wfc::writeMesh(mesh, kFormat, options, bytes, dropped);
  if (!st.ok()) fail("writeMesh refused a mesh the reader made", st.message);
  wfc::Mesh back;
  std::vector<wfc::MeshNotice> notices;
  st = wfc::readMesh(bytes, kFormat, "written", back, notices);
  if (!st.ok()) fail("the written file does not read back", st.message);
  checkValid(back, "read back");
  // Shortest decimals read back exactly, and the writer puts nothing where
  // its reader would skip or drop it (MeshIo.whatWfcWritesReadsBackWithoutNotices).
  if (!notices.empty()) fail("the written file reads back with a notice", notices[0].message);
  // Positions and triangles bit for bit. STL holds no indices, but its
  // reader's welding (bitwise-equal corners, numbered in first appearance)
  // gives back a mesh the STL reader made: every vertex distinct and
  // referenced, in first-appearance order.
  if (back.positions.size() != mesh.positions.size() ||
      (!mesh.positions.empty() &&
       std::memcmp(back.positions.data(), mesh.positions.data(), 4 * mesh.positions.size()) != 0))
    fail(ascii ? "the ASCII file reads back to other positions" : "the file reads back to other positions");
  if (back.triangles != mesh.triangles)
    fail(ascii ? "the ASCII file reads back to other triangles" : "the file reads back to other triangles");
  // Every attribute is written (and reads back as itself) or dropped with a
  // notice.
  if (back.attributes.size() + dropped.size() != mesh.attributes.size())
    fail("attributes written plus dropped are not the mesh's",
         std::to_string(back.attributes.size()) + " + " + std::to_string(dropped.size()) + " of " +
             std::to_string(mesh.attributes.size()));
  std::vector<bool> used(mesh.attributes.size(), false);
  for (const wfc::VertexAttribute& b : back.attributes) {
    bool found = false;
    for (size_t i = 0; i < mesh.attributes.size() && !found; ++i) {
      const wfc::VertexAttribute& a = mesh.attributes[i];
      if (used[i] || a.name != b.name || a.kind != b.kind) continue;
      if (!sameAttribute(a, b, isText(kFormat, ascii), mesh.vertexCount()))
        fail("an attribute reads back with other values", a.name);
      used[i] = found = true;
    }
    if (!found) fail("an attribute read back that the mesh does not have", b.name);
  }
}

void checkEncodes(const wfc::Mesh& mesh) {
  if (mesh.vertexCount() > 4096 || mesh.triangleCount() > 4096) return;
  // wfc.h: attribute names are at most 255 bytes (the stream's length byte);
  // a PLY property name may be longer.
  for (const wfc::VertexAttribute& a : mesh.attributes)
    if (a.name.size() > 255) return;
  wfc::EncodeOptions options;
  options.lossless_positions = true;
  options.keep_order = true;
  options.normal_bits = options.texcoord_bits = options.color_bits = options.generic_bits = 0;
  options.level = 1;
  std::vector<uint8_t> stream;
  wfc::Status st = wfc::encode(mesh, options, stream);
  if (st.code == wfc::Error::kUnrepresentable) return;  // e.g. above the encoder's candidate limit
  if (!st.ok()) fail("the encoder refused a mesh the reader made", st.message);
  wfc::Mesh decoded;
  st = wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, decoded);
  if (!st.ok()) fail("the encoded mesh does not decode", st.message);
  st = wfc::verifyDecoded(mesh, options, decoded);
  if (!st.ok()) fail("the decoded mesh is not the mesh read", st.message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  wfc::Mesh mesh;
  // Something in the mesh and notices, to see that the reader replaces them.
  mesh.positions = {1, 2, 3};
  std::vector<wfc::MeshNotice> notices(1);
  wfc::Status st = wfc::readMesh(bytes, kFormat, "fuzz", mesh, notices);
  if (!st.ok()) {
    // glTF also refuses files compressed by another codec (kUnsupportedFileFormat)
    // and scenes of more vertices than a wfc::Mesh holds (kUnrepresentable), and
    // a damaged WFC_mesh_compression stream is that stream's error (truncated ..
    // limit_exceeded).
    const int code = int(st.code);
    const bool gltf_refusal =
        (kFormat == wfc::MeshFileFormat::kGltf || kFormat == wfc::MeshFileFormat::kGlb) &&
        (st.code == wfc::Error::kUnsupportedFileFormat || st.code == wfc::Error::kUnrepresentable ||
         (code >= int(wfc::Error::kTruncated) && code <= int(wfc::Error::kLimitExceeded) &&
          st.message.find("WFC_mesh_compression") != std::string::npos));
    if (st.code != wfc::Error::kMalformedFile && st.code != wfc::Error::kInvalidMesh && !gltf_refusal)
      fail("an error that is neither kMalformedFile nor kInvalidMesh", st.message);
    if (st.message.empty()) fail("an error without a message");
    if (!mesh.positions.empty() || !mesh.triangles.empty() || !mesh.attributes.empty())
      fail("an error that leaves a mesh", st.message);
    if (!notices.empty()) fail("an error that leaves notices", st.message);
    return 0;
  }
  checkValid(mesh, "read");
  for (size_t i = 0; i < notices.size(); ++i) {
    const wfc::MeshNotice& n = notices[i];
    if (n.count == 0) fail("a notice with a count of 0", n.message);
    if (n.message.empty()) fail("a notice without a message", wfc::meshNoticeName(n.kind));
    // A kind meshNoticeName does not know is one mesh_io.h does not list.
    if (std::string(wfc::meshNoticeName(n.kind)) == "unknown_notice") fail("a notice of unknown kind", n.message);
    for (size_t j = 0; j < i; ++j)
      if (notices[j].kind == n.kind) fail("two notices of one kind", wfc::meshNoticeName(n.kind));
  }
  checkWrittenBack(mesh, false);
  if (kFormat == wfc::MeshFileFormat::kPly || kFormat == wfc::MeshFileFormat::kStl) checkWrittenBack(mesh, true);
  checkEncodes(mesh);
  return 0;
}
