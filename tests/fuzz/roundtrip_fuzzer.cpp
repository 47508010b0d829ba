// libFuzzer target: build a mesh from the fuzzer's bytes, encode it, decode
// it: the result must equal the input (wfc::verifyDecoded), and encoding
// twice must give identical bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cmath>
#include <cstring>

#include "wfc/verify.h"
#include "wfc/wfc.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const uint8_t mode = data[0];
  const uint32_t vertices = 1 + data[1] % 24;  // few vertices: many shared edges and 3-cycles
  const uint32_t more = data[1] / 24;          // 0..10: reconstruction, grid, attributes
  data += 2;
  size -= 2;
  wfc::EncodeOptions options;
  options.keep_order = mode & 1;
  options.lossless_positions = mode & 2;
  options.quantization_bits = 1 + (mode >> 3) % 30;
  options.level = (mode >> 2) & 1 ? 10 : 1;
  if (more & 1) options.reconstruction = wfc::Reconstruction::kPaper;
  if ((more & 2) && !options.lossless_positions) {
    // An explicit grid on which the lattice below is exact.
    options.explicit_grid = true;
    for (float& o : options.grid_origin) o = -1;
    options.grid_step = 0.5;
  }
  wfc::Mesh mesh;
  // Positions on a small integer lattice so that equal positions and exact
  // duplicates occur, as in real files.
  for (uint32_t i = 0; i < 3 * vertices; ++i) mesh.positions.push_back(float(i < size ? data[i] % 8 : i % 5));
  size_t offset = std::min<size_t>(size, 3 * vertices);
  for (size_t i = offset; i + 3 <= size && mesh.triangles.size() < 3 * 200; i += 3)
    for (int k = 0; k < 3; ++k) mesh.triangles.push_back(data[i + k] % vertices);

  if (more & 4) {
    // Attributes (format-spec 16) from the same bytes: normals (unit when
    // more & 8, else of any length: octahedral or grid), texture
    // coordinates on a coarse lattice, RGB colours, a small signed label.
    wfc::VertexAttribute normal, texcoord, color, label;
    normal.name = "normal", normal.kind = wfc::AttributeKind::kNormal, normal.components = 3;
    texcoord.name = "texcoord", texcoord.kind = wfc::AttributeKind::kTexCoord, texcoord.components = 2;
    color.name = "color", color.kind = wfc::AttributeKind::kColor, color.type = wfc::AttributeType::kUint8;
    color.components = 3;
    label.name = "label", label.type = wfc::AttributeType::kInt8;
    std::vector<float> n(3 * vertices), uv(2 * vertices);
    for (uint32_t v = 0; v < vertices; ++v) {
      float x = float(mesh.positions[3 * v]) - 3.5f, y = float(mesh.positions[3 * v + 1]) - 3.5f,
            z = float(mesh.positions[3 * v + 2]) - 3.5f;
      const float l = (more & 8) ? std::sqrt(x * x + y * y + z * z) : 1.0f;
      n[3 * v] = x / l, n[3 * v + 1] = y / l, n[3 * v + 2] = z / l;
      uv[2 * v] = float(v % 3) * 0.25f, uv[2 * v + 1] = mesh.positions[3 * v] * 0.125f;
      for (int c = 0; c < 3; ++c) color.data.push_back(uint8_t(mesh.positions[3 * v + c] * 31));
      label.data.push_back(uint8_t(int8_t(int(v % 5) - 2)));
    }
    normal.data.resize(n.size() * 4);
    std::memcpy(normal.data.data(), n.data(), normal.data.size());
    texcoord.data.resize(uv.size() * 4);
    std::memcpy(texcoord.data.data(), uv.data(), texcoord.data.size());
    mesh.attributes = {normal, texcoord, color, label};
    options.normal_bits = 2 + (mode >> 3) % 15;
    options.texcoord_bits = (mode >> 4) % 31;  // 0: raw
  }

  std::vector<uint8_t> first, second;
  wfc::Status st = wfc::encode(mesh, options, first);
  if (!st.ok()) {
    // Only a grid that cannot hold the mesh may be refused; this input has none.
    std::abort();
  }
  if (!wfc::encode(mesh, options, second).ok() || first != second) std::abort();
  wfc::Mesh decoded;
  if (!wfc::decode(first.data(), first.size(), wfc::DecodeLimits{}, decoded).ok()) std::abort();
  if (!wfc::verifyDecoded(mesh, options, decoded).ok()) std::abort();
  return 0;
}
