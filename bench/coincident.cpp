// wfc_coincident_meshes: writes the coincident-vertex families of issue 13
// (seams, flat-shaded boxes, triangle soups, random duplicates) as binary PLY,
// each with its welded twin, for bench/coincident.sh, which encodes them with
// wfc and draco_encoder and breaks wfc's bytes down per stream (COINCIDENT.md).
//
// A copy is a vertex whose float position is bitwise equal to an earlier
// vertex's: what glTF writes at every seam and what exporters write for
// flat normals. The welded twin merges them, as Draco does (and so gives up
// the input's vertex identity, which wfc keeps unless --weld).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "wfc/mesh_io.h"
#include "wfc/wfc.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

void addVertex(wfc::Mesh& m, double x, double y, double z) {
  m.positions.push_back(float(x));
  m.positions.push_back(float(y));
  m.positions.push_back(float(z));
}
void addFace(wfc::Mesh& m, uint32_t a, uint32_t b, uint32_t c) {
  m.triangles.push_back(a);
  m.triangles.push_back(b);
  m.triangles.push_back(c);
}

// A (columns + 1) x (rows + 1) grid of (u, v) in [0,1]^2, mapped by f, with
// the column u = 1 a copy of u = 0 (a texture seam) when seam_u, the row
// v = 1 a copy of v = 0 when seam_v; poles (f gives one point for a whole
// row) stay copies too, as exporters write them.
template <typename F>
wfc::Mesh uvGrid(int columns, int rows, F f) {
  wfc::Mesh m;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= columns; ++i) {
      double p[3];
      f(double(i % columns) / columns, double(j) / rows, p);
      addVertex(m, p[0], p[1], p[2]);
    }
  auto id = [&](int i, int j) { return uint32_t(j * (columns + 1) + i); };
  // A quad at a pole has two corners at one point: its other triangle stays.
  auto same = [&](uint32_t a, uint32_t b) { return std::memcmp(&m.positions[3 * a], &m.positions[3 * b], 12) == 0; };
  auto face = [&](uint32_t a, uint32_t b, uint32_t c) {
    if (!same(a, b) && !same(b, c) && !same(c, a)) addFace(m, a, b, c);
  };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

// Sphere split along one meridian; its poles are a row of copies each.
wfc::Mesh seamSphere(int columns, int rows) {
  return uvGrid(columns, rows, [](double u, double v, double* p) {
    const double theta = 2 * kPi * u, phi = kPi * v;
    // The poles are one point each (sin(pi) is not 0 in doubles; + 0.0
    // makes -0 products +0).
    const double r = v == 0 || v == 1 ? 0.0 : std::sin(phi);
    p[0] = r * std::cos(theta) + 0.0;
    p[1] = r * std::sin(theta) + 0.0;
    p[2] = std::cos(phi);
  });
}

// Torus split along both seams (u and v), rows wrapping.
wfc::Mesh seamTorus(int columns, int rows) {
  return uvGrid(columns, rows, [rows](double u, double v, double* p) {
    const double theta = 2 * kPi * u, phi = 2 * kPi * (double(int(std::lround(v * rows)) % rows) / rows);
    p[0] = (1 + 0.35 * std::cos(phi)) * std::cos(theta);
    p[1] = (1 + 0.35 * std::cos(phi)) * std::sin(theta);
    p[2] = 0.35 * std::sin(phi);
  });
}

// A box of n x n quads per side, every side with its own vertices (flat
// normals): corners 3 copies, edges 2.
wfc::Mesh flatBox(int n, double sx, double sy, double sz) {
  wfc::Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const uint32_t base = uint32_t(m.vertexCount());
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          double q[3];
          q[axis] = side;
          q[(axis + 1) % 3] = double(i) / n;
          q[(axis + 2) % 3] = double(j) / n;
          addVertex(m, (q[0] - 0.5) * sx, (q[1] - 0.5) * sy, (q[2] - 0.5) * sz);
        }
      auto id = [&](int i, int j) { return base + uint32_t(j * (n + 1) + i); };
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          // Outward winding: flip on the lower side.
          if (side == 1) {
            addFace(m, id(i, j), id(i + 1, j), id(i + 1, j + 1));
            addFace(m, id(i, j), id(i + 1, j + 1), id(i, j + 1));
          } else {
            addFace(m, id(i, j), id(i + 1, j + 1), id(i + 1, j));
            addFace(m, id(i, j), id(i, j + 1), id(i + 1, j + 1));
          }
        }
    }
  return m;
}

// Every face its own three vertices, in the face order.
wfc::Mesh soup(const wfc::Mesh& in) {
  wfc::Mesh m;
  for (size_t f = 0; f < in.triangleCount(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = in.triangles[3 * f + k];
      m.positions.insert(m.positions.end(), in.positions.begin() + 3 * v, in.positions.begin() + 3 * v + 3);
    }
    addFace(m, uint32_t(3 * f), uint32_t(3 * f + 1), uint32_t(3 * f + 2));
  }
  return m;
}

// share of the vertices gets a copy, which takes over the faces in which the
// vertex is the first corner (a split vertex, as a careless exporter writes).
wfc::Mesh randomDuplicates(const wfc::Mesh& in, double share, uint32_t seed) {
  wfc::Mesh m = in;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const size_t n = in.vertexCount();
  std::vector<uint32_t> copy_of(n, UINT32_MAX);
  for (size_t v = 0; v < n; ++v)
    if (u(rng) < share) {
      copy_of[v] = uint32_t(m.vertexCount());
      m.positions.insert(m.positions.end(), in.positions.begin() + 3 * v, in.positions.begin() + 3 * v + 3);
    }
  for (size_t f = 0; f < m.triangleCount(); ++f)
    if (copy_of[m.triangles[3 * f]] != UINT32_MAX) m.triangles[3 * f] = copy_of[m.triangles[3 * f]];
  return m;
}

// Bitwise-equal positions merged, first occurrence kept, in its order.
wfc::Mesh weld(const wfc::Mesh& in) {
  wfc::Mesh m;
  std::map<std::tuple<uint32_t, uint32_t, uint32_t>, uint32_t> seen;
  std::vector<uint32_t> to(in.vertexCount());
  for (size_t v = 0; v < in.vertexCount(); ++v) {
    uint32_t b[3];
    std::memcpy(b, &in.positions[3 * v], 12);
    auto it = seen.emplace(std::make_tuple(b[0], b[1], b[2]), uint32_t(m.vertexCount())).first;
    if (it->second == m.vertexCount())
      m.positions.insert(m.positions.end(), in.positions.begin() + 3 * v, in.positions.begin() + 3 * v + 3);
    to[v] = it->second;
  }
  for (uint32_t t : in.triangles) m.triangles.push_back(to[t]);
  return m;
}

bool write(const std::string& dir, const std::string& name, const wfc::Mesh& m) {
  std::string bytes;
  wfc::Status st = wfc::writeMesh(m, wfc::MeshFileFormat::kPly, bytes);
  if (st.ok()) {
    std::ofstream f(dir + "/" + name + ".ply", std::ios::binary);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    if (!f) st = wfc::Status::failure(wfc::Error::kIoError, "cannot write");
  }
  if (!st.ok()) std::fprintf(stderr, "%s: %s\n", name.c_str(), st.message.c_str());
  return st.ok();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: wfc_coincident_meshes DIR\n  writes NAME.ply and NAME-welded.ply per family\n");
    return 2;
  }
  const std::string dir = argv[1];
  const wfc::Mesh torus = seamTorus(96, 48);
  const std::vector<std::pair<std::string, wfc::Mesh>> meshes = {
      {"sphere_seam", seamSphere(96, 48)},
      {"torus_seam", torus},
      {"box_flat_1", flatBox(1, 1, 1, 1)},
      {"box_flat_24", flatBox(24, 3, 2, 1)},
      {"torus_soup", soup(weld(torus))},
      {"sphere_soup", soup(weld(seamSphere(48, 24)))},
      {"torus_dup2", randomDuplicates(weld(torus), 0.02, 1)},
      {"torus_dup20", randomDuplicates(weld(torus), 0.20, 2)},
  };
  bool ok = true;
  for (const auto& [name, mesh] : meshes) {
    const wfc::Mesh welded = weld(mesh);
    std::printf("%-12s %7zu vertices at %7zu positions, %7zu faces\n", name.c_str(), mesh.vertexCount(),
                welded.vertexCount(), mesh.triangleCount());
    ok &= write(dir, name, mesh) && write(dir, name + "-welded", welded);
  }
  return ok ? 0 : 1;
}
