// Writing mesh files: binary little-endian PLY and binary STL store float32
// as is; OBJ, OFF and ASCII PLY and STL write each coordinate as the
// shortest decimal that reads back to the same float32 (std::to_chars), so
// every format but STL round-trips a wfc::Mesh exactly.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "readers.h"

namespace wfc::detail {
namespace {

void appendFloat(std::string& out, float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void appendInteger(std::string& out, uint64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

template <typename T>
void appendBinary(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));  // little-endian hosts only, like the rest of wfc
  out.append(raw, sizeof(T));
}

// The unit normal of a triangle in float32 (zero for a degenerate one):
// STL readers expect one, and viewers shade with it.
void facetNormal(const float* a, const float* b, const float* c, float n[3]) {
  const double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
  const double v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
  double w[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double length = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  for (int d = 0; d < 3; ++d) n[d] = length > 0 && std::isfinite(length) ? float(w[d] / length) : 0.0f;
}

}  // namespace

void writePly(const Mesh& mesh, std::string& out) {
  const size_t v = mesh.vertexCount(), f = mesh.triangleCount();
  // int indices, as most readers expect; uint only where int cannot hold them.
  const bool wide = v > size_t(std::numeric_limits<int32_t>::max());
  out = "ply\nformat binary_little_endian 1.0\ncomment written by wfc\nelement vertex ";
  appendInteger(out, v);
  out += "\nproperty float x\nproperty float y\nproperty float z\nelement face ";
  appendInteger(out, f);
  out += wide ? "\nproperty list uchar uint vertex_indices\nend_header\n"
              : "\nproperty list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + 12 * v + 13 * f);
  for (float x : mesh.positions) appendBinary(out, x);
  for (size_t k = 0; k < f; ++k) {
    out += char(3);
    for (int j = 0; j < 3; ++j) appendBinary(out, mesh.triangles[3 * k + j]);
  }
}

void writePlyAscii(const Mesh& mesh, std::string& out) {
  const size_t v = mesh.vertexCount(), f = mesh.triangleCount();
  out = "ply\nformat ascii 1.0\ncomment written by wfc\nelement vertex ";
  appendInteger(out, v);
  out += "\nproperty float x\nproperty float y\nproperty float z\nelement face ";
  appendInteger(out, f);
  out += v > size_t(std::numeric_limits<int32_t>::max()) ? "\nproperty list uchar uint vertex_indices\nend_header\n"
                                                          : "\nproperty list uchar int vertex_indices\nend_header\n";
  for (size_t i = 0; i < v; ++i) {
    for (int d = 0; d < 3; ++d) {
      if (d > 0) out += ' ';
      appendFloat(out, mesh.positions[3 * i + d]);
    }
    out += '\n';
  }
  for (size_t k = 0; k < f; ++k) {
    out += '3';
    for (int j = 0; j < 3; ++j) {
      out += ' ';
      appendInteger(out, mesh.triangles[3 * k + j]);
    }
    out += '\n';
  }
}

void writeObj(const Mesh& mesh, std::string& out) {
  out = "# written by wfc\n";
  for (size_t i = 0; i < mesh.vertexCount(); ++i) {
    out += 'v';
    for (int d = 0; d < 3; ++d) {
      out += ' ';
      appendFloat(out, mesh.positions[3 * i + d]);
    }
    out += '\n';
  }
  for (size_t k = 0; k < mesh.triangleCount(); ++k) {
    out += 'f';
    for (int j = 0; j < 3; ++j) {
      out += ' ';
      appendInteger(out, uint64_t(mesh.triangles[3 * k + j]) + 1);
    }
    out += '\n';
  }
}

void writeOff(const Mesh& mesh, std::string& out) {
  out = "OFF\n";
  appendInteger(out, mesh.vertexCount());
  out += ' ';
  appendInteger(out, mesh.triangleCount());
  out += " 0\n";
  for (size_t i = 0; i < mesh.vertexCount(); ++i) {
    for (int d = 0; d < 3; ++d) {
      if (d > 0) out += ' ';
      appendFloat(out, mesh.positions[3 * i + d]);
    }
    out += '\n';
  }
  for (size_t k = 0; k < mesh.triangleCount(); ++k) {
    out += '3';
    for (int j = 0; j < 3; ++j) {
      out += ' ';
      appendInteger(out, mesh.triangles[3 * k + j]);
    }
    out += '\n';
  }
}

void writeStl(const Mesh& mesh, std::string& out) {
  // The header must not start with "solid": readers take that for ASCII STL.
  out.assign(80, ' ');
  const char kTitle[] = "binary STL written by wfc";
  out.replace(0, sizeof kTitle - 1, kTitle);
  appendBinary(out, uint32_t(mesh.triangleCount()));
  out.reserve(kStlHeaderBytes + kStlFacetBytes * mesh.triangleCount());
  for (size_t k = 0; k < mesh.triangleCount(); ++k) {
    const float* corner[3];
    for (int j = 0; j < 3; ++j) corner[j] = &mesh.positions[3 * size_t(mesh.triangles[3 * k + j])];
    float normal[3];
    facetNormal(corner[0], corner[1], corner[2], normal);
    for (float x : normal) appendBinary(out, x);
    for (int j = 0; j < 3; ++j)
      for (int d = 0; d < 3; ++d) appendBinary(out, corner[j][d]);
    appendBinary(out, uint16_t(0));
  }
}

void writeStlAscii(const Mesh& mesh, std::string& out) {
  out = "solid wfc\n";
  for (size_t k = 0; k < mesh.triangleCount(); ++k) {
    const float* corner[3];
    for (int j = 0; j < 3; ++j) corner[j] = &mesh.positions[3 * size_t(mesh.triangles[3 * k + j])];
    float normal[3];
    facetNormal(corner[0], corner[1], corner[2], normal);
    out += "facet normal";
    for (float x : normal) {
      out += ' ';
      appendFloat(out, x);
    }
    out += "\n outer loop\n";
    for (int j = 0; j < 3; ++j) {
      out += "  vertex";
      for (int d = 0; d < 3; ++d) {
        out += ' ';
        appendFloat(out, corner[j][d]);
      }
      out += '\n';
    }
    out += " endloop\nendfacet\n";
  }
  out += "endsolid wfc\n";
}

}  // namespace wfc::detail
