#include "test_meshes.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

namespace wfc_test {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double length(Vec3 a) { return std::sqrt(dot(a, a)); }

class MeshBuilder {
 public:
  uint32_t addVertex(double x, double y, double z) {
    mesh.positions.push_back(float(x));
    mesh.positions.push_back(float(y));
    mesh.positions.push_back(float(z));
    return uint32_t(mesh.vertexCount() - 1);
  }
  uint32_t addVertex(Vec3 p) { return addVertex(p.x, p.y, p.z); }

  Vec3 position(uint32_t v) const {
    return {mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
  }

  void addFace(uint32_t a, uint32_t b, uint32_t c) {
    mesh.triangles.push_back(a);
    mesh.triangles.push_back(b);
    mesh.triangles.push_back(c);
  }

  // Winds (a, b, c) so that its normal points away from `inside`, a point
  // strictly inside the convex piece the face bounds: orientation comes from
  // the geometry instead of hand-ordered corner lists.
  void addFaceAwayFrom(uint32_t a, uint32_t b, uint32_t c, Vec3 inside) {
    Vec3 pa = position(a), pb = position(b), pc = position(c);
    Vec3 normal = cross(pb - pa, pc - pa);
    double side = dot(normal, pa - inside);
    if (side == 0) throw std::logic_error("addFaceAwayFrom: inside point on the face plane");
    if (side > 0) {
      addFace(a, b, c);
    } else {
      addFace(a, c, b);
    }
  }

  // Quad a-b-c-d (cyclic), split along the diagonal a-c.
  void addQuadAwayFrom(uint32_t a, uint32_t b, uint32_t c, uint32_t d, Vec3 inside) {
    addFaceAwayFrom(a, b, c, inside);
    addFaceAwayFrom(a, c, d, inside);
  }

  Vec3 centroid(std::initializer_list<uint32_t> vertices) const {
    Vec3 sum;
    for (uint32_t v : vertices) sum = sum + position(v);
    return sum * (1.0 / double(vertices.size()));
  }

  wfc::Mesh mesh;
};

Triple sortedTriple(Triple t) {
  std::sort(t.begin(), t.end());
  return t;
}

bool isDegenerate(const Triple& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

Triple faceAt(const wfc::Mesh& mesh, size_t f) {
  return {mesh.triangles[3 * f], mesh.triangles[3 * f + 1], mesh.triangles[3 * f + 2]};
}

// Quad of the unit cube, corners as indices x + 2y + 4z, split along the
// diagonal through `pivot` (which must be a corner of the quad).
void addCubeQuad(MeshBuilder& builder, std::array<uint32_t, 4> quad, uint32_t pivot) {
  const Vec3 inside{0.5, 0.5, 0.5};
  while (quad[0] != pivot && quad[2] != pivot) std::rotate(quad.begin(), quad.begin() + 1, quad.end());
  builder.addQuadAwayFrom(quad[0], quad[1], quad[2], quad[3], inside);
}

// The six cube faces as cyclic quads, with the corner their diagonal uses.
wfc::Mesh cubeWithPivots(const std::array<uint32_t, 6>& pivots) {
  MeshBuilder builder;
  for (uint32_t v = 0; v < 8; ++v) builder.addVertex(v & 1, (v >> 1) & 1, (v >> 2) & 1);
  const std::array<std::array<uint32_t, 4>, 6> quads = {{
      {0, 2, 3, 1},  // z = 0
      {4, 5, 7, 6},  // z = 1
      {0, 1, 5, 4},  // y = 0
      {2, 6, 7, 3},  // y = 1
      {0, 4, 6, 2},  // x = 0
      {1, 3, 7, 5},  // x = 1
  }};
  for (size_t i = 0; i < quads.size(); ++i) addCubeQuad(builder, quads[i], pivots[i]);
  return builder.mesh;
}

// Appends `part` to `whole`, shifting its indices.
void appendMesh(wfc::Mesh& whole, const wfc::Mesh& part) {
  uint32_t base = uint32_t(whole.vertexCount());
  whole.positions.insert(whole.positions.end(), part.positions.begin(), part.positions.end());
  for (uint32_t v : part.triangles) whole.triangles.push_back(base + v);
}

// Three prisms mitred into a ring around the z axis; profile[i] = (radius,
// height) of profile vertex i at each corner, counter-clockwise as seen
// along the ring's direction of travel (orientation is fixed per face anyway).
wfc::Mesh triangularRing(const std::vector<std::pair<double, double>>& profile) {
  MeshBuilder builder;
  const uint32_t n = uint32_t(profile.size());
  for (int corner = 0; corner < 3; ++corner) {
    double angle = kPi / 2 + 2 * kPi * corner / 3;
    for (const auto& [radius, height] : profile) {
      builder.addVertex(radius * std::cos(angle), radius * std::sin(angle), height);
    }
  }
  for (uint32_t corner = 0; corner < 3; ++corner) {
    uint32_t here = corner * n, next = ((corner + 1) % 3) * n;
    // Each segment is convex (the hull of two corner sections), so its
    // centroid orients its faces.
    Vec3 inside;
    for (uint32_t i = 0; i < n; ++i) inside = inside + builder.position(here + i) + builder.position(next + i);
    inside = inside * (1.0 / (2 * n));
    for (uint32_t i = 0; i < n; ++i) {
      uint32_t j = (i + 1) % n;
      builder.addQuadAwayFrom(here + i, next + i, next + j, here + j, inside);
    }
  }
  return builder.mesh;
}

}  // namespace

// ---------------------------------------------------------------------------
// Generators.

wfc::Mesh icosphere(int level) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : points) p = p * (1.0 / length(p));
  std::vector<Triple> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                               {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                               {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                               {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<Edge, uint32_t> midpoints;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      Edge key{std::min(a, b), std::max(a, b)};
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      Vec3 m = (points[a] + points[b]) * 0.5;
      points.push_back(m * (1.0 / length(m)));
      uint32_t index = uint32_t(points.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<Triple> finer;
    for (const Triple& f : faces) {
      uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces.swap(finer);
  }
  MeshBuilder builder;
  for (const Vec3& p : points) builder.addVertex(p);
  for (const Triple& f : faces) builder.addFace(f[0], f[1], f[2]);
  return builder.mesh;
}

wfc::Mesh cube() { return cubeWithPivots({0, 7, 0, 7, 0, 7}); }

wfc::Mesh cubeWithTetrahedronDiagonals() {
  // Even corners 0, 3, 5, 6; each face holds two of them diagonally.
  return cubeWithPivots({0, 5, 0, 3, 0, 3});
}

wfc::Mesh tetrahedron() {
  MeshBuilder builder;
  builder.addVertex(1, 1, 1);
  builder.addVertex(1, -1, -1);
  builder.addVertex(-1, 1, -1);
  builder.addVertex(-1, -1, 1);
  Vec3 inside = builder.centroid({0, 1, 2, 3});
  builder.addFaceAwayFrom(0, 1, 2, inside);
  builder.addFaceAwayFrom(0, 3, 1, inside);
  builder.addFaceAwayFrom(0, 2, 3, inside);
  builder.addFaceAwayFrom(1, 3, 2, inside);
  return builder.mesh;
}

wfc::Mesh triangulatedGrid(int n, int m) {
  MeshBuilder builder;
  for (int j = 0; j <= m; ++j) {
    for (int i = 0; i <= n; ++i) builder.addVertex(i, j, 0);
  }
  auto at = [n](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      // Counter-clockwise seen from +z: normals point up.
      builder.addFace(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      builder.addFace(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return builder.mesh;
}

wfc::Mesh icosphereWithHole() {
  wfc::Mesh mesh = icosphere(2);
  mesh.triangles.erase(mesh.triangles.begin(), mesh.triangles.begin() + 3);
  return mesh;
}

wfc::Mesh twoDisjointSpheres() {
  wfc::Mesh first = icosphere(1);
  wfc::Mesh second = icosphere(1);
  for (size_t i = 0; i < second.positions.size(); i += 3) {
    second.positions[i] = second.positions[i] * 0.5f + 3.0f;
    second.positions[i + 1] = second.positions[i + 1] * 0.5f + 0.25f;
    second.positions[i + 2] = second.positions[i + 2] * 0.5f;
  }
  appendMesh(first, second);
  return first;
}

wfc::Mesh book(int pages) {
  MeshBuilder builder;
  builder.addVertex(0, 0, 0);
  builder.addVertex(0, 0, 1);
  for (int p = 0; p < pages; ++p) {
    double angle = 2 * kPi * p / pages;
    uint32_t v = builder.addVertex(std::cos(angle), std::sin(angle), 0.5);
    // Same winding for every page: with three or more pages no consistent
    // orientation exists anyway.
    builder.addFace(0, 1, v);
  }
  return builder.mesh;
}

wfc::Mesh tetrahedraSharingVertex() {
  MeshBuilder builder;
  builder.addVertex(0, 0, 0);
  for (double side : {1.0, -1.0}) {
    uint32_t a = builder.addVertex(2 * side, 1, 0);
    uint32_t b = builder.addVertex(2 * side, -1, 1);
    uint32_t c = builder.addVertex(2 * side, -1, -1);
    Vec3 inside = builder.centroid({0, a, b, c});
    builder.addFaceAwayFrom(0, a, b, inside);
    builder.addFaceAwayFrom(0, b, c, inside);
    builder.addFaceAwayFrom(0, c, a, inside);
    builder.addFaceAwayFrom(a, b, c, inside);
  }
  return builder.mesh;
}

wfc::Mesh trianglesSharingVertex() {
  MeshBuilder builder;
  builder.addVertex(0, 0, 0);
  builder.addVertex(1, 0, 0);
  builder.addVertex(1, 1, 0);
  builder.addVertex(-1, 0, 0.5);
  builder.addVertex(-1, -1, 0.5);
  builder.addFace(0, 1, 2);
  builder.addFace(0, 3, 4);
  return builder.mesh;
}

wfc::Mesh duplicateFaces() {
  wfc::Mesh mesh = tetrahedron();
  Triple f0 = faceAt(mesh, 0), f1 = faceAt(mesh, 1);
  for (int copy = 0; copy < 2; ++copy) mesh.triangles.insert(mesh.triangles.end(), f0.begin(), f0.end());
  // Same face, other first corner: keep_order must keep the corner too.
  mesh.triangles.insert(mesh.triangles.end(), {f1[1], f1[2], f1[0]});
  return mesh;
}

wfc::Mesh duplicateFaceOppositeWinding() {
  wfc::Mesh mesh = tetrahedron();
  Triple f0 = faceAt(mesh, 0);
  mesh.triangles.insert(mesh.triangles.end(), {f0[0], f0[2], f0[1]});
  return mesh;
}

wfc::Mesh facesWithRepeatedVertex() {
  wfc::Mesh mesh = tetrahedron();
  MeshBuilder builder;
  builder.mesh = mesh;
  uint32_t lonely_edge_end = builder.addVertex(0, 0, 2);   // joined to 0 by a degenerate face only
  uint32_t lonely_point = builder.addVertex(0, 2, 0);      // used by (a,a,a) only
  builder.addFace(0, 0, 1);                                // (a,a,b), edge 0-1 exists
  builder.addFace(2, 3, 3);                                // (a,b,b)
  builder.addFace(lonely_edge_end, 0, lonely_edge_end);    // (a,b,a), edge in no other face
  builder.addFace(3, 3, 3);                                // (a,a,a) on a used vertex
  builder.addFace(lonely_point, lonely_point, lonely_point);
  builder.addFace(0, 1, 0);                                // (0,0,1) again, rotated
  return builder.mesh;
}

wfc::Mesh isolatedVertices() {
  MeshBuilder builder;
  builder.addVertex(-0.5, 0.25, 0.75);  // unreferenced, first
  builder.addVertex(0, 0, 0);
  builder.addVertex(1, 0, 0);
  builder.addVertex(0, 1, 0);
  builder.addVertex(5, 5, 5);  // unreferenced, sets the bounding box max
  builder.addVertex(0.25, 0.25, -1);
  builder.addFace(1, 2, 3);
  return builder.mesh;
}

wfc::Mesh pointCloud() {
  MeshBuilder builder;
  builder.addVertex(0, 0, 0);
  builder.addVertex(1, 2, 3);
  builder.addVertex(-1, 0.5, 2);
  builder.addVertex(0.125, -3, 1);
  builder.addVertex(2, 2, -2);
  return builder.mesh;
}

wfc::Mesh emptyMesh() { return wfc::Mesh{}; }

wfc::Mesh singleTriangle() {
  MeshBuilder builder;
  builder.addVertex(0, 0, 0);
  builder.addVertex(1, 0, 0);
  builder.addVertex(0, 1, 0);
  builder.addFace(0, 1, 2);
  return builder.mesh;
}

wfc::Mesh fourDCube() {
  MeshBuilder builder;
  // Outer corners 0..7 and inner corners 8..15, bit 0 = x, bit 1 = y, bit 2 = z.
  for (double half : {2.0, 1.0}) {
    for (uint32_t v = 0; v < 8; ++v) {
      builder.addVertex(v & 1 ? half : -half, v & 2 ? half : -half, v & 4 ? half : -half);
    }
  }
  auto outer = [](uint32_t bits) { return bits; };
  auto inner = [](uint32_t bits) { return bits + 8; };
  // The solid is the four frusta between the outer and inner cube faces
  // normal to x and y; each is convex, so its centre orients its faces.
  struct Frustum {
    int axis;  // 0 = x, 1 = y
    uint32_t side;  // 0 or 1: which face along that axis
  };
  for (Frustum frustum : {Frustum{0, 1}, Frustum{0, 0}, Frustum{1, 1}, Frustum{1, 0}}) {
    uint32_t axis_bit = 1u << frustum.axis, other_bit = 1u << (1 - frustum.axis);
    uint32_t fixed = frustum.side ? axis_bit : 0;
    Vec3 inside;
    (frustum.axis == 0 ? inside.x : inside.y) = frustum.side ? 1.5 : -1.5;
    // Corners of the frustum's outer/inner face in cyclic order (other axis, z).
    std::array<uint32_t, 4> ring = {fixed, fixed | other_bit, fixed | other_bit | 4, fixed | 4};
    builder.addQuadAwayFrom(outer(ring[0]), outer(ring[1]), outer(ring[2]), outer(ring[3]), inside);
    builder.addQuadAwayFrom(inner(ring[0]), inner(ring[1]), inner(ring[2]), inner(ring[3]), inside);
    // Its slanted faces towards the tunnel mouths (z = +-), shared with the
    // removed z frusta, are boundary; those towards x/y neighbours are not.
    for (uint32_t z : {0u, 4u}) {
      uint32_t a = fixed | z, b = fixed | other_bit | z;
      builder.addQuadAwayFrom(outer(a), outer(b), inner(b), inner(a), inside);
    }
  }
  return builder.mesh;
}

wfc::Mesh triangularRingTriangularProfile() {
  return triangularRing({{1.0, 0.0}, {3.0, 0.0}, {2.0, 1.5}});
}

wfc::Mesh triangularRingSquareProfile() {
  return triangularRing({{1.0, 0.0}, {3.0, 0.0}, {3.0, 2.0}, {1.0, 2.0}});
}

namespace {

// A, B, C in the plane z = 0, centred on the z axis.
MeshBuilder tetrahedraBase() {
  MeshBuilder builder;
  builder.addVertex(1, 0, 0);
  builder.addVertex(-0.5, 0.8660254037844386, 0);
  builder.addVertex(-0.5, -0.8660254037844386, 0);
  return builder;
}

// The three side faces of T_ABC<apex>, wound away from (outward) or towards
// its inside.
void addTetrahedronSides(MeshBuilder& builder, uint32_t apex, bool outward) {
  Vec3 inside = builder.centroid({0, 1, 2, apex});
  for (auto [a, b] : {Edge{0, 1}, Edge{1, 2}, Edge{2, 0}}) {
    builder.addFaceAwayFrom(a, b, apex, inside);
    if (!outward) {
      uint32_t* f = &builder.mesh.triangles[builder.mesh.triangles.size() - 3];
      std::swap(f[1], f[2]);
    }
  }
}

}  // namespace

wfc::Mesh tetrahedraUnion() {
  MeshBuilder builder = tetrahedraBase();
  uint32_t d = builder.addVertex(0, 0, 1.5);
  uint32_t e = builder.addVertex(0, 0, -1.5);
  addTetrahedronSides(builder, d, true);
  addTetrahedronSides(builder, e, true);
  return builder.mesh;
}

wfc::Mesh tetrahedraDifference() {
  MeshBuilder builder = tetrahedraBase();
  uint32_t d = builder.addVertex(0, 0, 2.0);
  uint32_t e = builder.addVertex(0.1, 0.05, 1.0);  // inside T_ABCD
  addTetrahedronSides(builder, d, true);
  // The dent's walls face into the removed T_ABCE.
  addTetrahedronSides(builder, e, false);
  return builder.mesh;
}

wfc::Mesh threeTetrahedraOnFace() {
  MeshBuilder builder = tetrahedraBase();
  uint32_t d = builder.addVertex(0, 0, 1.5);
  uint32_t e = builder.addVertex(0, 0, -1.5);
  uint32_t f = builder.addVertex(0, 0, 3.0);  // T_ABCD lies inside T_ABCF
  addTetrahedronSides(builder, d, true);
  addTetrahedronSides(builder, e, true);
  addTetrahedronSides(builder, f, true);
  return builder.mesh;
}

wfc::Mesh twoSegmentPrism() {
  MeshBuilder builder;
  const double profile[3][2] = {{0, 0}, {1, 0}, {0.5, 0.9}};
  for (int section = 0; section < 3; ++section) {
    for (const auto& p : profile) builder.addVertex(section, p[0], p[1]);
  }
  const Vec3 inside{1, 0.5, 0.3};  // the prism is convex
  builder.addFaceAwayFrom(0, 1, 2, inside);
  builder.addFaceAwayFrom(6, 7, 8, inside);
  for (uint32_t section = 0; section < 2; ++section) {
    for (uint32_t j = 0; j < 3; ++j) {
      uint32_t k = (j + 1) % 3;
      builder.addQuadAwayFrom(3 * section + j, 3 * section + k, 3 * (section + 1) + k,
                              3 * (section + 1) + j, inside);
    }
  }
  return builder.mesh;
}

wfc::Mesh paperFig9JoinedTetrahedra() {
  MeshBuilder builder;
  builder.addVertex(0, 0, 0);    // A, ID 1
  builder.addVertex(3, -2, 2);   // B, ID 2
  builder.addVertex(1, 1, 1);    // C, ID 3
  builder.addVertex(2, 2, -1);   // D, ID 4
  builder.addVertex(4, -2, 3);   // E, ID 5
  // A and E lie on opposite sides of BCD, so each tetrahedron's outward
  // faces are outward faces of the union.
  Vec3 first = builder.centroid({0, 1, 2, 3});
  builder.addFaceAwayFrom(0, 1, 2, first);
  builder.addFaceAwayFrom(0, 1, 3, first);
  builder.addFaceAwayFrom(0, 2, 3, first);
  Vec3 second = builder.centroid({1, 2, 3, 4});
  builder.addFaceAwayFrom(1, 2, 4, second);
  builder.addFaceAwayFrom(1, 3, 4, second);
  builder.addFaceAwayFrom(2, 3, 4, second);
  return builder.mesh;
}

std::vector<Edge> paperTable1Edges() {
  return {{1, 2}, {1, 3}, {1, 4}, {2, 3}, {2, 4}, {2, 5}, {3, 4}, {3, 5}, {4, 5}};
}

wfc::Mesh csaszarTorus() {
  MeshBuilder builder;
  for (int i = 0; i < 7; ++i) {
    double around = 2 * kPi * i / 7, tube = 2 * kPi * ((3 * i) % 7) / 7;
    double radius = 2 + std::cos(tube);
    builder.addVertex(radius * std::cos(around), radius * std::sin(around), std::sin(tube));
  }
  for (uint32_t i = 0; i < 7; ++i) {
    // Directed edge steps +1, +2, +4 in the first family and +3, +6, +5 in
    // the second: every directed edge once, so the winding is consistent.
    builder.addFace(i, (i + 1) % 7, (i + 3) % 7);
    builder.addFace(i, (i + 3) % 7, (i + 2) % 7);
  }
  return builder.mesh;
}

wfc::Mesh stackedTriangulation(int depth) {
  MeshBuilder builder;
  builder.mesh = tetrahedron();
  std::vector<Triple> faces;
  for (size_t f = 0; f < builder.mesh.triangleCount(); ++f) faces.push_back(faceAt(builder.mesh, f));
  for (int level = 0; level < depth; ++level) {
    std::vector<Triple> finer;
    for (const Triple& f : faces) {
      Vec3 a = builder.position(f[0]), b = builder.position(f[1]), c = builder.position(f[2]);
      Vec3 normal = cross(b - a, c - a);
      double area2 = length(normal);
      // Pushed outward a little so that each split adds volume and the
      // split face stays a 3-cycle but no longer a face.
      Vec3 apex = (a + b + c) * (1.0 / 3) + normal * (0.15 / std::sqrt(area2));
      uint32_t p = builder.addVertex(apex);
      finer.push_back({f[0], f[1], p});
      finer.push_back({f[1], f[2], p});
      finer.push_back({f[2], f[0], p});
    }
    faces.swap(finer);
  }
  builder.mesh.triangles.clear();
  for (const Triple& f : faces) builder.addFace(f[0], f[1], f[2]);
  return builder.mesh;
}

wfc::Mesh coincidentVertices() {
  MeshBuilder builder;
  builder.mesh = cube();
  uint32_t seam = builder.addVertex(1, 1, 1);  // same position as corner 7
  builder.addVertex(0, 0, 0);                  // unreferenced, same position as corner 0
  for (size_t f = 0; f < builder.mesh.triangleCount(); ++f) {
    uint32_t* corners = &builder.mesh.triangles[3 * f];
    bool on_x1 = true;
    for (int k = 0; k < 3; ++k) on_x1 = on_x1 && (corners[k] & 1);
    if (!on_x1) continue;
    for (int k = 0; k < 3; ++k) {
      if (corners[k] == 7) corners[k] = seam;
    }
  }
  return builder.mesh;
}

wfc::Mesh mobiusStrip(int segments) {
  MeshBuilder builder;
  const double radius = 2, width = 0.8;
  for (int i = 0; i < segments; ++i) {
    double around = 2 * kPi * i / segments, twist = around / 2;
    for (int s = 0; s < 2; ++s) {
      double offset = (s - 0.5) * width;
      double r = radius + offset * std::cos(twist);
      builder.addVertex(r * std::cos(around), r * std::sin(around), offset * std::sin(twist));
    }
  }
  for (int i = 0; i < segments; ++i) {
    uint32_t a = 2 * i, d = 2 * i + 1, b, c;
    if (i + 1 < segments) {
      b = 2 * (i + 1);
      c = 2 * (i + 1) + 1;
    } else {
      b = 1;  // after half a turn the strip's sides swap
      c = 0;
    }
    builder.addFace(a, b, c);
    builder.addFace(a, c, d);
  }
  return builder.mesh;
}

wfc::Mesh inconsistentlyOrientedSphere() {
  wfc::Mesh mesh = icosphere(1);
  for (size_t f = 0; f < mesh.triangleCount(); f += 5) std::swap(mesh.triangles[3 * f + 1], mesh.triangles[3 * f + 2]);
  return mesh;
}

wfc::Mesh specialFloats() {
  wfc::Mesh mesh;
  mesh.positions = {-0.0f,       0.0f,        1e-40f,  // subnormal
                    1.0f,        -0.0f,       -std::numeric_limits<float>::denorm_min(),
                    0.0f,        1.0f,        0.0f,
                    1.0f / 3.0f, 1.0f / 7.0f, 1.0f};
  MeshBuilder builder;
  builder.mesh = mesh;
  Vec3 inside = builder.centroid({0, 1, 2, 3});
  builder.addFaceAwayFrom(0, 1, 2, inside);
  builder.addFaceAwayFrom(0, 3, 1, inside);
  builder.addFaceAwayFrom(0, 2, 3, inside);
  builder.addFaceAwayFrom(1, 3, 2, inside);
  return builder.mesh;
}

// ---------------------------------------------------------------------------
// Registry.

const std::vector<NamedMesh>& allTestMeshes() {
  static const std::vector<NamedMesh> meshes = [] {
    std::vector<NamedMesh> list;
    auto add = [&list](std::string name, wfc::Mesh mesh, size_t false_triangles, bool closed_outward,
                       bool repeated_vertex = false, bool coincident = false) {
      NamedMesh entry;
      entry.name = std::move(name);
      entry.mesh = std::move(mesh);
      entry.false_triangles = false_triangles;
      entry.closed_outward = closed_outward;
      entry.has_repeated_vertex_faces = repeated_vertex;
      entry.has_coincident_vertices = coincident;
      list.push_back(std::move(entry));
    };
    add("icosphere2", icosphere(2), 0, true);
    add("cube", cube(), 0, true);
    add("cube_tetrahedron_diagonals", cubeWithTetrahedronDiagonals(), 4, true);
    add("tetrahedron", tetrahedron(), 0, true);
    add("grid_4x3", triangulatedGrid(4, 3), 0, false);
    add("icosphere_with_hole", icosphereWithHole(), 1, false);
    add("two_spheres", twoDisjointSpheres(), 0, true);
    add("book3", book(3), 0, false);
    add("book4", book(4), 0, false);
    add("book5", book(5), 0, false);
    add("tetrahedra_sharing_vertex", tetrahedraSharingVertex(), 0, true);
    add("triangles_sharing_vertex", trianglesSharingVertex(), 0, false);
    add("duplicate_faces", duplicateFaces(), 0, false);
    add("duplicate_face_opposite_winding", duplicateFaceOppositeWinding(), 0, false);
    add("repeated_vertex_faces", facesWithRepeatedVertex(), 0, false, true);
    add("isolated_vertices", isolatedVertices(), 0, false);
    add("point_cloud", pointCloud(), 0, false);
    add("empty", emptyMesh(), 0, false);
    add("single_triangle", singleTriangle(), 0, false);
    add("four_d_cube", fourDCube(), 0, true);
    add("ring_triangular_profile", triangularRingTriangularProfile(), 9, true);
    add("ring_square_profile", triangularRingSquareProfile(), 4, true);
    add("tetrahedra_union", tetrahedraUnion(), 1, true);
    add("tetrahedra_difference", tetrahedraDifference(), 1, true);
    add("three_tetrahedra_on_face", threeTetrahedraOnFace(), 1, false);
    add("two_segment_prism", twoSegmentPrism(), 1, true);
    add("paper_fig9", paperFig9JoinedTetrahedra(), 1, true);
    add("csaszar_torus", csaszarTorus(), 21, false);
    add("stacked_depth4", stackedTriangulation(4), 160, true);
    add("icosphere5", icosphere(5), 0, true);
    add("coincident_vertices", coincidentVertices(), 0, false, false, true);
    add("mobius_strip", mobiusStrip(8), 0, false);
    add("flipped_faces", inconsistentlyOrientedSphere(), 0, false);
    add("special_floats", specialFloats(), 0, true);
    return list;
  }();
  return meshes;
}

const NamedMesh& testMesh(const std::string& name) {
  for (const NamedMesh& entry : allTestMeshes()) {
    if (entry.name == name) return entry;
  }
  throw std::invalid_argument("no test mesh named " + name);
}

// ---------------------------------------------------------------------------
// Mesh facts.

Triple canonicalTriple(Triple t) {
  Triple best = t;
  for (int r = 1; r < 3; ++r) {
    Triple rotated = {t[r], t[(r + 1) % 3], t[(r + 2) % 3]};
    best = std::min(best, rotated);
  }
  return best;
}

std::vector<Triple> canonicalFaces(const wfc::Mesh& mesh) {
  std::vector<Triple> faces;
  faces.reserve(mesh.triangleCount());
  for (size_t f = 0; f < mesh.triangleCount(); ++f) faces.push_back(canonicalTriple(faceAt(mesh, f)));
  std::sort(faces.begin(), faces.end());
  return faces;
}

std::vector<Edge> uniqueEdges(const wfc::Mesh& mesh) {
  std::vector<Edge> edges;
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    Triple t = faceAt(mesh, f);
    for (int k = 0; k < 3; ++k) {
      uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

std::vector<Triple> triangleCycles(const std::vector<Edge>& edges) {
  std::map<uint32_t, std::set<uint32_t>> adjacent;
  for (const Edge& e : edges) {
    adjacent[e.first].insert(e.second);
    adjacent[e.second].insert(e.first);
  }
  std::vector<Triple> cycles;
  for (const Edge& e : edges) {
    const std::set<uint32_t>& low = adjacent[e.first];
    for (uint32_t c : adjacent[e.second]) {
      if (c > e.second && low.count(c)) cycles.push_back({e.first, e.second, c});
    }
  }
  std::sort(cycles.begin(), cycles.end());
  return cycles;
}

std::vector<Triple> falseTriangles(const wfc::Mesh& mesh) {
  std::set<Triple> faces;
  for (size_t f = 0; f < mesh.triangleCount(); ++f) faces.insert(sortedTriple(faceAt(mesh, f)));
  std::vector<Triple> result;
  for (const Triple& cycle : triangleCycles(uniqueEdges(mesh))) {
    if (!faces.count(cycle)) result.push_back(cycle);
  }
  return result;
}

std::vector<std::pair<Edge, int>> edgeFaceCounts(const wfc::Mesh& mesh) {
  std::map<Edge, int> counts;
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    Triple t = faceAt(mesh, f);
    std::set<Edge> edges;
    for (int k = 0; k < 3; ++k) {
      uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a != b) edges.emplace(std::min(a, b), std::max(a, b));
    }
    for (const Edge& e : edges) ++counts[e];
  }
  return {counts.begin(), counts.end()};
}

double signedVolume(const wfc::Mesh& mesh) {
  double volume = 0;
  auto at = [&mesh](uint32_t v) {
    return Vec3{mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
  };
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    Triple t = faceAt(mesh, f);
    volume += dot(at(t[0]), cross(at(t[1]), at(t[2]))) / 6;
  }
  return volume;
}

bool isConsistentlyOrientedClosed(const wfc::Mesh& mesh) {
  std::map<Edge, int> directed;  // ordered pair, not normalized
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    Triple t = faceAt(mesh, f);
    if (isDegenerate(t)) return false;
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------
// Transforms.

wfc::Mesh shuffleFaces(const wfc::Mesh& mesh, uint32_t seed) {
  // Own Fisher-Yates over mt19937 (whose output the standard fixes) so the
  // shuffled mesh is the same with every standard library.
  std::mt19937 rng(seed);
  std::vector<size_t> order(mesh.triangleCount());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  // Small inputs can draw the identity (seed 777 does for 3 and 4 items);
  // a transform that changes nothing would make its test vacuous.
  if (std::is_sorted(order.begin(), order.end())) std::reverse(order.begin(), order.end());
  wfc::Mesh out;
  out.positions = mesh.positions;
  for (size_t f : order) {
    Triple t = faceAt(mesh, f);
    out.triangles.insert(out.triangles.end(), t.begin(), t.end());
  }
  return out;
}

wfc::Mesh rotateCorners(const wfc::Mesh& mesh) {
  wfc::Mesh out;
  out.positions = mesh.positions;
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    Triple t = faceAt(mesh, f);
    size_t r = (f + 1) % 3;
    out.triangles.insert(out.triangles.end(), {t[r], t[(r + 1) % 3], t[(r + 2) % 3]});
  }
  return out;
}

wfc::Mesh permuteVertices(const wfc::Mesh& mesh, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint32_t> to(mesh.vertexCount());
  for (size_t i = 0; i < to.size(); ++i) to[i] = uint32_t(i);
  for (size_t i = to.size(); i > 1; --i) std::swap(to[i - 1], to[rng() % i]);
  if (std::is_sorted(to.begin(), to.end())) std::reverse(to.begin(), to.end());
  wfc::Mesh out;
  out.positions.resize(mesh.positions.size());
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    for (int k = 0; k < 3; ++k) out.positions[3 * to[v] + k] = mesh.positions[3 * v + k];
  }
  out.triangles.reserve(mesh.triangles.size());
  for (uint32_t v : mesh.triangles) out.triangles.push_back(to[v]);
  return out;
}

// ---------------------------------------------------------------------------
// Grids and comparisons.

Grid dracoGrid(const wfc::Mesh& mesh, int bits) {
  Grid grid;
  if (mesh.vertexCount() == 0) return grid;
  double low[3], high[3];
  for (int k = 0; k < 3; ++k) low[k] = high[k] = mesh.positions[k];
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    for (int k = 0; k < 3; ++k) {
      low[k] = std::min(low[k], double(mesh.positions[3 * v + k]));
      high[k] = std::max(high[k], double(mesh.positions[3 * v + k]));
    }
  }
  double extent = 0;
  for (int k = 0; k < 3; ++k) {
    grid.origin[k] = low[k];
    extent = std::max(extent, high[k] - low[k]);
  }
  grid.step = extent / double((uint64_t(1) << bits) - 1);
  return grid;
}

PositionCheck losslessCheck() {
  PositionCheck check;
  check.lossless = true;
  return check;
}

PositionCheck quantizedCheck(const wfc::Mesh& original, int bits) {
  PositionCheck check;
  check.grid = dracoGrid(original, bits);
  return check;
}

namespace {

std::string describePosition(const float* p) {
  std::ostringstream out;
  out.precision(9);
  out << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return out.str();
}

std::string describeTriple(const Triple& t) {
  std::ostringstream out;
  out << "(" << t[0] << ", " << t[1] << ", " << t[2] << ")";
  return out.str();
}

// Largest coordinate magnitude: the scale of float rounding in positions.
double magnitude(const wfc::Mesh& mesh) {
  double m = 0;
  for (float x : mesh.positions) m = std::max(m, double(std::fabs(x)));
  return m;
}

// Half a step, plus what float32 rounding of origin + k * step may add.
double tolerance(const PositionCheck& check, double scale) {
  return check.grid.step * 0.5 * (1 + 1e-6) + 4 * double(FLT_EPSILON) * scale;
}

bool samePositionBits(const float* a, const float* b) { return std::memcmp(a, b, 3 * sizeof(float)) == 0; }

double chebyshev(const float* a, const float* b) {
  double d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::fabs(double(a[k]) - double(b[k])));
  return d;
}

::testing::AssertionResult checkCounts(const wfc::Mesh& original, const wfc::Mesh& decoded) {
  if (decoded.positions.size() % 3 != 0 || decoded.triangles.size() % 3 != 0) {
    return ::testing::AssertionFailure() << "decoded arrays are not whole triples: " << decoded.positions.size()
                                         << " floats, " << decoded.triangles.size() << " indices";
  }
  if (decoded.vertexCount() != original.vertexCount()) {
    return ::testing::AssertionFailure() << "vertex count " << decoded.vertexCount() << ", expected "
                                         << original.vertexCount();
  }
  if (decoded.triangleCount() != original.triangleCount()) {
    return ::testing::AssertionFailure() << "triangle count " << decoded.triangleCount() << ", expected "
                                         << original.triangleCount();
  }
  for (size_t i = 0; i < decoded.triangles.size(); ++i) {
    if (decoded.triangles[i] >= decoded.vertexCount()) {
      return ::testing::AssertionFailure() << "decoded corner " << i << " names vertex " << decoded.triangles[i]
                                           << " of " << decoded.vertexCount();
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace

::testing::AssertionResult sameMeshInOrder(const wfc::Mesh& original, const wfc::Mesh& decoded,
                                           const PositionCheck& check) {
  ::testing::AssertionResult counts = checkCounts(original, decoded);
  if (!counts) return counts;
  double tol = tolerance(check, magnitude(original));
  for (size_t v = 0; v < original.vertexCount(); ++v) {
    const float* a = &original.positions[3 * v];
    const float* b = &decoded.positions[3 * v];
    bool ok = check.lossless ? samePositionBits(a, b) : chebyshev(a, b) <= tol;
    if (!ok) {
      return ::testing::AssertionFailure()
             << "vertex " << v << " decoded at " << describePosition(b) << ", original " << describePosition(a)
             << (check.lossless ? " (lossless: bits differ)" : "") << ", allowed distance " << tol;
    }
  }
  for (size_t f = 0; f < original.triangleCount(); ++f) {
    Triple a = faceAt(original, f), b = faceAt(decoded, f);
    if (a != b) {
      return ::testing::AssertionFailure() << "face " << f << " decoded as " << describeTriple(b) << ", original "
                                           << describeTriple(a);
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult sameMeshUpToVertexPermutation(const wfc::Mesh& original, const wfc::Mesh& decoded,
                                                         const PositionCheck& check) {
  ::testing::AssertionResult counts = checkCounts(original, decoded);
  if (!counts) return counts;
  const size_t n = original.vertexCount();

  // Position classes of the original: bits when lossless, values otherwise
  // (-0 and +0 are one point on a grid).
  using Key = std::array<uint32_t, 3>;
  auto keyOf = [&check](const float* p) {
    Key key;
    for (int k = 0; k < 3; ++k) {
      float x = check.lossless ? p[k] : p[k] + 0.0f;
      std::memcpy(&key[k], &x, sizeof(float));
    }
    return key;
  };
  std::map<Key, uint32_t> class_of_key;
  std::vector<uint32_t> original_class(n);
  std::vector<uint32_t> representative;  // class -> an original vertex
  for (size_t v = 0; v < n; ++v) {
    Key key = keyOf(&original.positions[3 * v]);
    auto [it, inserted] = class_of_key.emplace(key, uint32_t(representative.size()));
    if (inserted) representative.push_back(uint32_t(v));
    original_class[v] = it->second;
  }

  // Classes by nominal grid cell, to find the one within half a step.
  const double step = check.grid.step;
  const double tol = tolerance(check, magnitude(original));
  using Cell = std::array<int64_t, 3>;
  auto cellOf = [&check, step](const float* p) {
    Cell cell;
    for (int k = 0; k < 3; ++k) cell[k] = int64_t(std::floor((double(p[k]) - check.grid.origin[k]) / step + 0.5));
    return cell;
  };
  std::map<Cell, std::vector<uint32_t>> classes_in_cell;
  if (!check.lossless && step > 0) {
    for (uint32_t c = 0; c < representative.size(); ++c) {
      classes_in_cell[cellOf(&original.positions[3 * representative[c]])].push_back(c);
    }
  }

  std::vector<uint32_t> decoded_class(n);
  for (size_t v = 0; v < n; ++v) {
    const float* p = &decoded.positions[3 * v];
    if (check.lossless) {
      auto it = class_of_key.find(keyOf(p));
      if (it == class_of_key.end()) {
        return ::testing::AssertionFailure() << "decoded vertex " << v << " at " << describePosition(p)
                                             << " has the bits of no original vertex";
      }
      decoded_class[v] = it->second;
      continue;
    }
    std::vector<uint32_t> near;
    auto consider = [&](uint32_t c) {
      if (chebyshev(p, &original.positions[3 * representative[c]]) <= tol) near.push_back(c);
    };
    if (step > 0) {
      Cell cell = cellOf(p);
      for (int64_t dx = -1; dx <= 1; ++dx) {
        for (int64_t dy = -1; dy <= 1; ++dy) {
          for (int64_t dz = -1; dz <= 1; ++dz) {
            auto it = classes_in_cell.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
            if (it == classes_in_cell.end()) continue;
            for (uint32_t c : it->second) consider(c);
          }
        }
      }
    } else {
      for (uint32_t c = 0; c < representative.size(); ++c) consider(c);
    }
    if (near.empty()) {
      return ::testing::AssertionFailure() << "decoded vertex " << v << " at " << describePosition(p)
                                           << " is farther than " << tol << " from every original vertex";
    }
    if (near.size() > 1) {
      return ::testing::AssertionFailure()
             << "decoded vertex " << v << " at " << describePosition(p) << " is within half a step of originals "
             << describePosition(&original.positions[3 * representative[near[0]]]) << " and "
             << describePosition(&original.positions[3 * representative[near[1]]])
             << ": the test mesh is too fine for this grid";
    }
    decoded_class[v] = near[0];
  }

  // The same number of vertices at each original position.
  std::vector<size_t> expected_count(representative.size()), actual_count(representative.size());
  for (size_t v = 0; v < n; ++v) {
    ++expected_count[original_class[v]];
    ++actual_count[decoded_class[v]];
  }
  for (size_t c = 0; c < representative.size(); ++c) {
    if (expected_count[c] != actual_count[c]) {
      return ::testing::AssertionFailure()
             << actual_count[c] << " decoded vertices at original vertex " << representative[c] << "'s position "
             << describePosition(&original.positions[3 * representative[c]]) << ", expected " << expected_count[c];
    }
  }

  // Face multisets over classes, winding kept.
  auto classFaces = [](const wfc::Mesh& mesh, const std::vector<uint32_t>& cls) {
    std::vector<Triple> faces;
    for (size_t f = 0; f < mesh.triangleCount(); ++f) {
      Triple t = faceAt(mesh, f);
      for (uint32_t& v : t) {
        if (v >= cls.size()) return std::vector<Triple>{{UINT32_MAX, UINT32_MAX, UINT32_MAX}};
        v = cls[v];
      }
      faces.push_back(canonicalTriple(t));
    }
    std::sort(faces.begin(), faces.end());
    return faces;
  };
  std::vector<Triple> expected = classFaces(original, original_class);
  std::vector<Triple> actual = classFaces(decoded, decoded_class);
  if (expected != actual) {
    auto firstOriginalVertex = [&representative](const Triple& t) {
      Triple r;
      for (int k = 0; k < 3; ++k) r[k] = t[k] < representative.size() ? representative[t[k]] : UINT32_MAX;
      return r;
    };
    std::vector<Triple> missing, extra;
    std::set_difference(expected.begin(), expected.end(), actual.begin(), actual.end(), std::back_inserter(missing));
    std::set_difference(actual.begin(), actual.end(), expected.begin(), expected.end(), std::back_inserter(extra));
    auto failure = ::testing::AssertionFailure();
    failure << "face multisets differ (faces named by original vertex ids): " << missing.size() << " missing, "
            << extra.size() << " extra";
    for (size_t i = 0; i < std::min<size_t>(missing.size(), 5); ++i) {
      failure << "\n  missing " << describeTriple(firstOriginalVertex(missing[i]));
    }
    for (size_t i = 0; i < std::min<size_t>(extra.size(), 5); ++i) {
      failure << "\n  extra   " << describeTriple(firstOriginalVertex(extra[i]));
    }
    return failure;
  }

  // Coincident vertices: position classes cannot tell them apart, so refine
  // the classes by the faces around each vertex (colour refinement, run on
  // both meshes with one shared colour table) and compare again. Merging a
  // seam, or moving faces between coincident vertices, shows up here.
  bool all_distinct = std::all_of(expected_count.begin(), expected_count.end(), [](size_t c) { return c == 1; });
  if (!all_distinct) {
    std::vector<uint32_t> colour_original = original_class, colour_decoded = decoded_class;
    size_t colours = representative.size();
    for (int round = 0; round < 32; ++round) {
      std::map<std::vector<uint32_t>, uint32_t> table;
      auto refine = [&table](const wfc::Mesh& mesh, const std::vector<uint32_t>& colour) {
        std::vector<std::vector<std::pair<uint32_t, uint32_t>>> around(colour.size());
        for (size_t f = 0; f < mesh.triangleCount(); ++f) {
          Triple t = faceAt(mesh, f);
          for (int k = 0; k < 3; ++k) around[t[k]].emplace_back(colour[t[(k + 1) % 3]], colour[t[(k + 2) % 3]]);
        }
        std::vector<uint32_t> next(colour.size());
        for (size_t v = 0; v < colour.size(); ++v) {
          std::sort(around[v].begin(), around[v].end());
          std::vector<uint32_t> signature = {colour[v]};
          for (const auto& [a, b] : around[v]) signature.insert(signature.end(), {a, b});
          next[v] = table.emplace(std::move(signature), uint32_t(table.size())).first->second;
        }
        return next;
      };
      colour_original = refine(original, colour_original);
      colour_decoded = refine(decoded, colour_decoded);
      if (table.size() == colours) break;  // refinement never merges: same count means stable
      colours = table.size();
    }
    std::vector<uint32_t> histogram_original = colour_original, histogram_decoded = colour_decoded;
    std::sort(histogram_original.begin(), histogram_original.end());
    std::sort(histogram_decoded.begin(), histogram_decoded.end());
    if (histogram_original != histogram_decoded ||
        classFaces(original, colour_original) != classFaces(decoded, colour_decoded)) {
      return ::testing::AssertionFailure()
             << "faces are distributed differently over coincident vertices (same faces by position, but "
                "vertices at one position do not carry the same faces)";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace wfc_test
