#include "attribute_inputs.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "wfc/default_mesh.h"

namespace wfc_bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

// splitmix64 and Box-Muller written out, as in families.cpp, so that the
// noise is the same with every standard library.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  double normal() {
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2 * kPi * v);
  }

 private:
  uint64_t state_;
};

struct Box {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  double extent(int d) const { return hi[d] - lo[d]; }
  double centre(int d) const { return 0.5 * (lo[d] + hi[d]); }
};

Box boundingBox(const wfc::Mesh& m) {
  Box b;
  for (int d = 0; d < 3; ++d) {
    b.lo[d] = HUGE_VAL;
    b.hi[d] = -HUGE_VAL;
  }
  for (size_t v = 0; v < m.vertexCount(); ++v)
    for (int d = 0; d < 3; ++d) {
      b.lo[d] = std::min(b.lo[d], double(m.positions[3 * v + d]));
      b.hi[d] = std::max(b.hi[d], double(m.positions[3 * v + d]));
    }
  if (m.vertexCount() == 0)
    for (int d = 0; d < 3; ++d) b.lo[d] = b.hi[d] = 0;
  return b;
}

template <class T>
wfc::VertexAttribute makeAttribute(const char* name, wfc::AttributeKind kind, wfc::AttributeType type,
                                   uint32_t components, const std::vector<T>& values) {
  wfc::VertexAttribute a;
  a.name = name;
  a.kind = kind;
  a.type = type;
  a.components = components;
  a.data.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(a.data.data(), values.data(), a.data.size());
  return a;
}

// Area-weighted: the sum of the (unnormalized) cross products of the faces
// around each vertex, normalized; (0, 0, 1) where that sum is zero.
std::vector<double> geometricNormals(const wfc::Mesh& m) {
  std::vector<double> n(3 * m.vertexCount(), 0.0);
  for (size_t f = 0; f < m.triangleCount(); ++f) {
    const uint32_t* t = &m.triangles[3 * f];
    const float *a = &m.positions[3 * t[0]], *b = &m.positions[3 * t[1]], *c = &m.positions[3 * t[2]];
    const double e1[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
    const double e2[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
    const double x[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    for (int j = 0; j < 3; ++j)
      for (int d = 0; d < 3; ++d) n[3 * t[j] + d] += x[d];
  }
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    double* p = &n[3 * v];
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (l > 0) {
      for (int d = 0; d < 3; ++d) p[d] /= l;
    } else {
      p[0] = p[1] = 0;
      p[2] = 1;
    }
  }
  return n;
}

std::vector<float> toFloat(const std::vector<double>& v) { return std::vector<float>(v.begin(), v.end()); }

// Gaussian noise of sigma per component on unit normals, renormalized: the
// normals a scanner or a normal estimator writes, which the geometry does not
// predict exactly.
std::vector<float> noisyNormals(const std::vector<double>& normals, double sigma, uint64_t seed) {
  Rng rng(seed);
  std::vector<float> out(normals.size());
  for (size_t v = 0; 3 * v < normals.size(); ++v) {
    double p[3];
    for (int d = 0; d < 3; ++d) p[d] = normals[3 * v + d] + sigma * rng.normal();
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int d = 0; d < 3; ++d) out[3 * v + d] = float(l > 0 ? p[d] / l : normals[3 * v + d]);
  }
  return out;
}

// A seam-free chart: the position projected on the two axes of largest
// extent, scaled to [0, 1] (a height field's x, y).
std::vector<float> chartTexcoords(const wfc::Mesh& m, const Box& box) {
  int axes[3] = {0, 1, 2};
  std::sort(axes, axes + 3, [&](int a, int b) { return box.extent(a) > box.extent(b); });
  const double scale = box.extent(axes[0]) > 0 ? 1.0 / box.extent(axes[0]) : 1.0;
  std::vector<float> uv(2 * m.vertexCount());
  for (size_t v = 0; v < m.vertexCount(); ++v)
    for (int k = 0; k < 2; ++k)
      uv[2 * v + k] = float((m.positions[3 * v + axes[k]] - box.lo[axes[k]]) * scale);
  return uv;
}

// A cylindrical wrap around the z axis through the box's centre: u = angle
// / 2 pi in [0, 1), v = height in [0, 1]. The seam (u jumping from 1 to 0)
// runs through faces, not between split vertices, as in a mesh whose
// exporter did not split it.
std::vector<float> wrapTexcoords(const wfc::Mesh& m, const Box& box) {
  const double scale = box.extent(2) > 0 ? 1.0 / box.extent(2) : 1.0;
  std::vector<float> uv(2 * m.vertexCount());
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    const float* p = &m.positions[3 * v];
    const double angle = std::atan2(p[1] - box.centre(1), p[0] - box.centre(0));  // [-pi, pi]
    uv[2 * v] = float(std::min(0.5 + angle / (2 * kPi), 1.0));
    uv[2 * v + 1] = float((p[2] - box.lo[2]) * scale);
  }
  return uv;
}

// Per axis, the position scaled to [0, 1] of the box.
double unitCoordinate(const float* p, const Box& box, int d) {
  return box.extent(d) > 0 ? (p[d] - box.lo[d]) / box.extent(d) : 0.0;
}

std::vector<uint8_t> colorsUint8(const wfc::Mesh& m, const Box& box) {
  std::vector<uint8_t> c(3 * m.vertexCount());
  for (size_t v = 0; v < m.vertexCount(); ++v)
    for (int d = 0; d < 3; ++d) c[3 * v + d] = uint8_t(std::lround(255.0 * unitCoordinate(&m.positions[3 * v], box, d)));
  return c;
}

std::vector<float> colorsFloat(const wfc::Mesh& m, const Box& box) {
  std::vector<float> c(3 * m.vertexCount());
  for (size_t v = 0; v < m.vertexCount(); ++v)
    for (int d = 0; d < 3; ++d) c[3 * v + d] = float(unitCoordinate(&m.positions[3 * v], box, d));
  return c;
}

// Curvature-like: per vertex, the sum over its face edges (v, q) of
// (q - p) . n divided by the sum of |q - p|^2 (2 x mean curvature on a
// smooth surface; each interior edge counts twice, which cancels).
std::vector<float> curvature(const wfc::Mesh& m, const std::vector<double>& normals) {
  const size_t n = m.vertexCount();
  std::vector<double> num(n, 0.0), den(n, 0.0);
  for (size_t f = 0; f < m.triangleCount(); ++f)
    for (int j = 0; j < 3; ++j) {
      const uint32_t v = m.triangles[3 * f + j];
      for (int k = 1; k < 3; ++k) {
        const uint32_t q = m.triangles[3 * f + (j + k) % 3];
        double e[3], dot = 0, len2 = 0;
        for (int d = 0; d < 3; ++d) {
          e[d] = double(m.positions[3 * q + d]) - m.positions[3 * v + d];
          dot += e[d] * normals[3 * v + d];
          len2 += e[d] * e[d];
        }
        num[v] += dot;
        den[v] += len2;
      }
    }
  std::vector<float> out(n);
  for (size_t v = 0; v < n; ++v) out[v] = float(den[v] > 0 ? 2 * num[v] / den[v] : 0.0);
  return out;
}

enum class NormalMade { kGeometric, kNoisy };
enum class TexcoordMade { kChart, kWrap };
enum class ColorMade { kUint8, kFloat };

struct Recipe {
  const char* mesh;
  NormalMade normal;
  TexcoordMade texcoord;
  ColorMade color;
};

constexpr double kNormalNoise = 0.1;  // per component: about 8 degrees off the surface's normal

AttributeMesh withAttributes(BenchMesh base, const Recipe& r, uint64_t seed) {
  AttributeMesh out;
  wfc::Mesh& m = base.mesh;
  m.attributes.clear();
  const Box box = boundingBox(m);
  const std::vector<double> normals = geometricNormals(m);
  using K = wfc::AttributeKind;
  using T = wfc::AttributeType;
  if (r.normal == NormalMade::kGeometric) {
    m.attributes.push_back(makeAttribute("normal", K::kNormal, T::kFloat32, 3, toFloat(normals)));
    out.attribute_notes.push_back("area-weighted from the faces, normalized");
  } else {
    m.attributes.push_back(makeAttribute("normal", K::kNormal, T::kFloat32, 3, noisyNormals(normals, kNormalNoise, seed)));
    out.attribute_notes.push_back("area-weighted, Gaussian noise sigma 0.1 per component, renormalized");
  }
  if (r.texcoord == TexcoordMade::kChart) {
    m.attributes.push_back(makeAttribute("texcoord", K::kTexCoord, T::kFloat32, 2, chartTexcoords(m, box)));
    out.attribute_notes.push_back("seam-free chart: the two longest box axes");
  } else {
    m.attributes.push_back(makeAttribute("texcoord", K::kTexCoord, T::kFloat32, 2, wrapTexcoords(m, box)));
    out.attribute_notes.push_back("cylindrical wrap around z, seam not split");
  }
  if (r.color == ColorMade::kUint8) {
    m.attributes.push_back(makeAttribute("color", K::kColor, T::kUint8, 3, colorsUint8(m, box)));
    out.attribute_notes.push_back("RGB uint8 from the position in the box");
  } else {
    m.attributes.push_back(makeAttribute("color", K::kColor, T::kFloat32, 3, colorsFloat(m, box)));
    out.attribute_notes.push_back("RGB float32 in [0, 1] from the position in the box");
  }
  m.attributes.push_back(makeAttribute("curvature", K::kGeneric, T::kFloat32, 1, curvature(m, normals)));
  out.attribute_notes.push_back("curvature-like scalar, float32");
  base.source = "generated";
  out.base = std::move(base);
  return out;
}

}  // namespace

std::vector<AttributeMesh> generatedAttributeMeshes(bool quick) {
  // Which attributes each mesh gets: every kind on every mesh, the normal
  // and texture variants spread over meshes of every family.
  using N = NormalMade;
  using X = TexcoordMade;
  using C = ColorMade;
  const Recipe small[] = {
      {"wavy_grid_40", N::kGeometric, X::kChart, C::kUint8},
      {"trefoil_48x8", N::kNoisy, X::kWrap, C::kFloat},
  };
  const Recipe families[] = {
      {"holes_terrain_256", N::kGeometric, X::kChart, C::kUint8},
      {"scan_wall_96", N::kGeometric, X::kChart, C::kUint8},
      {"scan_128x96_noisy", N::kNoisy, X::kChart, C::kUint8},
      {"holes_swiss_plane_120", N::kNoisy, X::kChart, C::kUint8},
      {"cad_plate_10x10_h64", N::kGeometric, X::kChart, C::kUint8},
      {"nm_voxels_48", N::kGeometric, X::kChart, C::kUint8},
      {"holes_tube_128x40", N::kGeometric, X::kWrap, C::kFloat},
      {"cad_vase_s360", N::kGeometric, X::kWrap, C::kUint8},
      {"loop_icosa_6", N::kGeometric, X::kWrap, C::kUint8},
      {"loop_cube_5", N::kNoisy, X::kWrap, C::kUint8},
      {"noisy_torus_128x64_n0.005", N::kNoisy, X::kWrap, C::kUint8},
      {"multi_particles_600", N::kNoisy, X::kWrap, C::kFloat},
  };
  std::vector<AttributeMesh> out;
  uint64_t seed = 1000;
  const std::vector<BenchMesh> generated = generatedMeshes();
  for (const Recipe& r : small)
    for (const BenchMesh& m : generated)
      if (m.name == r.mesh) out.push_back(withAttributes(m, r, ++seed));
  if (quick) return out;
  const std::vector<BenchMesh> family = familyMeshes();
  for (const Recipe& r : families)
    for (const BenchMesh& m : family)
      if (m.name == r.mesh) {
        AttributeMesh a = withAttributes(m, r, ++seed);
        a.base.group = m.group;
        out.push_back(std::move(a));
      }
  return out;
}

void loadAttributeCorpus(const std::string& dir, const std::vector<std::string>& only,
                         std::vector<AttributeMesh>& meshes, std::vector<LoadFailure>& failures,
                         int& files_without_attributes) {
  std::vector<BenchMesh> loaded;
  loadCorpus(dir, only, loaded, failures, /*keep_attributes=*/true);
  files_without_attributes = 0;
  for (BenchMesh& m : loaded) {
    if (m.mesh.attributes.empty()) {
      ++files_without_attributes;
      continue;
    }
    AttributeMesh a;
    for (const wfc::VertexAttribute& v : m.mesh.attributes)
      a.attribute_notes.push_back(std::string("as loaded (") + wfc::attributeTypeName(v.type) + " x" +
                                  std::to_string(v.components) + ")");
    a.base = std::move(m);
    meshes.push_back(std::move(a));
  }
}

}  // namespace wfc_bench
