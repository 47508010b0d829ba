// The generated mesh families of --families (README.md, "Inputs"): meshes
// like the ones a codec meets in the field, made here from seeded formulas so
// that the set needs no files and is the same on every run. Vertex and face
// order are each family's natural order (row-major for grids and range
// images, generation order otherwise), so the set also measures --keep-order.
//
// Every random number comes from splitmix64 and a Box-Muller transform written
// here (std::normal_distribution is not the same across standard libraries);
// positions go through std::sin/std::cos, so two libms may differ in the last
// float bit, which changes no mesh's connectivity.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "bench_mesh.h"

namespace wfc_bench {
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
Vec3 normalized(Vec3 a) {
  const double l = length(a);
  return l > 0 ? a * (1 / l) : a;
}

// splitmix64 (Steele, Lea, Flood 2014): small, fast, the same everywhere.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }                 // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int below(int n) { return int(next() % uint64_t(n)); }
  double normal() {
    const double u = 1.0 - uniform(), v = uniform();  // u in (0, 1]
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2 * kPi * v);
  }
  Vec3 unitVector() {
    const double z = uniform(-1, 1), t = uniform(0, 2 * kPi), r = std::sqrt(1 - z * z);
    return {r * std::cos(t), r * std::sin(t), z};
  }

 private:
  uint64_t state_;
};

// Positions kept in double while a mesh is built (jitter and tests on the
// exact values), written out as float at the end.
struct Builder {
  std::vector<Vec3> points;
  std::vector<uint32_t> triangles;

  uint32_t vertex(Vec3 p) {
    points.push_back(p);
    return uint32_t(points.size() - 1);
  }
  uint32_t vertex(double x, double y, double z) { return vertex(Vec3{x, y, z}); }
  void face(uint32_t a, uint32_t b, uint32_t c) { triangles.insert(triangles.end(), {a, b, c}); }
  // The face with its normal on the side of `outward` (the winding is
  // chosen from the noise-free positions, before any jitter).
  void orientedFace(uint32_t a, uint32_t b, uint32_t c, Vec3 outward) {
    const Vec3 n = cross(points[b] - points[a], points[c] - points[a]);
    if (dot(n, outward) < 0) std::swap(b, c);
    face(a, b, c);
  }
  void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d, Vec3 outward) {  // a b c d around the quad
    orientedFace(a, b, c, outward);
    orientedFace(a, c, d, outward);
  }
  // Appends another mesh (a separate component: no vertex is shared).
  void append(const Builder& other) {
    const uint32_t base = uint32_t(points.size());
    points.insert(points.end(), other.points.begin(), other.points.end());
    for (uint32_t v : other.triangles) triangles.push_back(base + v);
  }
  void transform(Vec3 scale, Vec3 offset) {
    for (Vec3& p : points) p = Vec3{p.x * scale.x, p.y * scale.y, p.z * scale.z} + offset;
  }
  // Isotropic Gaussian jitter of every vertex, sigma in model units.
  void jitter(double sigma, Rng& rng) {
    for (Vec3& p : points) p = p + Vec3{rng.normal(), rng.normal(), rng.normal()} * sigma;
  }
  // Keeps only faces for which keep(face index) holds.
  template <class Keep>
  void filterFaces(Keep keep) {
    std::vector<uint32_t> kept;
    for (size_t f = 0; 3 * f < triangles.size(); ++f)
      if (keep(f)) kept.insert(kept.end(), &triangles[3 * f], &triangles[3 * f + 3]);
    triangles.swap(kept);
  }
  Vec3 centroid(size_t f) const {
    return (points[triangles[3 * f]] + points[triangles[3 * f + 1]] + points[triangles[3 * f + 2]]) * (1.0 / 3);
  }
  // Drops the vertices no face uses; the others keep their order.
  void dropUnreferenced() {
    std::vector<uint32_t> remap(points.size(), UINT32_MAX);
    for (uint32_t v : triangles) remap[v] = 0;
    std::vector<Vec3> kept;
    for (size_t v = 0; v < points.size(); ++v)
      if (remap[v] == 0) {
        remap[v] = uint32_t(kept.size());
        kept.push_back(points[v]);
      }
    for (uint32_t& v : triangles) v = remap[v];
    points.swap(kept);
  }
  wfc::Mesh mesh() const {
    wfc::Mesh m;
    m.positions.reserve(3 * points.size());
    for (const Vec3& p : points) m.positions.insert(m.positions.end(), {float(p.x), float(p.y), float(p.z)});
    m.triangles = triangles;
    return m;
  }
};

// Vertices keyed by integer lattice coordinates, created on first use, so
// that pieces meeting on the lattice share them (voxels, fins).
class LatticeVertices {
 public:
  LatticeVertices(Builder& b, double step) : b_(b), step_(step) {}
  uint32_t at(int i, int j, int k) {
    const auto key = std::make_tuple(i, j, k);
    auto it = ids_.find(key);
    if (it != ids_.end()) return it->second;
    const uint32_t id = b_.vertex(i * step_, j * step_, k * step_);
    ids_.emplace(key, id);
    return id;
  }

 private:
  Builder& b_;
  double step_;
  std::map<std::tuple<int, int, int>, uint32_t> ids_;
};

// ---------------------------------------------------------------- CAD-like

// A plate of nx x ny square cells, each with a round hole of `segments`
// sides at its centre. Top and bottom are axis-aligned planes triangulated
// as a CAD exporter does: each cell a fan from the hole's rim to the cell's
// four corners (long thin triangles); the hole walls and the plate's sides
// are single quads across the thickness. Closed, genus nx * ny.
Builder cadPlate(int nx, int ny, int segments, double thickness) {
  Builder b;
  const double hole_radius = 0.3;
  std::vector<uint32_t> top((nx + 1) * (ny + 1)), bottom(top.size());
  auto corner = [&](int i, int j) { return size_t(j) * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) top[corner(i, j)] = b.vertex(i, j, thickness);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) bottom[corner(i, j)] = b.vertex(i, j, 0);
  const Vec3 up{0, 0, 1}, down{0, 0, -1};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double cx = i + 0.5, cy = j + 0.5;
      std::vector<uint32_t> rim_top(segments), rim_bottom(segments);
      for (int s = 0; s < segments; ++s) {
        const double t = 2 * kPi * s / segments;
        rim_top[s] = b.vertex(cx + hole_radius * std::cos(t), cy + hole_radius * std::sin(t), thickness);
      }
      for (int s = 0; s < segments; ++s) {
        const double t = 2 * kPi * s / segments;
        rim_bottom[s] = b.vertex(cx + hole_radius * std::cos(t), cy + hole_radius * std::sin(t), 0);
      }
      // Quadrant q (rim edges with midpoint angle in [90q, 90q + 90)) fans to
      // corner q; the rim vertex at 90(q+1) degrees joins corners q and q+1.
      const int corner_i[4] = {i + 1, i, i, i + 1}, corner_j[4] = {j + 1, j + 1, j, j};
      for (int side = 0; side < 2; ++side) {
        const std::vector<uint32_t>& rim = side ? rim_bottom : rim_top;
        const std::vector<uint32_t>& grid = side ? bottom : top;
        const Vec3 normal = side ? down : up;
        for (int s = 0; s < segments; ++s) {
          const int q = int(4 * (s + 0.5) / segments);
          b.orientedFace(rim[s], grid[corner(corner_i[q], corner_j[q])], rim[(s + 1) % segments], normal);
          if ((4 * (s + 1)) % segments == 0) {
            const int next = (q + 1) % 4;
            b.orientedFace(rim[(s + 1) % segments], grid[corner(corner_i[q], corner_j[q])],
                           grid[corner(corner_i[next], corner_j[next])], normal);
          }
        }
      }
      for (int s = 0; s < segments; ++s) {
        const int n = (s + 1) % segments;
        const Vec3 inward = Vec3{cx, cy, 0} - b.points[rim_bottom[s]];
        b.quad(rim_bottom[s], rim_bottom[n], rim_top[n], rim_top[s], Vec3{inward.x, inward.y, 0});
      }
    }
  // The four sides, one quad per boundary cell edge.
  const Vec3 centre{nx / 2.0, ny / 2.0, 0};
  auto side = [&](int i0, int j0, int i1, int j1) {
    const Vec3 mid = (b.points[bottom[corner(i0, j0)]] + b.points[bottom[corner(i1, j1)]]) * 0.5;
    b.quad(bottom[corner(i0, j0)], bottom[corner(i1, j1)], top[corner(i1, j1)], top[corner(i0, j0)], mid - centre);
  };
  for (int i = 0; i < nx; ++i) side(i, 0, i + 1, 0);
  for (int j = 0; j < ny; ++j) side(nx, j, nx, j + 1);
  for (int i = nx; i > 0; --i) side(i, ny, i - 1, ny);
  for (int j = ny; j > 0; --j) side(0, j, 0, j - 1);
  return b;
}

// A solid of revolution: the profile (r, z), counter-clockwise in the
// half-plane r >= 0 (material on its left), revolved in `segments` steps.
// Points with r = 0 are poles (one vertex, a fan around the axis); a
// profile not touching the axis is a closed loop (a ring, genus 1). Flat
// steps of the profile become axis-aligned annuli of long thin triangles.
Builder cadRevolved(const std::vector<std::pair<double, double>>& profile, int segments, bool closed_loop) {
  Builder b;
  std::vector<std::vector<uint32_t>> rings;
  for (const auto& [r, z] : profile) {
    std::vector<uint32_t> ring(segments);
    if (r == 0) {
      const uint32_t pole = b.vertex(0, 0, z);
      std::fill(ring.begin(), ring.end(), pole);
    } else {
      for (int s = 0; s < segments; ++s) {
        const double t = 2 * kPi * s / segments;
        ring[s] = b.vertex(r * std::cos(t), r * std::sin(t), z);
      }
    }
    rings.push_back(ring);
  }
  const size_t bands = closed_loop ? rings.size() : rings.size() - 1;
  for (size_t j = 0; j < bands; ++j) {
    const std::vector<uint32_t>&a = rings[j], &c = rings[(j + 1) % rings.size()];
    for (int s = 0; s < segments; ++s) {
      const int n = (s + 1) % segments;
      // The winding that a counter-clockwise profile gives an outward normal.
      if (a[s] != a[n]) b.face(a[s], a[n], c[n]);
      if (c[n] != c[s]) b.face(a[s], c[n], c[s]);
    }
  }
  return b;
}

std::vector<std::pair<double, double>> knobProfile() {
  return {{0, 0}, {1, 0}, {1, 0.2}, {0.6, 0.2}, {0.6, 1.0}, {0.8, 1.0}, {0.8, 1.3}, {0, 1.3}};
}

std::vector<std::pair<double, double>> flangeProfile() {
  return {{0.3, 0}, {1.5, 0}, {1.5, 0.2}, {0.6, 0.2}, {0.6, 1.2}, {0.3, 1.2}};
}

// A turned shaft: steps and rectangular grooves, every face flat or
// cylindrical.
std::vector<std::pair<double, double>> shaftProfile() {
  std::vector<std::pair<double, double>> p = {{0, 0}, {0.5, 0}};
  double z = 0;
  for (int g = 0; g < 7; ++g) {
    const double r = g % 2 ? 0.5 : 0.45;
    z += 0.6;
    p.push_back({r, z});
    p.push_back({r - 0.08, z});
    z += 0.1;
    p.push_back({r - 0.08, z});
    p.push_back({r, z});
  }
  z += 0.6;
  p.push_back({0.5, z});
  p.push_back({0, z});
  return p;
}

// A vase: a smooth curve for the body, a flat foot and rim with fillets,
// and an inner wall back down (the profile returns to the axis inside).
std::vector<std::pair<double, double>> vaseProfile(int body_points) {
  std::vector<std::pair<double, double>> p = {{0, 0}, {0.55, 0}};
  for (int k = 0; k <= 6; ++k) {  // fillet at the foot
    const double t = 0.5 * kPi * k / 6;
    p.push_back({0.55 + 0.05 * std::sin(t), 0.05 - 0.05 * std::cos(t)});
  }
  for (int k = 1; k <= body_points; ++k) {
    const double t = double(k) / body_points;
    p.push_back({0.6 + 0.35 * std::sin(kPi * t) - 0.15 * t, 0.05 + 1.9 * t});
  }
  const double top = 1.95, outer = p.back().first;
  p.push_back({outer, top + 0.05});
  p.push_back({outer - 0.05, top + 0.05});
  for (int k = body_points; k >= 1; --k) {
    const double t = double(k) / body_points;
    p.push_back({0.55 + 0.35 * std::sin(kPi * t) - 0.15 * t, 0.1 + 1.85 * t});
  }
  p.push_back({0, 0.1});
  return p;
}

// Assembly of plates stacked face to face: each plate is its own closed
// component, and a plate's top coincides with the next one's bottom,
// vertex for vertex at the same positions but separate vertices.
Builder cadStack(int plates, int nx, int ny, int segments) {
  Builder all;
  for (int k = 0; k < plates; ++k) {
    Builder p = cadPlate(nx, ny, segments, 0.125);  // binary fractions: the faces meet exactly
    p.transform({1, 1, 1}, {0, 0, 0.125 * k});
    all.append(p);
  }
  return all;
}

// A bent sheet (an L of m x n cells) exported as two coincident surfaces,
// front and back, with opposite windings and separate vertices, and a
// rectangular cut-out.
Builder cadDoubleSheet(int m, int n) {
  Builder all;
  for (int side = 0; side < 2; ++side) {
    Builder b;
    auto at = [&](int i, int j) { return uint32_t(j * (m + 1) + i); };
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= m; ++i) {
        const double s = 2.0 * i / m;  // along the L: x from 0 to 1, then up in z
        b.vertex(s <= 1 ? s : 1, double(j) / n * 1.5, s <= 1 ? 0 : s - 1);
      }
    const Vec3 dir = side ? Vec3{-1, 0, 1} : Vec3{1, 0, -1};
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < m; ++i) {
        const bool cut = i > m / 8 && i < m / 3 && j > n / 3 && j < 2 * n / 3;
        if (cut) continue;
        const Vec3 normal = i < m / 2 ? Vec3{0, 0, dir.z} : Vec3{dir.x, 0, 0};
        b.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), normal);
      }
    b.dropUnreferenced();
    all.append(b);
  }
  return all;
}

// ---------------------------------------------------------------- scanned

struct ScanOptions {
  int width = 128, height = 96;
  double noise = 0.002;    // depth noise, relative (grows with depth squared, as for a triangulating scanner)
  double dropout = 0.002;  // probability of a missing pixel
  int dropout_blobs = 6;   // round patches of missing depth (specular spots, dark material)
  bool keep_isolated_points = false;  // raw output: valid pixels no triangle uses stay as vertices
  uint64_t seed = 1;
};

// A range image of a scene (a sphere on a box pedestal before a wall) from
// a pinhole camera: pixels whose ray misses, grazes or is out of range are
// missing, triangles across depth jumps are not made, so the borders are
// ragged. Each 2 x 2 block of valid pixels becomes two triangles split along
// the shorter diagonal, three valid pixels one triangle. Vertices and faces
// are in scan order (row-major).
Builder scanRangeImage(const ScanOptions& o) {
  Rng rng(o.seed);
  const int w = o.width, h = o.height;
  const double focal = 1.1 * w;
  const Vec3 sphere_centre{0.1, -0.15, 2.6};
  const double sphere_radius = 0.8, wall = 3.6;
  struct Blob {
    double u, v, r;
  };
  std::vector<Blob> blobs;
  for (int k = 0; k < o.dropout_blobs; ++k)
    blobs.push_back({rng.uniform(0, w), rng.uniform(0, h), rng.uniform(0.01, 0.04) * w});
  std::vector<double> depth(size_t(w) * h, 0);  // 0 = missing
  std::vector<Vec3> point(depth.size());
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const Vec3 d{(u - 0.5 * w) / focal, (v - 0.5 * h) / focal, 1};
      const Vec3 dn = normalized(d);
      double t = INFINITY;
      Vec3 normal;
      // Sphere.
      const double bq = dot(dn, sphere_centre), cq = dot(sphere_centre, sphere_centre) - sphere_radius * sphere_radius;
      const double disc = bq * bq - cq;
      if (disc > 0) {
        t = bq - std::sqrt(disc);
        normal = normalized(dn * t - sphere_centre);
      }
      // Pedestal: the box |x| < 0.5, y > 0.6 (below the sphere), 2.2 < z < 3.0; its front face.
      const double tp = 2.2 / dn.z;
      const Vec3 pf = dn * tp;
      if (tp < t && std::fabs(pf.x) < 0.5 && pf.y > 0.6) t = tp, normal = {0, 0, -1};
      // Wall, within the scanner's range (a disc around the optical axis).
      const double tw = wall / dn.z;
      const Vec3 pw = dn * tw;
      if (tw < t && pw.x * pw.x + pw.y * pw.y < 1.7 * 1.7) t = tw, normal = {0, 0, -1};
      if (!std::isfinite(t)) continue;
      if (std::fabs(dot(normal, dn)) < 0.2) continue;  // grazing: no return
      bool in_blob = false;
      for (const Blob& bl : blobs) in_blob |= (u - bl.u) * (u - bl.u) + (v - bl.v) * (v - bl.v) < bl.r * bl.r;
      if (in_blob || rng.uniform() < o.dropout) continue;
      const double z = t * dn.z * (1 + o.noise * t * rng.normal());
      depth[size_t(v) * w + u] = z;
      point[size_t(v) * w + u] = d * z;
    }
  // Faces first (on pixel ids), then vertices in scan order.
  auto valid = [&](int u, int v) { return depth[size_t(v) * w + u] > 0; };
  auto id = [&](int u, int v) { return uint32_t(size_t(v) * w + u); };
  std::vector<uint32_t> faces;
  auto jump = [&](uint32_t a, uint32_t c) {
    return std::fabs(depth[a] - depth[c]) > 0.12 * std::min(depth[a], depth[c]);
  };
  auto tri = [&](uint32_t a, uint32_t c, uint32_t d) {
    if (!jump(a, c) && !jump(c, d) && !jump(d, a)) faces.insert(faces.end(), {a, c, d});
  };
  for (int v = 0; v + 1 < h; ++v)
    for (int u = 0; u + 1 < w; ++u) {
      // The cell's corners in the order that faces the camera.
      const uint32_t cyc[4] = {id(u, v), id(u, v + 1), id(u + 1, v + 1), id(u + 1, v)};
      const bool ok[4] = {valid(u, v), valid(u, v + 1), valid(u + 1, v + 1), valid(u + 1, v)};
      const int n_ok = ok[0] + ok[1] + ok[2] + ok[3];
      if (n_ok == 4) {
        if (length(point[cyc[0]] - point[cyc[2]]) <= length(point[cyc[1]] - point[cyc[3]])) {
          tri(cyc[0], cyc[1], cyc[2]);
          tri(cyc[0], cyc[2], cyc[3]);
        } else {
          tri(cyc[0], cyc[1], cyc[3]);
          tri(cyc[1], cyc[2], cyc[3]);
        }
      } else if (n_ok == 3) {
        uint32_t t[3];
        int k = 0;
        for (int c = 0; c < 4; ++c)
          if (ok[c]) t[k++] = cyc[c];
        tri(t[0], t[1], t[2]);
      }
    }
  std::vector<uint32_t> remap(depth.size(), UINT32_MAX);
  for (uint32_t p : faces) remap[p] = 0;
  Builder b;
  for (size_t p = 0; p < depth.size(); ++p)
    if (depth[p] > 0 && (remap[p] == 0 || o.keep_isolated_points)) remap[p] = b.vertex(point[p]);
  for (uint32_t p : faces) b.triangles.push_back(remap[p]);
  return b;
}

// A scanned wall or terrain patch: a noisy height field seen from above,
// ragged at a circular range limit, with dropouts.
Builder scanWall(int n, double noise, uint64_t seed) {
  Rng rng(seed);
  Builder b;
  std::vector<int64_t> ids(size_t(n) * n, -1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = double(i) / (n - 1) - 0.5, y = double(j) / (n - 1) - 0.5;
      const double r = std::sqrt(x * x + y * y);
      if (r > 0.48 + 0.03 * std::sin(9 * std::atan2(y, x)) || rng.uniform() < 0.01) continue;
      const double z = 0.04 * std::sin(7 * x) * std::cos(5 * y) + noise * rng.normal();
      ids[size_t(j) * n + i] = b.vertex(x, y, z);
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int64_t a = ids[size_t(j) * n + i], c = ids[size_t(j) * n + i + 1], d = ids[size_t(j + 1) * n + i + 1],
                    e = ids[size_t(j + 1) * n + i];
      if (a >= 0 && c >= 0 && d >= 0) b.face(uint32_t(a), uint32_t(c), uint32_t(d));
      if (a >= 0 && d >= 0 && e >= 0) b.face(uint32_t(a), uint32_t(d), uint32_t(e));
    }
  b.dropUnreferenced();
  return b;
}

// ---------------------------------------------------------------- solids

Builder convexSolid(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& faces) {
  Builder b;
  Vec3 centre;
  for (const Vec3& p : points) centre = centre + b.points.emplace_back(p) * (1.0 / points.size());
  for (const auto& f : faces) {
    const Vec3 c = (points[f[0]] + points[f[1]] + points[f[2]]) * (1.0 / 3);
    b.orientedFace(uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2]), c - centre);
  }
  return b;
}

Builder tetrahedron() { return convexSolid({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}}); }

Builder octahedron() {
  return convexSolid({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                     {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

Builder cube() {
  std::vector<Vec3> p;
  for (int k = 0; k < 8; ++k) p.push_back({double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1)});
  return convexSolid(p, {{0, 1, 3}, {0, 3, 2}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                         {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 3, 7}, {1, 7, 5}});
}

Builder prism() {
  std::vector<Vec3> p;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < 3; ++k) p.push_back({std::cos(2 * kPi * k / 3), std::sin(2 * kPi * k / 3), 1.5 * z});
  return convexSolid(p, {{0, 1, 2}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}});
}

Builder icosahedron() {
  const double g = (1 + std::sqrt(5.0)) / 2;
  return convexSolid({{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                      {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}},
                     {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                      {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}});
}

// A torus grid, u around the axis and v around the tube, row-major in u.
Builder torus(int nu, int nv, double major, double minor) {
  Builder b;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
      b.vertex((major + minor * std::cos(v)) * std::cos(u), (major + minor * std::cos(v)) * std::sin(u),
               minor * std::sin(v));
    }
  auto at = [&](int i, int j) { return uint32_t((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * kPi * (i + 0.5) / nu;
      const Vec3 axis_point{major * std::cos(u), major * std::sin(u), 0};
      const Vec3 out = b.points[at(i, j)] - axis_point;
      b.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), out);
    }
  return b;
}

// A UV sphere: a pole, rings - 1 rings of `segments` vertices, a pole.
// rings_kept < rings stops at that ring (a cap, open at its last ring).
Builder uvSphere(int segments, int rings, double radius = 1, int rings_kept = -1) {
  if (rings_kept < 0) rings_kept = rings;
  Builder b;
  const uint32_t north = b.vertex(0, 0, radius);
  for (int r = 1; r < std::min(rings, rings_kept + 1); ++r)
    for (int s = 0; s < segments; ++s) {
      const double phi = kPi * r / rings, t = 2 * kPi * s / segments;
      b.vertex(radius * std::sin(phi) * std::cos(t), radius * std::sin(phi) * std::sin(t), radius * std::cos(phi));
    }
  const bool closed = rings_kept >= rings;
  const uint32_t south = closed ? b.vertex(0, 0, -radius) : 0;
  auto ring = [&](int r, int s) { return uint32_t(1 + (r - 1) * segments + (s % segments)); };
  for (int s = 0; s < segments; ++s) b.orientedFace(north, ring(1, s), ring(1, s + 1), {0, 0, 1});
  for (int r = 1; r + 1 < std::min(rings, rings_kept + 1); ++r)
    for (int s = 0; s < segments; ++s) b.quad(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s + 1), b.points[ring(r, s)]);
  if (closed)
    for (int s = 0; s < segments; ++s) b.orientedFace(south, ring(rings - 1, s), ring(rings - 1, s + 1), {0, 0, -1});
  return b;
}

// Midpoint subdivision: every face into four, new vertices at the edge
// midpoints in the order they are made; project_radius > 0 pushes every
// vertex onto that sphere (a geodesic sphere).
Builder midpointSubdivide(Builder b, int steps, double project_radius = 0) {
  for (int step = 0; step < steps; ++step) {
    std::unordered_map<uint64_t, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t c) {
      const uint64_t key = (uint64_t(std::min(a, c)) << 32) | std::max(a, c);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const uint32_t id = b.vertex((b.points[a] + b.points[c]) * 0.5);
      mid.emplace(key, id);
      return id;
    };
    std::vector<uint32_t> old;
    old.swap(b.triangles);
    for (size_t f = 0; 3 * f < old.size(); ++f) {
      const uint32_t a = old[3 * f], c = old[3 * f + 1], d = old[3 * f + 2];
      const uint32_t ac = midpoint(a, c), cd = midpoint(c, d), da = midpoint(d, a);
      b.face(a, ac, da);
      b.face(ac, c, cd);
      b.face(da, cd, d);
      b.face(ac, cd, da);
    }
  }
  if (project_radius > 0)
    for (Vec3& p : b.points) p = normalized(p) * project_radius;
  return b;
}

// ---------------------------------------------------------------- holes

// Removes the faces whose centroid lies within `angle` (radians, seen from
// `centre`) of one of `count` random directions, then the vertices left
// without a face.
void punchHoles(Builder& b, Vec3 centre, int count, double angle, Rng& rng) {
  std::vector<Vec3> dirs;
  for (int k = 0; k < count; ++k) dirs.push_back(rng.unitVector());
  const double cos_angle = std::cos(angle);
  b.filterFaces([&](size_t f) {
    const Vec3 d = normalized(b.centroid(f) - centre);
    for (const Vec3& h : dirs)
      if (dot(d, h) > cos_angle) return false;
    return true;
  });
  b.dropUnreferenced();
}

// Punched torus: holes chosen in the (u, v) parameter square.
void punchTorus(Builder& b, int count, double radius, Rng& rng) {
  std::vector<std::pair<double, double>> holes;
  for (int k = 0; k < count; ++k) holes.push_back({rng.uniform(0, 2 * kPi), rng.uniform(0, 2 * kPi)});
  b.filterFaces([&](size_t f) {
    const Vec3 c = b.centroid(f);
    const double u = std::atan2(c.y, c.x) + kPi, v = std::atan2(c.z, std::sqrt(c.x * c.x + c.y * c.y) - 1) + kPi;
    for (const auto& [hu, hv] : holes) {
      const double du = std::remainder(u - hu, 2 * kPi), dv = std::remainder(v - hv, 2 * kPi);
      if (du * du + 4 * dv * dv < radius * radius) return false;
    }
    return true;
  });
  b.dropUnreferenced();
}

Builder openTube(int segments, int rows) {
  Builder b;
  for (int r = 0; r < rows; ++r)
    for (int s = 0; s < segments; ++s) {
      const double t = 2 * kPi * s / segments;
      b.vertex(std::cos(t), std::sin(t), 3.0 * r / (rows - 1));
    }
  auto at = [&](int r, int s) { return uint32_t(r * segments + s % segments); };
  for (int r = 0; r + 1 < rows; ++r)
    for (int s = 0; s < segments; ++s) {
      const Vec3 p = b.points[at(r, s)];
      b.quad(at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r + 1, s), {p.x, p.y, 0});
    }
  return b;
}

// A flat (z = 0) grid of n x n cells with round holes cut by removing the
// faces whose centroid is inside: staircase borders.
Builder swissPlane(int n, int holes, Rng& rng) {
  Builder b;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) b.vertex(double(i) / n, double(j) / n, 0);
  auto at = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      b.face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      b.face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  std::vector<Vec3> h;
  for (int k = 0; k < holes; ++k) h.push_back({rng.uniform(0.1, 0.9), rng.uniform(0.1, 0.9), rng.uniform(0.02, 0.08)});
  b.filterFaces([&](size_t f) {
    const Vec3 c = b.centroid(f);
    for (const Vec3& x : h)
      if ((c.x - x.x) * (c.x - x.x) + (c.y - x.y) * (c.y - x.y) < x.z * x.z) return false;
    return true;
  });
  b.dropUnreferenced();
  return b;
}

// A height field with lakes: faces below the water level are removed.
Builder terrainWithLakes(int n, uint64_t seed) {
  Rng rng(seed);
  double phase[8];
  for (double& p : phase) p = rng.uniform(0, 2 * kPi);
  Builder b;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      double z = 0;
      for (int o = 0; o < 4; ++o) {
        const double f = 3.0 * (1 << o);
        z += std::sin(f * x + phase[2 * o]) * std::cos(f * 1.3 * y + phase[2 * o + 1]) / (1 << o);
      }
      b.vertex(x, y, 0.08 * z);
    }
  auto at = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      b.face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      b.face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  b.filterFaces([&](size_t f) { return b.centroid(f).z > -0.05; });
  b.dropUnreferenced();
  return b;
}

// ---------------------------------------------------------------- non-manifold

// The surface of a random voxel blob: one quad per face between a filled
// and an empty cell, lattice points shared. Voxels touching only along an
// edge or at a corner give non-manifold edges and vertices.
Builder voxelSurface(int n, uint64_t seed) {
  Rng rng(seed);
  struct Ball {
    Vec3 c;
    double r;
  };
  std::vector<Ball> balls;
  for (int k = 0; k < 6; ++k)
    balls.push_back({{rng.uniform(0.25, 0.75) * n, rng.uniform(0.25, 0.75) * n, rng.uniform(0.25, 0.75) * n},
                     rng.uniform(0.12, 0.25) * n});
  std::vector<uint8_t> filled(size_t(n) * n * n, 0);
  auto cell = [&](int i, int j, int k) { return size_t(k) * n * n + size_t(j) * n + i; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        double field = 0;
        for (const Ball& bl : balls) {
          const Vec3 d = Vec3{i + 0.5, j + 0.5, k + 0.5} - bl.c;
          field += std::exp(-dot(d, d) / (bl.r * bl.r));
        }
        // Near the surface the occupancy is a coin toss: a rough, porous blob.
        filled[cell(i, j, k)] = field > 0.6 || (field > 0.45 && rng.uniform() < 0.5);
      }
  auto full = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < n && j < n && k < n && filled[cell(i, j, k)];
  };
  Builder b;
  LatticeVertices lattice(b, 1.0 / n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        if (!filled[cell(i, j, k)]) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int sign = 0; sign < 2; ++sign) {
            int d[3] = {0, 0, 0};
            d[axis] = sign ? 1 : -1;
            if (full(i + d[0], j + d[1], k + d[2])) continue;
            // The face's four lattice points, around it.
            const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
            int p[4][3];
            const int corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            for (int c = 0; c < 4; ++c) {
              p[c][0] = i, p[c][1] = j, p[c][2] = k;
              p[c][axis] += sign;
              p[c][a1] += corners[c][0];
              p[c][a2] += corners[c][1];
            }
            uint32_t v[4];
            for (int c = 0; c < 4; ++c) v[c] = lattice.at(p[c][0], p[c][1], p[c][2]);
            b.quad(v[0], v[1], v[2], v[3], Vec3{double(d[0]), double(d[1]), double(d[2])});
          }
      }
  return b;
}

// Pages of a book: `pages` grids of m x n cells sharing the spine's
// vertices, so every spine edge has one face per page.
Builder bookPages(int pages, int m, int n) {
  Builder b;
  std::vector<uint32_t> spine;
  for (int j = 0; j <= n; ++j) spine.push_back(b.vertex(0, 0, double(j) / n));
  for (int p = 0; p < pages; ++p) {
    const double angle = kPi * (p + 0.5) / pages;
    std::vector<uint32_t> ids;
    for (int i = 0; i <= m; ++i)
      for (int j = 0; j <= n; ++j) {
        const double r = 0.8 * i / m;
        ids.push_back(i == 0 ? spine[j] : b.vertex(r * std::cos(angle), r * std::sin(angle), double(j) / n));
      }
    auto at = [&](int i, int j) { return ids[size_t(i) * (n + 1) + j]; };
    const Vec3 normal{-std::sin(angle), std::cos(angle), 0};
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) b.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), normal);
  }
  return b;
}

// A base plate with two crossing fins standing on it, all on one lattice:
// edges along a fin's foot have three faces, the fins' common line four.
Builder crossingFins(int n, int height) {
  Builder b;
  LatticeVertices lattice(b, 1.0 / n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      b.quad(lattice.at(i, j, 0), lattice.at(i + 1, j, 0), lattice.at(i + 1, j + 1, 0), lattice.at(i, j + 1, 0),
             {0, 0, 1});
  const int mid = n / 2;
  for (int k = 0; k < height; ++k)
    for (int i = 0; i < n; ++i)
      b.quad(lattice.at(i, mid, k), lattice.at(i + 1, mid, k), lattice.at(i + 1, mid, k + 1), lattice.at(i, mid, k + 1),
             {0, 1, 0});
  for (int k = 0; k < height; ++k)
    for (int j = 0; j < n; ++j)
      b.quad(lattice.at(mid, j, k), lattice.at(mid, j + 1, k), lattice.at(mid, j + 1, k + 1), lattice.at(mid, j, k + 1),
             {1, 0, 0});
  return b;
}

// A string of beads: UV spheres, each one's south pole the next one's north
// pole (a shared vertex where two closed surfaces touch).
Builder beadChain(int beads, int segments, int rings) {
  Builder b;
  uint32_t shared_pole = b.vertex(0, 0, 0);
  for (int k = 0; k < beads; ++k) {
    const double top = -2.0 * k, centre_z = top - 1;
    std::vector<uint32_t> ring_ids;
    for (int r = 1; r < rings; ++r)
      for (int s = 0; s < segments; ++s) {
        const double phi = kPi * r / rings, t = 2 * kPi * s / segments;
        ring_ids.push_back(b.vertex(std::sin(phi) * std::cos(t), std::sin(phi) * std::sin(t), centre_z + std::cos(phi)));
      }
    const uint32_t south = b.vertex(0, 0, centre_z - 1);
    auto ring = [&](int r, int s) { return ring_ids[size_t(r - 1) * segments + s % segments]; };
    for (int s = 0; s < segments; ++s) b.orientedFace(shared_pole, ring(1, s), ring(1, s + 1), {0, 0, 1});
    for (int r = 1; r + 1 < rings; ++r)
      for (int s = 0; s < segments; ++s) {
        const Vec3 out = b.points[ring(r, s)] - Vec3{0, 0, centre_z};
        b.quad(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s + 1), out);
      }
    for (int s = 0; s < segments; ++s) b.orientedFace(south, ring(rings - 1, s), ring(rings - 1, s + 1), {0, 0, -1});
    shared_pole = south;
  }
  return b;
}

// ---------------------------------------------------------------- multi-component

Builder particles(int count, int subdivision, uint64_t seed) {
  Rng rng(seed);
  const Builder unit = midpointSubdivide(icosahedron(), subdivision, 1.0);
  Builder all;
  for (int k = 0; k < count; ++k) {
    Builder p = unit;
    const double r = rng.uniform(0.01, 0.05);
    p.transform({r, r, r}, {rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)});
    all.append(p);
  }
  return all;
}

Builder scatteredBoxes(int count, uint64_t seed) {
  Rng rng(seed);
  const Builder unit = midpointSubdivide(cube(), 1);  // 48 faces, flat
  Builder all;
  for (int k = 0; k < count; ++k) {
    Builder p = unit;
    p.transform({rng.uniform(0.02, 0.2), rng.uniform(0.02, 0.2), rng.uniform(0.02, 0.2)},
                {rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)});
    all.append(p);
  }
  return all;
}

// Interlinked tori, alternately in the xy and xz planes.
Builder toriChain(int count, int nu, int nv) {
  Builder all;
  for (int k = 0; k < count; ++k) {
    Builder t = torus(nu, nv, 1.0, 0.22);
    if (k % 2)  // a quarter turn about x (a rotation: the winding stays outward)
      for (Vec3& p : t.points) p = {p.x, -p.z, p.y};
    t.transform({1, 1, 1}, {1.6 * k, 0, 0});
    all.append(t);
  }
  return all;
}

BenchMesh make(const std::string& name, const std::string& group, const std::string& note, const Builder& b) {
  BenchMesh m;
  m.name = name;
  m.source = "family";
  m.group = group;
  m.note = note;
  m.mesh = b.mesh();
  return m;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::vector<BenchMesh> familyMeshes() {
  std::vector<BenchMesh> out;

  // CAD-like.
  struct Plate {
    int nx, ny, segments;
  };
  for (const auto [nx, ny, seg] : {Plate{3, 3, 32}, Plate{6, 4, 48}, Plate{10, 10, 64}, Plate{18, 16, 96}})
    out.push_back(make("cad_plate_" + std::to_string(nx) + "x" + std::to_string(ny) + "_h" + std::to_string(seg), "cad",
                       std::to_string(nx) + "x" + std::to_string(ny) + " plate, a " + std::to_string(seg) +
                           "-gon hole per cell, fans to the cell corners, thickness 0.05",
                       cadPlate(nx, ny, seg, 0.05)));
  out.push_back(make("cad_knob_s96", "cad", "revolved knob, 8 profile points, 96 segments, fans at both poles",
                     cadRevolved(knobProfile(), 96, false)));
  out.push_back(make("cad_flange_s384", "cad", "revolved flange (closed profile loop, genus 1), 384 segments",
                     cadRevolved(flangeProfile(), 384, true)));
  out.push_back(make("cad_shaft_s256", "cad", "turned shaft with 7 grooves, 256 segments",
                     cadRevolved(shaftProfile(), 256, false)));
  out.push_back(make("cad_vase_s360", "cad", "revolved vase, curved body of 60 points, fillets, 360 segments",
                     cadRevolved(vaseProfile(60), 360, false)));
  out.push_back(make("cad_stack3_4x4_h32", "cad", "3 stacked 4x4 plates, coincident separate faces between them",
                     cadStack(3, 4, 4, 32)));
  out.push_back(make("cad_stack4_8x8_h64", "cad", "4 stacked 8x8 plates, coincident separate faces between them",
                     cadStack(4, 8, 8, 64)));
  out.push_back(make("cad_double_sheet_40x30", "cad", "bent sheet, front and back coincident, separate, a cut-out",
                     cadDoubleSheet(40, 30)));
  out.push_back(make("cad_double_sheet_160x120", "cad", "bent sheet, front and back coincident, separate, a cut-out",
                     cadDoubleSheet(160, 120)));

  // Scanned.
  struct Scan {
    const char* name;
    ScanOptions o;
    const char* what;
  };
  const Scan scans[] = {
      {"scan_32x28", {32, 28, 0.002, 0.002, 1, false, 11}, "noise 0.2%"},
      {"scan_64x48", {64, 48, 0.002, 0.002, 3, false, 12}, "noise 0.2%"},
      {"scan_128x96_clean", {128, 96, 0.0, 0.0, 0, false, 13}, "no noise, no dropouts"},
      {"scan_128x96_noisy", {128, 96, 0.01, 0.01, 10, false, 14}, "noise 1%, 1% dropouts, 10 patches"},
      {"scan_200x150_dropouts", {200, 150, 0.003, 0.05, 25, false, 15}, "noise 0.3%, 5% dropouts, 25 patches"},
      {"scan_256x192", {256, 192, 0.002, 0.002, 8, false, 16}, "noise 0.2%"},
      {"scan_256x192_raw", {256, 192, 0.002, 0.01, 8, true, 17}, "noise 0.2%, 1% dropouts, isolated points kept"},
      {"scan_400x300", {400, 300, 0.002, 0.002, 12, false, 18}, "noise 0.2%"},
  };
  for (const Scan& s : scans)
    out.push_back(make(s.name, "scan",
                       "range image " + std::to_string(s.o.width) + "x" + std::to_string(s.o.height) +
                           " (sphere, pedestal, wall), scan order, " + s.what,
                       scanRangeImage(s.o)));
  out.push_back(make("scan_wall_96", "scan", "height field 96x96, ragged round border, 1% dropouts, noise 0.002",
                     scanWall(96, 0.002, 19)));

  // Subdivided.
  struct Loop {
    const char* name;
    Builder base;
    int steps;
  };
  const Loop loops[] = {{"loop_tetra_5", tetrahedron(), 5},   {"loop_prism_4", prism(), 4},
                        {"loop_octa_5", octahedron(), 5},     {"loop_icosa_4", icosahedron(), 4},
                        {"loop_icosa_6", icosahedron(), 6},   {"loop_cube_5", cube(), 5},
                        {"loop_cube_7", cube(), 7},           {"loop_torus_4", torus(8, 4, 1.0, 0.4), 4}};
  for (const Loop& l : loops) {
    BenchMesh base;
    base.name = l.name;
    base.mesh = l.base.mesh();
    std::vector<BenchMesh> sub;
    std::string error;
    if (!loopSubdivide(base, {l.steps}, sub, error) || sub.empty()) continue;  // coarse solids are manifold
    sub[0].name = l.name;
    sub[0].source = "family";
    sub[0].group = "subdivided";
    sub[0].note = std::to_string(l.steps) + " Loop steps (OpenMesh LoopT) of a " +
                  std::to_string(l.base.triangles.size() / 3) + "-face solid";
    out.push_back(std::move(sub[0]));
  }
  out.push_back(make("mid_tetra_4", "subdivided", "4 midpoint steps of a tetrahedron (flat faces)",
                     midpointSubdivide(tetrahedron(), 4)));
  out.push_back(make("mid_cube_4", "subdivided", "4 midpoint steps of a cube (flat, axis-aligned)",
                     midpointSubdivide(cube(), 4)));
  out.push_back(make("mid_cube_6", "subdivided", "6 midpoint steps of a cube (flat, axis-aligned)",
                     midpointSubdivide(cube(), 6)));
  out.push_back(make("mid_octa_sphere_5", "subdivided", "5 midpoint steps of an octahedron onto the sphere",
                     midpointSubdivide(octahedron(), 5, 1.0)));

  // Noisy.
  {
    Rng rng(21);
    struct Noisy {
      int a, b;
      double sigma;
    };
    for (const auto [seg, rings, noise] : {Noisy{48, 24, 0.0005}, Noisy{96, 48, 0.002}, Noisy{96, 48, 0.02},
                                           Noisy{192, 96, 0.005}, Noisy{256, 128, 0.05}}) {
      Builder b = uvSphere(seg, rings);
      b.jitter(noise, rng);
      out.push_back(make("noisy_sphere_" + std::to_string(seg) + "x" + std::to_string(rings) + "_n" + num(noise), "noisy",
                         "UV sphere, radius 1, Gaussian jitter sigma " + num(noise), b));
    }
    for (const auto [nu, nv, noise] : {Noisy{64, 32, 0.001}, Noisy{128, 64, 0.005}, Noisy{128, 64, 0.05},
                                       Noisy{256, 128, 0.002}, Noisy{360, 180, 0.01}}) {
      Builder b = torus(nu, nv, 1.0, 0.35);
      b.jitter(noise, rng);
      out.push_back(make("noisy_torus_" + std::to_string(nu) + "x" + std::to_string(nv) + "_n" + num(noise), "noisy",
                         "torus R 1, r 0.35, Gaussian jitter sigma " + num(noise), b));
    }
  }

  // With holes.
  {
    Rng rng(31);
    Builder s = uvSphere(96, 48);
    punchHoles(s, {0, 0, 0}, 8, 0.25, rng);
    out.push_back(make("holes_sphere_96x48", "holes", "UV sphere with 8 round holes", s));
    Builder t = torus(128, 64, 1.0, 0.35);
    punchTorus(t, 12, 0.5, rng);
    out.push_back(make("holes_torus_128x64", "holes", "torus with 12 holes", t));
    out.push_back(make("holes_tube_128x40", "holes", "open cylinder, 128 segments x 40 rows, two borders",
                       openTube(128, 40)));
    out.push_back(make("holes_hemisphere_128x32", "holes", "hemisphere (half a UV sphere 128x64), open at the equator",
                       uvSphere(128, 64, 1.0, 32)));
    out.push_back(make("holes_swiss_plane_120", "holes", "flat 120x120 grid, 30 round holes with staircase borders",
                       swissPlane(120, 30, rng)));
    out.push_back(make("holes_terrain_256", "holes", "256x256 height field, faces under water removed (lakes)",
                       terrainWithLakes(256, 32)));
  }

  // Non-manifold.
  out.push_back(make("nm_voxels_20", "nonmanifold", "voxel blob surface, 20^3 grid", voxelSurface(20, 41)));
  out.push_back(make("nm_voxels_48", "nonmanifold", "voxel blob surface, 48^3 grid", voxelSurface(48, 42)));
  out.push_back(make("nm_book_6x40x20", "nonmanifold", "6 pages of 40x20 cells on one spine", bookPages(6, 40, 20)));
  out.push_back(make("nm_fins_64", "nonmanifold", "64x64 plate with two crossing 64x24 fins on its lattice",
                     crossingFins(64, 24)));
  out.push_back(make("nm_beads_20", "nonmanifold", "20 UV spheres 32x16, each touching the next at a pole",
                     beadChain(20, 32, 16)));

  // Multi-component.
  out.push_back(make("multi_particles_20", "multi", "20 icospheres (80 faces), random sizes and places",
                     particles(20, 1, 51)));
  out.push_back(make("multi_particles_600", "multi", "600 icospheres (80 faces), random sizes and places",
                     particles(600, 1, 52)));
  out.push_back(make("multi_boxes_300", "multi", "300 boxes (48 faces), random sizes and places, overlapping",
                     scatteredBoxes(300, 53)));
  out.push_back(make("multi_tori_chain_12", "multi", "12 interlinked tori 64x16", toriChain(12, 64, 16)));
  return out;
}

}  // namespace wfc_bench
