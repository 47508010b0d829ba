// wfc::weldVertices (wfc.h): merges copies of a vertex, as Draco's encoder
// does, for callers who do not need the input's vertex identity. Not part of
// encode(): the codec keeps every vertex (format-spec 1.1); welding is the
// caller's choice (the CLI's encode --weld).
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

Status weldVertices(Mesh& mesh, size_t* merged_count) {
  if (merged_count) *merged_count = 0;
  const size_t n = mesh.vertexCount();
  if (mesh.positions.size() != 3 * n)
    return Status::failure(Error::kInvalidMesh, "weld: positions are not x, y, z per vertex");
  for (uint32_t t : mesh.triangles)
    if (t >= n) return Status::failure(Error::kInvalidMesh, "weld: corner index " + std::to_string(t) + " out of range");
  for (const VertexAttribute& a : mesh.attributes)
    if (a.components < 1 || a.components > 4 || a.data.size() != n * attributeTypeSize(a.type) * a.components)
      return Status::failure(Error::kInvalidMesh, "weld: attribute '" + a.name + "' does not hold one value per vertex");
  // Each vertex's key: its position's float32 bits, then every attribute's
  // value bytes, so vertices merge only when all of these are bitwise equal
  // (+0.0 and -0.0 differ, as they do to the codec's lossless mode).
  size_t stride = 3 * sizeof(float);
  for (const VertexAttribute& a : mesh.attributes) stride += attributeTypeSize(a.type) * a.components;
  std::vector<char> keys(n * stride);
  for (size_t v = 0; v < n; ++v) {
    char* k = keys.data() + v * stride;
    std::memcpy(k, mesh.positions.data() + 3 * v, 3 * sizeof(float));
    k += 3 * sizeof(float);
    for (const VertexAttribute& a : mesh.attributes) {
      const size_t bytes = attributeTypeSize(a.type) * a.components;
      std::memcpy(k, a.data.data() + v * bytes, bytes);
      k += bytes;
    }
  }
  // The first vertex of each key stays, in input order; the others map to it.
  std::unordered_map<std::string_view, uint32_t> first;
  first.reserve(n);
  std::vector<uint32_t> to(n);
  std::vector<uint32_t> kept;
  kept.reserve(n);
  for (size_t v = 0; v < n; ++v) {
    auto it = first.emplace(std::string_view(keys.data() + v * stride, stride), uint32_t(kept.size())).first;
    if (it->second == kept.size()) kept.push_back(uint32_t(v));
    to[v] = it->second;
  }
  if (merged_count) *merged_count = n - kept.size();
  if (kept.size() == n) return Status::success();
  for (uint32_t& t : mesh.triangles) t = to[t];
  std::vector<float> positions(3 * kept.size());
  for (size_t i = 0; i < kept.size(); ++i) std::memcpy(&positions[3 * i], &mesh.positions[3 * size_t(kept[i])], 12);
  mesh.positions.swap(positions);
  for (VertexAttribute& a : mesh.attributes) {
    const size_t bytes = attributeTypeSize(a.type) * a.components;
    std::vector<uint8_t> data(kept.size() * bytes);
    for (size_t i = 0; i < kept.size(); ++i) std::memcpy(&data[i * bytes], &a.data[size_t(kept[i]) * bytes], bytes);
    a.data.swap(data);
  }
  return Status::success();
}

}  // namespace wfc
