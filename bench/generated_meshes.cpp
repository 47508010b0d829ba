#include <cmath>

#include "bench_mesh.h"
#include "wfc/default_mesh.h"

namespace wfc_bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Builder {
  wfc::Mesh mesh;
  uint32_t vertex(double x, double y, double z) {
    mesh.positions.insert(mesh.positions.end(), {float(x), float(y), float(z)});
    return uint32_t(mesh.vertexCount() - 1);
  }
  void face(uint32_t a, uint32_t b, uint32_t c) { mesh.triangles.insert(mesh.triangles.end(), {a, b, c}); }
};

wfc::Mesh wavyGrid(int n) {
  Builder b;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      b.vertex(double(i) / (n - 1), double(j) / (n - 1), 0.1 * std::sin(6.0 * i / n) * std::cos(5.0 * j / n));
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      uint32_t a = uint32_t(i * n + j), c = a + uint32_t(n);
      b.face(a, c, c + 1);
      b.face(a, c + 1, a + 1);
    }
  return b.mesh;
}

wfc::Mesh moebiusBand(int segments) {
  Builder b;
  for (int i = 0; i < segments; ++i) {
    double t = 2 * kPi * i / segments;
    for (int s = -1; s <= 1; s += 2) {
      double r = 1 + 0.3 * s * std::cos(t / 2);
      b.vertex(r * std::cos(t), r * std::sin(t), 0.3 * s * std::sin(t / 2));
    }
  }
  for (int i = 0; i < segments; ++i) {
    uint32_t a = uint32_t(2 * i), c = a + 1;
    // The last quad closes the band with a half twist: its far side swaps.
    uint32_t b0 = i + 1 < segments ? a + 2 : 1, d = i + 1 < segments ? a + 3 : 0;
    b.face(a, b0, d);
    b.face(a, d, c);
  }
  return b.mesh;
}

// Each piece is a case a peer handles by changing the mesh.
wfc::Mesh peerChangeCases() {
  Builder b;
  auto tetrahedron = [&](uint32_t a, uint32_t c, uint32_t d, uint32_t e) {
    b.face(a, d, c);
    b.face(a, c, e);
    b.face(a, e, d);
    b.face(c, d, e);
  };
  // Two closed tetrahedra sharing the apex: a non-manifold vertex.
  uint32_t apex = b.vertex(0, 0, 0);
  tetrahedron(apex, b.vertex(1, 0, -1), b.vertex(0, 1, -1), b.vertex(-1, -1, -1));
  tetrahedron(apex, b.vertex(1, 0, 1), b.vertex(-1, -1, 1), b.vertex(0, 1, 1));
  // Three triangles on one edge: a non-manifold edge.
  uint32_t e0 = b.vertex(3, 0, 0), e1 = b.vertex(3, 0, 1);
  b.face(e0, e1, b.vertex(4, 0, 0.5));
  b.face(e1, e0, b.vertex(2, 0.5, 0.5));
  b.face(e0, e1, b.vertex(3, 1, 0.5));
  // A face with a repeated vertex next to an ordinary one.
  uint32_t r0 = b.vertex(5, 0, 0), r1 = b.vertex(6, 0, 0), r2 = b.vertex(5.5, 1, 0);
  b.face(r0, r1, r2);
  b.face(r0, r0, r1);
  // The same face twice.
  uint32_t d0 = b.vertex(7, 0, 0), d1 = b.vertex(8, 0, 0), d2 = b.vertex(7.5, 1, 0);
  b.face(d0, d1, d2);
  b.face(d0, d1, d2);
  // A vertex no face uses.
  b.vertex(9, 9, 9);
  // Two vertices at one position (a texture seam), each in its own face.
  uint32_t s0 = b.vertex(10, 0, 0), s1 = b.vertex(10, 0, 0);
  uint32_t s2 = b.vertex(11, 0, 0), s3 = b.vertex(10, 1, 0), s4 = b.vertex(10, -1, 0);
  b.face(s0, s2, s3);
  b.face(s1, s4, s2);
  return b.mesh;
}

}  // namespace

std::vector<BenchMesh> generatedMeshes() {
  std::vector<BenchMesh> meshes;
  meshes.push_back({"trefoil_48x8", "generated", "wfc::defaultMesh(48, 8)", wfc::defaultMesh(48, 8), ""});
  meshes.push_back({"trefoil_default", "generated", "wfc::defaultMesh()", wfc::defaultMesh(), ""});
  meshes.push_back({"wavy_grid_40", "generated", "open 40x40 grid", wavyGrid(40), ""});
  meshes.push_back({"moebius_64", "generated", "Moebius band, not orientable", moebiusBand(64), ""});
  meshes.push_back({"peer_change_cases", "generated", "non-manifold, degenerate, duplicate, unreferenced, seam",
                    peerChangeCases(), ""});
  return meshes;
}

}  // namespace wfc_bench
