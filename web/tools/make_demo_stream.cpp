// Writes the demo page's default stream: the codec's built-in mesh (the
// trefoil knot tube of `wfc demo`) with per-vertex normals and colours,
// encoded with the default options by this tree's encoder, so that the demo
// always has the current format version and shows the attributes path.
// web/build.sh compiles it to wasm and runs it in node (NODERAWFS).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "wfc/default_mesh.h"
#include "wfc/wfc.h"

namespace {

constexpr int kSegments = 576;  // defaultMesh's defaults, named: the colour runs along the segments
constexpr int kSides = 16;

// Area-weighted face normals summed per vertex (the geometry's own normals,
// which the octahedral coding predicts almost exactly, format-spec 16.4).
wfc::VertexAttribute vertexNormals(const wfc::Mesh& m) {
  std::vector<double> sum(m.positions.size(), 0.0);
  for (size_t f = 0; f < m.triangleCount(); ++f) {
    const uint32_t* t = &m.triangles[3 * f];
    const float* a = &m.positions[3 * t[0]];
    const float* b = &m.positions[3 * t[1]];
    const float* c = &m.positions[3 * t[2]];
    const double e1[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
    const double e2[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) sum[3 * t[k] + d] += n[d];
  }
  wfc::VertexAttribute out;
  out.name = "normal";
  out.kind = wfc::AttributeKind::kNormal;
  out.type = wfc::AttributeType::kFloat32;
  out.components = 3;
  std::vector<float> values(sum.size());
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    const double* s = &sum[3 * v];
    const double length = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int d = 0; d < 3; ++d) values[3 * v + d] = float(length > 0 ? s[d] / length : (d == 2 ? 1.0 : 0.0));
  }
  out.data.resize(values.size() * sizeof(float));
  std::memcpy(out.data.data(), values.data(), out.data.size());
  return out;
}

// 8-bit RGB, gold to blue and back three times along the knot.
wfc::VertexAttribute vertexColors(const wfc::Mesh& m) {
  const double kPi = 3.14159265358979323846;
  const double gold[3] = {0xd9, 0xa4, 0x41}, blue[3] = {0x4a, 0x90, 0xd9};
  wfc::VertexAttribute out;
  out.name = "color";
  out.kind = wfc::AttributeKind::kColor;
  out.type = wfc::AttributeType::kUint8;
  out.components = 3;
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    const double t = double(v / kSides) / kSegments;
    const double w = 0.5 + 0.5 * std::cos(2 * kPi * 3 * t);
    for (int d = 0; d < 3; ++d) out.data.push_back(uint8_t(std::lround(w * gold[d] + (1 - w) * blue[d])));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_demo_stream OUT.wfc\n");
    return 2;
  }
  wfc::Mesh mesh = wfc::defaultMesh(kSegments, kSides);
  mesh.attributes.push_back(vertexNormals(mesh));
  mesh.attributes.push_back(vertexColors(mesh));
  std::vector<uint8_t> stream;
  wfc::Status st = wfc::encode(mesh, wfc::EncodeOptions{}, stream);
  if (!st.ok()) {
    std::fprintf(stderr, "make_demo_stream: %s (%s)\n", st.message.c_str(), wfc::errorName(st.code));
    return 1;
  }
  std::FILE* f = std::fopen(argv[1], "wb");
  if (!f || std::fwrite(stream.data(), 1, stream.size(), f) != stream.size() || std::fclose(f) != 0) {
    std::fprintf(stderr, "make_demo_stream: cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}
