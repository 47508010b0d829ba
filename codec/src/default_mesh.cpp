#include "wfc/default_mesh.h"

#include <cmath>

namespace wfc {
namespace {

struct Vec3 {
  double x, y, z;
};
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3 normalized(Vec3 a) {
  double l = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  return (1 / l) * a;
}

Vec3 trefoil(double t) {
  return {std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t), -std::sin(3 * t)};
}

}  // namespace

Mesh defaultMesh(int segments, int sides) {
  const double kPi = 3.14159265358979323846;
  Mesh m;
  for (int i = 0; i < segments; ++i) {
    double t = 2 * kPi * i / segments;
    Vec3 c = trefoil(t);
    Vec3 tangent = normalized(trefoil(t + 1e-4) - trefoil(t - 1e-4));
    Vec3 normal = normalized(cross(tangent, Vec3{0, 0, 1}));
    Vec3 binormal = cross(tangent, normal);
    for (int j = 0; j < sides; ++j) {
      double a = 2 * kPi * j / sides;
      // A ridge every fourth side keeps the tube from being a plain cylinder.
      double r = 0.35 * (1 + 0.08 * std::cos(4 * a + 6 * t));
      Vec3 p = c + r * std::cos(a) * normal + r * std::sin(a) * binormal;
      m.positions.push_back(float(p.x));
      m.positions.push_back(float(p.y));
      m.positions.push_back(float(p.z));
    }
  }
  auto id = [&](int i, int j) { return uint32_t((i % segments) * sides + (j % sides)); };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      m.triangles.insert(m.triangles.end(), {a, b, c, a, c, d});
    }
  return m;
}

}  // namespace wfc
