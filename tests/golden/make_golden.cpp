// Writes the golden streams of the format version, into tests/golden
// (README there):
//   must-decode/NAME.wfc + NAME.off   streams of the encoder and the meshes
//                                     they decode to
//   must-fail/ERROR-WHAT.wfc          streams that must fail with
//                                     wfc::errorName ERROR, each crafted so
//                                     that exactly the intended check fires
//                                     (every CRC correct unless the CRC is
//                                     the point)
// and the specification's test vectors. There is one format version until a
// release is tagged (format-spec 1.3): a format change regenerates all of
// them.
//
//   wfc_make_golden tests/golden
//   wfc_make_golden --spec-vectors format-spec/test-vectors   (README there)
//
// Every file is checked as it is written: a must-decode stream must decode to
// a mesh equal to its input (wfc::verifyDecoded; bit for bit in lossless +
// keep-order mode), a must-fail stream must give the error its name says.
// The committed files are the test; rerun this only to change them, and
// review the diff (a changed must-decode stream is a format change).
#include <algorithm>
#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "common/byte_io.h"
#include "common/crc32.h"
#include "container/container.h"
#include "raw_container.h"
#include "common/ascending_list.h"
#include "common/rans_coder.h"
#include "streams/correction_stream.h"
#include "streams/edge_stream.h"
#include "streams/hint_stream.h"
#include "streams/winding_stream.h"
#include "streams/vertex_stream.h"
#include "support/attribute_text.h"
#include "support/reference_faces.h"
#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace fs = std::filesystem;
using wfc::Error;
using wfc_test::RawContainer;
using Bytes = std::vector<uint8_t>;

namespace {

// The format version this program writes goldens for.
constexpr uint8_t kCurrentVersion = wfc::kFormatVersion;

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "make_golden: %s\n", what.c_str());
    ++failures;
  }
}

void writeFile(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}
void writeFile(const fs::path& path, const Bytes& bytes) { writeFile(path, std::string(bytes.begin(), bytes.end())); }

// Expected meshes as OFF: 9 significant digits identify a float32 exactly.
std::string offText(const wfc::Mesh& m) {
  std::string s = "OFF\n" + std::to_string(m.vertexCount()) + " " + std::to_string(m.triangleCount()) + " 0\n";
  char buf[128];
  for (size_t i = 0; i < m.vertexCount(); ++i) {
    std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", double(m.positions[3 * i]), double(m.positions[3 * i + 1]),
                  double(m.positions[3 * i + 2]));
    s += buf;
  }
  for (size_t k = 0; k < m.triangleCount(); ++k) {
    std::snprintf(buf, sizeof buf, "3 %u %u %u\n", m.triangles[3 * k], m.triangles[3 * k + 1], m.triangles[3 * k + 2]);
    s += buf;
  }
  return s;
}

// ---------------------------------------------------------------------------
// Input meshes (those of format-spec/test-vectors, plus two that exercise the
// hint stream and the empty cases).

wfc::Mesh triangle() { return {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}}; }

wfc::Mesh tetrahedron() {
  return {{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}};
}

// The seed paper's Fig. 9 (Table 2 coordinates).
wfc::Mesh twoTetrahedra() {
  return {{0, 0, 0, 3, -2, 2, 1, 1, 1, 2, 2, -1, 4, -2, 3}, {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 4, 2, 1, 3, 4, 2, 4, 3}};
}

// Every correction kind (format-spec/test-vectors/README.md, input "corrections").
wfc::Mesh corrections() {
  return {{0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 3, 0, 0, 4, 0, 0, 3.5f, 1, 0, 3.5f, -1, 0.5f,
           4.5f, 1, 0.5f, 2.5f, 1, 0.5f, 0, 0, 5},
          {0, 1, 2, 0, 1, 3, 1, 0, 4, 0, 1, 5, 6, 7, 9, 7, 8, 10, 8, 6, 11, 6, 9, 7, 2, 2, 3, 5, 4, 5}};
}

// Csaszar's 7-vertex torus: the edge graph is K7, every edge is in five
// 3-cycles, so the propagating reconstruction needs decision bits.
wfc::Mesh csaszarTorus() {
  wfc::Mesh m;
  for (int i = 0; i < 7; ++i) {
    double a = 2 * 3.14159265358979 * i / 7, b = 3 * a;
    m.positions.push_back(float((3 + std::cos(b)) * std::cos(a)));
    m.positions.push_back(float((3 + std::cos(b)) * std::sin(a)));
    m.positions.push_back(float(std::sin(b)));
  }
  // (i, i+1, i+3) and (i, i+3, i+2), mod 7.
  for (uint32_t i = 0; i < 7; ++i) {
    m.triangles.insert(m.triangles.end(), {i, (i + 1) % 7, (i + 3) % 7});
    m.triangles.insert(m.triangles.end(), {i, (i + 3) % 7, (i + 2) % 7});
  }
  return m;
}

// Three books of four pages on a strip: non-manifold edges whose face
// counts the encoder lists in the hint stream.
wfc::Mesh pagesOnAStrip() {
  wfc::Mesh m;
  const int n = 4;
  for (int i = 0; i <= n; ++i) m.positions.insert(m.positions.end(), {float(i), 0, 0});
  for (int i = 0; i < n; ++i)
    for (int p = 0; p < 4; ++p) {
      m.positions.insert(m.positions.end(), {i + 0.5f, float(p % 2 ? 1 : -1) * (1 + 0.25f * p), 0.5f * p});
      uint32_t apex = uint32_t(n + 1 + 4 * i + p);
      m.triangles.insert(m.triangles.end(), {uint32_t(i), uint32_t(i + 1), apex});
    }
  return m;
}

// A Moebius strip of n quads, each split in two: non-orientable.
wfc::Mesh mobiusStrip(uint32_t n) {
  wfc::Mesh m;
  for (uint32_t i = 0; i < n; ++i) {
    double a = 2 * 3.14159265358979 * i / n, t = a / 2;
    for (double side : {-0.5, 0.5}) {
      double r = 2 + side * std::cos(t);
      m.positions.insert(m.positions.end(), {float(r * std::cos(a)), float(r * std::sin(a)), float(side * std::sin(t))});
    }
  }
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t a0 = 2 * i, b0 = 2 * i + 1, a1 = 2 * ((i + 1) % n), b1 = 2 * ((i + 1) % n) + 1;
    if (i == n - 1) std::swap(a1, b1);  // the half twist
    m.triangles.insert(m.triangles.end(), {a0, b0, b1, a0, b1, a1});
  }
  return m;
}

// Every face of m with its own three vertices, in face order: a triangle
// soup, whose copies the vertex stream codes as references (format-spec 9.1.8).
wfc::Mesh soupOf(const wfc::Mesh& m) {
  wfc::Mesh out;
  for (uint32_t t : m.triangles) {
    out.positions.insert(out.positions.end(), m.positions.begin() + 3 * t, m.positions.begin() + 3 * t + 3);
    out.triangles.push_back(uint32_t(out.triangles.size()));
  }
  return out;
}

wfc::Mesh pointCloud() { return {{0, 0, 0, 1, 2, 3, -1, 0.5f, 2, 1, 2, 3}, {}}; }

template <typename T>
wfc::VertexAttribute makeAttribute(const char* name, wfc::AttributeKind kind, wfc::AttributeType type,
                                   uint32_t components, std::initializer_list<T> values) {
  wfc::VertexAttribute a;
  a.name = name;
  a.kind = kind;
  a.type = type;
  a.components = components;
  a.data.resize(values.size() * sizeof(T));
  std::memcpy(a.data.data(), values.begin(), a.data.size());
  return a;
}

// The two tetrahedra of Fig. 9 with one attribute of each coding (format-
// spec 16): unit normals (octahedral), texture coordinates (grid), RGBA
// colours (integer), a signed 16-bit label (integer) and a float weight
// with a NaN (raw).
wfc::Mesh attributed() {
  using K = wfc::AttributeKind;
  using T = wfc::AttributeType;
  wfc::Mesh m = twoTetrahedra();
  const float r = 0.57735027f, nan = std::nanf("");
  m.attributes = {
      makeAttribute<float>("normal", K::kNormal, T::kFloat32, 3,
                           {-r, -r, -r, 0.6f, -0.8f, 0, 0, 0.6f, 0.8f, 0, 0.8f, -0.6f, 0.8f, -0.6f, 0}),
      makeAttribute<float>("texcoord", K::kTexCoord, T::kFloat32, 2, {0, 0, 1, 0, 0.25f, 0.75f, 0.5f, 1, 1, 1}),
      makeAttribute<uint8_t>("color", K::kColor, T::kUint8, 4,
                             {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128, 255, 255, 0, 0, 10, 20, 30, 40}),
      makeAttribute<int16_t>("label", K::kGeneric, T::kInt16, 1, {-300, 7, 7, 1000, -1}),
      makeAttribute<float>("weight", K::kGeneric, T::kFloat32, 1, {0.5f, nan, -2.25f, 1e-20f, 3})};
  return m;
}

struct Mode {
  const char* suffix;
  wfc::EncodeOptions options;
};

std::vector<Mode> modes() {
  std::vector<Mode> m(7);
  m[0].suffix = "q14";
  m[1].suffix = "lossless";
  m[1].options.lossless_positions = true;
  m[2].suffix = "q14-keep-order";
  m[2].options.keep_order = true;
  m[3].suffix = "lossless-keep-order";
  m[3].options.lossless_positions = true;
  m[3].options.keep_order = true;
  m[4].suffix = "q14-paper";
  m[4].options.reconstruction = wfc::Reconstruction::kPaper;
  m[5].suffix = "q3-explicit-grid";
  m[5].options.explicit_grid = true;
  m[5].options.grid_origin[0] = -2;
  m[5].options.grid_origin[1] = -2;
  m[5].options.grid_origin[2] = -2;
  m[5].options.grid_step = 0.125;
  m[6].suffix = "q14-level9";  // the vertex stream in prediction order (format-spec 9.1.2)
  m[6].options.level = 9;
  return m;
}

Bytes encodeOrDie(const wfc::Mesh& mesh, const wfc::EncodeOptions& options) {
  Bytes s;
  wfc::Status st = wfc::encode(mesh, options, s);
  if (!st.ok()) {
    std::fprintf(stderr, "make_golden: encode failed: %s\n", st.message.c_str());
    std::exit(1);
  }
  return s;
}

// The decoded mesh is the input up to a renumbering of the vertices: each
// decoded vertex is within half a grid step (bit for bit when lossless) of
// exactly one input vertex, distinct decoded vertices of distinct input
// ones, and the faces, mapped back, are the input's face multiset with the
// same winding (each face in its smallest rotation).
bool sameMeshUpToNumbering(const wfc::Mesh& input, const wfc::EncodeOptions& options, const wfc::Mesh& decoded,
                           std::string& why) {
  const size_t n = input.vertexCount();
  if (decoded.vertexCount() != n || decoded.triangleCount() != input.triangleCount()) {
    why = "counts differ";
    return false;
  }
  const double half = options.lossless_positions ? 0 : 0.5 * wfc::gridStep(input, options) * (1 + 1e-6);
  std::vector<uint32_t> input_of(n);
  std::vector<bool> used(n, false);
  for (size_t d = 0; d < n; ++d) {
    // The first unused match: input vertices at one position are
    // interchangeable unless faces tell them apart (then the faces differ
    // below and the check fails, never passes wrongly).
    size_t found = n;
    for (size_t i = 0; i < n && found == n; ++i) {
      bool near = !used[i];
      for (int a = 0; a < 3; ++a) {
        const float x = decoded.positions[3 * d + a], y = input.positions[3 * i + a];
        near = near && (options.lossless_positions ? std::memcmp(&x, &y, sizeof x) == 0 : std::fabs(double(x) - y) <= half);
      }
      if (near) found = i;
    }
    if (found == n) {
      why = "decoded vertex " + std::to_string(d) + " is at no unmatched input vertex";
      return false;
    }
    used[found] = true;
    input_of[d] = uint32_t(found);
  }
  auto rotated = [](uint32_t a, uint32_t b, uint32_t c) {
    std::array<uint32_t, 3> t = {a, b, c};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  std::vector<std::array<uint32_t, 3>> want, got;
  for (size_t k = 0; k < input.triangleCount(); ++k) {
    const uint32_t* t = &input.triangles[3 * k];
    want.push_back(rotated(t[0], t[1], t[2]));
    const uint32_t* u = &decoded.triangles[3 * k];
    got.push_back(rotated(input_of[u[0]], input_of[u[1]], input_of[u[2]]));
  }
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  if (want != got) {
    why = "the faces differ";
    return false;
  }
  return true;
}

// Whether two input vertices share a float position: then the greedy match
// of sameMeshUpToNumbering may pair a decoded vertex with the wrong copy,
// and only the canonical correspondence (wfc::verifyDecoded) can tell.
bool hasCopies(const wfc::Mesh& m) {
  std::set<std::array<uint32_t, 3>> seen;
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    std::array<uint32_t, 3> key;
    std::memcpy(key.data(), &m.positions[3 * v], 12);
    if (!seen.insert(key).second) return true;
  }
  return false;
}

bool decodesToInput(const wfc::Mesh& input, const wfc::EncodeOptions& options, const wfc::Mesh& decoded,
                    std::string& why) {
  if (!hasCopies(input)) return sameMeshUpToNumbering(input, options, decoded, why);
  const wfc::Status st = wfc::verifyDecoded(input, options, decoded);
  why = st.message;
  return st.ok();
}

void writeMustDecode(const fs::path& dir, const std::string& name, const Bytes& stream, const wfc::Mesh* input,
                     const wfc::EncodeOptions& options) {
  wfc::Mesh decoded;
  wfc::Status st = wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, decoded);
  check(st.ok(), name + ": does not decode: " + st.message);
  if (input) {
    // wfc::verifyDecoded checks the vertex correspondence of the canonical
    // order too; sameMeshUpToNumbering does not depend on it (it matches
    // vertices by position), so a stale canonical order in verify.cpp and
    // a wrong mesh are told apart.
    std::string why;
    check(decodesToInput(*input, options, decoded, why), name + ": decodes to another mesh: " + why);
    if (options.keep_order) {
      st = wfc::verifyDecoded(*input, options, decoded);
      check(st.ok(), name + ": decodes to another mesh: " + st.message);
    }
    if (options.lossless_positions && options.keep_order)
      check(decoded.positions == input->positions && decoded.triangles == input->triangles,
            name + ": lossless keep-order mesh differs bitwise");
  }
  if (input && !options.keep_order && !input->attributes.empty()) {
    st = wfc::verifyDecoded(*input, options, decoded);
    check(st.ok(), name + ": decodes to other attributes: " + st.message);
  }
  writeFile(dir / (name + ".wfc"), stream);
  writeFile(dir / (name + ".off"), offText(decoded));
  if (!decoded.attributes.empty()) writeFile(dir / (name + ".attributes"), wfc_test::attributesText(decoded));
}

// ---------------------------------------------------------------------------
// Crafting.

uint32_t getU32(const Bytes& s, size_t at) {
  return uint32_t(s[at]) | uint32_t(s[at + 1]) << 8 | uint32_t(s[at + 2]) << 16 | uint32_t(s[at + 3]) << 24;
}
void putU32(Bytes& s, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) s[at + i] = uint8_t(v >> (8 * i));
}
void putU32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = uint8_t(v >> (8 * i));
}

RawContainer unpack(const Bytes& s) {
  RawContainer c;
  if (!wfc_test::unpackStream(s.data(), s.size(), c)) {
    std::fprintf(stderr, "make_golden: cannot unpack a stream\n");
    std::exit(1);
  }
  return c;
}

Bytes pack(const RawContainer& c) {
  Bytes s;
  if (!wfc_test::packStream(c, s)) std::exit(1);
  return s;
}

Bytes varints(std::initializer_list<uint64_t> values) {
  Bytes out;
  wfc::ByteWriter w(out);
  for (uint64_t v : values) w.varint(v);
  return out;
}

enum : int { kVertex = 0, kEdge = 1, kCorrection = 2, kWinding = 3, kOrder = 4, kHint = 5 };

void writeMustFail(const fs::path& dir, const std::string& name, const Bytes& stream) {
  const std::string expected = name.substr(0, name.find('-'));
  wfc::Mesh out;
  wfc::Status st = wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, out);
  check(!st.ok() && expected == wfc::errorName(st.code),
        name + ": gives " + wfc::errorName(st.code) + " (" + st.message + "), not " + expected);
  std::printf("  %-58s %s\n", (name + ".wfc").c_str(), st.message.c_str());
  writeFile(dir / (name + ".wfc"), stream);
}


using wfc::EdgeList;

uint32_t fixedU32(const RawContainer& c, size_t at) {
  return uint32_t(c.fixed[at]) | uint32_t(c.fixed[at + 1]) << 8 | uint32_t(c.fixed[at + 2]) << 16 |
         uint32_t(c.fixed[at + 3]) << 24;
}

// Edge list of the complete graph on n vertices, (a, b) sorted, a < b.
EdgeList completeGraph(uint32_t n) {
  EdgeList edges;
  for (uint32_t a = 0; a < n; ++a)
    for (uint32_t b = a + 1; b < n; ++b) edges.emplace_back(a, b);
  return edges;
}

// The edge stream (format-spec 10) of edges over vertices numbered in
// a breadth-first order the decoder can follow.
Bytes frontEdges(uint32_t n, const EdgeList& edges) {
  Bytes out;
  wfc::Status st = wfc::writeFrontEdges(n, edges, out);
  if (!st.ok()) {
    std::fprintf(stderr, "make_golden: writeFrontEdges: %s\n", st.message.c_str());
    std::exit(1);
  }
  return out;
}

EdgeList frontEdgesOf(const RawContainer& c) {
  EdgeList edges;
  const Bytes& e = c.raw[kEdge];
  wfc::Status st = wfc::readFrontEdges(e.data(), e.size(), fixedU32(c, 8), fixedU32(c, 16), edges);
  check(st.ok(), "readFrontEdges of an encoder stream: " + st.message);
  return edges;
}

wfc::Status decodeStatus(const Bytes& s) {
  wfc::Mesh out;
  return wfc::decode(s.data(), s.size(), wfc::DecodeLimits{}, out);
}

// The first single-byte change of raw stream k (bytes in order, values
// ascending) whose stream fails with `error` and a message containing `what`.
// For checks no simple edit reaches (a range-coded stream's bytes have no
// fields to edit); the committed file is what the test checks, by its
// error name (the message may change with the codec).
bool searchByteChange(const Bytes& base, int k, wfc::Error error, const std::string& what, Bytes& found) {
  const RawContainer c0 = unpack(base);
  for (size_t i = 0; i < c0.raw[k].size(); ++i)
    for (int v = 0; v < 256; ++v) {
      if (v == c0.raw[k][i]) continue;
      RawContainer c = c0;
      c.raw[k][i] = uint8_t(v);
      Bytes s = pack(c);
      wfc::Status st = decodeStatus(s);
      if (st.code == error && st.message.find(what) != std::string::npos) {
        found = s;
        return true;
      }
    }
  return false;
}


// ---------------------------------------------------------------------------
// The specification's test vectors (format-spec section 15): a few small
// inputs in every mode and reconstruction, with a README listing each file's
// header, raw streams and decoded mesh.

uint32_t rotr(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

// SHA-256 (FIPS 180-4), for the README's file digests.
std::string sha256Hex(const Bytes& data) {
  static const uint32_t k[64] = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5, 0xd807aa98,
      0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786,
      0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8,
      0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13,
      0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819,
      0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a,
      0x5b9cca4f, 0x682e6ff3, 0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
      0xc67178f2};
  uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  Bytes m = data;
  const uint64_t bits = uint64_t(data.size()) * 8;
  m.push_back(0x80);
  while (m.size() % 64 != 56) m.push_back(0);
  for (int i = 7; i >= 0; --i) m.push_back(uint8_t(bits >> (8 * i)));
  for (size_t off = 0; off < m.size(); off += 64) {
    uint32_t w[64];
    for (int i = 0; i < 16; ++i)
      w[i] = uint32_t(m[off + 4 * i]) << 24 | uint32_t(m[off + 4 * i + 1]) << 16 | uint32_t(m[off + 4 * i + 2]) << 8 |
             uint32_t(m[off + 4 * i + 3]);
    for (int i = 16; i < 64; ++i) {
      uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (int i = 0; i < 64; ++i) {
      uint32_t t1 = hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[i] + w[i];
      uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      hh = g, g = f, f = e, e = d + t1, d = c, c = b, b = a, a = t1 + t2;
    }
    h[0] += a, h[1] += b, h[2] += c, h[3] += d, h[4] += e, h[5] += f, h[6] += g, h[7] += hh;
  }
  char buf[65];
  for (int i = 0; i < 8; ++i) std::snprintf(buf + 8 * i, 9, "%08x", h[i]);
  return buf;
}

std::string g9(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string meshTable(const wfc::Mesh& m) {
  std::string s = "| vertex | x | y | z |\n| ---: | ---: | ---: | ---: |\n";
  for (size_t i = 0; i < m.vertexCount(); ++i)
    s += "| " + std::to_string(i) + " | " + g9(m.positions[3 * i]) + " | " + g9(m.positions[3 * i + 1]) + " | " +
         g9(m.positions[3 * i + 2]) + " |\n";
  s += "\nfaces:";
  for (size_t k = 0; k < m.triangleCount(); ++k)
    s += std::string(k ? ", " : " ") + "(" + std::to_string(m.triangles[3 * k]) + " " +
         std::to_string(m.triangles[3 * k + 1]) + " " + std::to_string(m.triangles[3 * k + 2]) + ")";
  return s + "\n";
}

// The k7-torus (tests/test_meshes.cpp's csaszarTorus, radius 2):
// the coordinates as its README lists them (9 digits: exact float32).
wfc::Mesh k7Torus() {
  wfc::Mesh m = csaszarTorus();
  m.positions = {3,          0,           0,           0.685234725f, 0.859257162f, 0.433883727f,
                 -0.583781421f, 2.55771351f, -0.781831503f, -1.6014533f, 0.771219254f, 0.974927902f,
                 -1.6014533f, -0.771219254f, -0.974927902f, -0.583781421f, -2.55771351f, 0.781831503f,
                 0.685234725f, -0.859257162f, -0.433883727f};
  return m;
}

wfc::Mesh tetrahedraAroundEdge() {
  return {{0, 0, -1, 0, 0, 1, 1, 0, 0, -0.5f, 0.75f, 0, -0.5f, -0.75f, 0},
          {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 4, 1, 0, 3, 4, 1, 4, 3, 0, 2, 4, 1, 4, 2}};
}

wfc::Mesh moebius5() {
  wfc::Mesh m{{2, 0, 0, 1, 2, 1, -2, 1, 0, -2, -1, 1, 1, -2, 0}, {}};
  for (uint32_t i = 0; i < 5; ++i) m.triangles.insert(m.triangles.end(), {i, (i + 1) % 5, (i + 2) % 5});
  return m;
}

// A 6 x 6 grid of vertices (two triangles per square, coordinates on a
// 1/16 lattice: exact float32) with one face listed twice, and a vertex
// joined only by faces with a repeated vertex to grid vertices 5 and 30.
// In the prediction order of format-spec 9.1.2 the duplicate face counts
// twice towards its apex's readiness, which changes the order; the wire
// vertex is predicted by rule 3.
wfc::Mesh gridWithDuplicateFace() {
  const uint32_t n = 6;
  wfc::Mesh m;
  for (uint32_t y = 0; y < n; ++y)
    for (uint32_t x = 0; x < n; ++x)
      m.positions.insert(m.positions.end(), {float(x) + float((x * 7 + y * 3) % 5) / 16, float(y) + float((x * 3 + y * 5) % 7) / 16,
                                             float((x * x + y) % 4) / 8});
  for (uint32_t y = 0; y + 1 < n; ++y)
    for (uint32_t x = 0; x + 1 < n; ++x) {
      const uint32_t p = y * n + x;
      m.triangles.insert(m.triangles.end(), {p, p + 1, p + n + 1, p, p + n + 1, p + n});
    }
  m.triangles.insert(m.triangles.end(), m.triangles.begin() + 36, m.triangles.begin() + 39);  // face 12 again
  const uint32_t w = n * n;
  m.positions.insert(m.positions.end(), {2.5f, 7, 1});
  m.triangles.insert(m.triangles.end(), {5, w, w, 30, w, w});
  return m;
}

int writeSpecVectors(const fs::path& dir) {
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(dir)) fs::remove(e.path());
  struct Input {
    const char* name;
    const char* about;
    wfc::Mesh mesh;
    bool all_modes;
  };
  const std::vector<Input> inputs = {
      {"triangle", "A single triangle.", triangle(), true},
      {"tetrahedron", "A closed tetrahedron, outward winding.", tetrahedron(), true},
      {"two-tetrahedra", "The seed paper's Fig. 9: two tetrahedra glued on a face (Table 2 coordinates).",
       twoTetrahedra(), true},
      {"corrections", "Removed, added, duplicate and explicit faces, an unreferenced vertex.",
       corrections(), true},
      {"k7-torus", "Csaszar's 7-vertex torus: its edge graph is K7.", k7Torus(), false},
      {"tetrahedra-around-edge", "Three tetrahedra around the edge 0-1, inner faces included.",
       tetrahedraAroundEdge(), false},
      {"moebius5", "The 5-vertex Moebius strip, faces (i, i+1, i+2) mod 5.", moebius5(), false},
      {"grid-duplicate-face",
       "A 6 x 6 grid with one face listed twice and a vertex joined by faces with a repeated vertex only; "
       "in its q14-level9 files the duplicate face counts twice in the prediction order (format-spec 9.1.2).",
       gridWithDuplicateFace(), false},
      {"tetrahedron-soup",
       "The tetrahedron as a triangle soup, every face with its own three vertices: 12 vertices at 4 "
       "positions, coded as copies (COPIES, format-spec 9.1.8) in the quantized modes.",
       soupOf(tetrahedron()), false},
      {"attributes",
       "The two tetrahedra of Fig. 9 with one attribute of each coding (format-spec 16): unit normals "
       "(octahedral), texture coordinates (grid), RGBA colours and an int16 label (integer), a float weight "
       "with a NaN (raw).",
       attributed(), true}};
  std::string md =
      "# wfc test vectors, format version " + std::to_string(kCurrentVersion) + "\n\n"
      "Streams written by the reference encoder (`wfc::encode`) from the inputs below, by\n"
      "`wfc_make_golden --spec-vectors format-spec/test-vectors` (tests/golden/make_golden.cpp). A\n"
      "conforming decoder MUST decode each file to exactly the mesh listed: the same coordinates (float32,\n"
      "9 significant digits) and the same faces in the same order with the same first corner.\n\n"
      "File names are `INPUT-MODE-RECONSTRUCTION.wfc`. Modes: `q14` (`EncodeOptions{}`: level 7, 14\n"
      "bits, the default grid; the vertex stream predicts in vertex id order), `lossless` (float\n"
      "positions), `q14-keep-order` (KEEP_ORDER, with the order stream), `q14-level9` (level 9: the\n"
      "vertex stream predicts in the prediction order of format-spec 9.1.2). Reconstructions: `paper`\n"
      "(0, format-spec 6.3) and `propagate` (1, 6.4).\n"
      "Every stream is canonical: the files are fully determined by their input and mode.\n";
  // Mode 3, level 9: the vertex stream in the prediction order of 9.1.2.
  const char* mode_names[] = {"q14", "lossless", "q14-keep-order", "q14-level9"};
  int files = 0;
  for (const Input& in : inputs) {
    md += std::string("\n## Input `") + in.name + "`\n\n" + in.about + "\n\n" + meshTable(in.mesh);
    for (int mode : in.all_modes ? std::vector<int>{0, 1, 2, 3} : std::vector<int>{0, 3})
      for (wfc::Reconstruction r : {wfc::Reconstruction::kPropagate, wfc::Reconstruction::kPaper}) {
        wfc::EncodeOptions o;
        o.lossless_positions = mode == 1;
        if (mode == 1) o.normal_bits = o.texcoord_bits = o.color_bits = o.generic_bits = 0;  // as the CLI's --lossless
        o.keep_order = mode == 2;
        if (mode == 3) o.level = 9;
        o.reconstruction = r;
        const std::string name = std::string(in.name) + "-" + mode_names[mode] + "-" +
                                 (r == wfc::Reconstruction::kPaper ? "paper" : "propagate");
        Bytes s = encodeOrDie(in.mesh, o);
        wfc::Mesh decoded;
        wfc::Status st = wfc::decode(s.data(), s.size(), wfc::DecodeLimits{}, decoded);
        std::string why;
        check(st.ok() && s[4] == kCurrentVersion, name + ": " + st.message);
        check(decodesToInput(in.mesh, o, decoded, why), name + ": decodes to another mesh: " + why);
        for (size_t n = 0; n < s.size(); ++n)
          if (wfc::decode(s.data(), n, wfc::DecodeLimits{}, decoded).code != wfc::Error::kTruncated) {
            check(false, name + ": prefix " + std::to_string(n) + " is not truncated");
            break;
          }
        wfc::decode(s.data(), s.size(), wfc::DecodeLimits{}, decoded);
        writeFile(dir / (name + ".wfc"), s);
        ++files;
        wfc::StreamInfo info;
        wfc::readInfo(s.data(), s.size(), info);
        char flags[8];
        std::snprintf(flags, sizeof flags, "0x%02x", unsigned(s[5]));
        md += "\n### `" + name + ".wfc`\n\n";
        md += std::string("Encoded with `EncodeOptions{}` (level ") + (mode == 3 ? "9" : "7") +
              (o.lossless_positions ? ") with `lossless_positions = true` and every attribute's bits 0" : ", 14 bits, default grid)") +
              (o.keep_order ? " with `keep_order = true`" : "") +
              (r == wfc::Reconstruction::kPaper ? ", `reconstruction = kPaper`" : ", `reconstruction = kPropagate` (the default)") +
              ": " + std::to_string(s.size()) + " bytes, SHA-256 `" + sha256Hex(s) + "`.\n\n";
        md += "Header: version " + std::to_string(kCurrentVersion) + ", flags " + std::string(flags) + ", quantization_bits " +
              std::to_string(info.quantization_bits) + ", reconstruction " + std::to_string(int(info.reconstruction)) +
              ", vertex_count " + std::to_string(info.vertex_count) + ", triangle_count " +
              std::to_string(info.triangle_count) + ", edge_count " + std::to_string(info.edge_count) +
              ", correction_count " + std::to_string(info.correction_count) + ", grid_origin (" +
              g9(info.grid_origin[0]) + ", " + g9(info.grid_origin[1]) + ", " + g9(info.grid_origin[2]) +
              "), grid_step " + [&] {
                char b[40];
                std::snprintf(b, sizeof b, "%.17g", info.grid_step);
                return std::string(b);
              }() + ".\n\n";
        md += "Streams (hex):\n\n| stream | bytes |\n| --- | --- |\n";
        const RawContainer c = unpack(s);
        for (int k = 0; k < 6; ++k) {
          std::string hex;
          char b[4];
          for (uint8_t x : c.raw[k]) std::snprintf(b, sizeof b, "%s%02x", hex.empty() ? "" : " ", x), hex += b;
          md += std::string("| ") + info.stream_names[k] + " | " + (hex.empty() ? "(empty)" : "`" + hex + "`") + " |\n";
        }
        for (size_t a = 0; a < c.attribute_raw.size(); ++a) {
          std::string hex;
          char b[4];
          for (uint8_t x : c.attribute_raw[a]) std::snprintf(b, sizeof b, "%s%02x", hex.empty() ? "" : " ", x), hex += b;
          md += "| attribute " + std::to_string(a) + " `" + info.attributes[a].name + "` (" + info.attributes[a].coding +
                ") | " + (hex.empty() ? "(empty)" : "`" + hex + "`") + " |\n";
        }
        md += "\nDecoded mesh:\n\n" + meshTable(decoded);
        if (!decoded.attributes.empty())
          md += "\nDecoded attributes (per vertex, each component's bytes in hex, little-endian):\n\n```\n" +
                wfc_test::attributesText(decoded) + "```\n";
      }
  }
  writeFile(dir / "README.md", md);
  std::printf("%d test vectors in %s\n", files, dir.c_str());
  return failures ? 1 : 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--spec-vectors") == 0) return writeSpecVectors(argv[2]);
  if (argc != 2) {
    std::fprintf(stderr, "usage: wfc_make_golden GOLDEN_DIR | --spec-vectors DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  const fs::path decode_dir = root / "must-decode", fail_dir = root / "must-fail";
  fs::create_directories(decode_dir);
  fs::create_directories(fail_dir);
  for (const fs::path& d : {decode_dir, fail_dir})
    for (const auto& e : fs::directory_iterator(d)) fs::remove(e.path());

  // ---- must-decode, the current version ----
  struct Input {
    const char* name;
    wfc::Mesh mesh;
  };
  const std::vector<Input> inputs = {{"triangle", triangle()},           {"tetrahedron", tetrahedron()},
                                     {"two-tetrahedra", twoTetrahedra()}, {"corrections", corrections()},
                                     {"csaszar-torus", csaszarTorus()},   {"pages-on-a-strip", pagesOnAStrip()}};
  for (const Input& in : inputs)
    for (const Mode& m : modes()) {
      Bytes s = encodeOrDie(in.mesh, m.options);
      check(s.size() > 4 && s[4] == kCurrentVersion,
            std::string(in.name) + "-" + m.suffix + ": the encoder did not write the current version");
      writeMustDecode(decode_dir, std::string(in.name) + "-" + m.suffix, s, &in.mesh, m.options);
    }
  wfc::EncodeOptions plain;
  writeMustDecode(decode_dir, "empty-q14", encodeOrDie(wfc::Mesh{}, plain), nullptr, plain);
  wfc::Mesh cloud = pointCloud();
  writeMustDecode(decode_dir, "point-cloud-q14", encodeOrDie(cloud, plain), &cloud, plain);
  {
    // Copies (format-spec 9.1.8): a soup in the default, keep-order and
    // prediction-order modes; the header's COPIES flag must be set.
    const wfc::Mesh soup = soupOf(twoTetrahedra());
    for (const Mode& m : modes()) {
      if (m.options.lossless_positions || m.options.explicit_grid) continue;
      Bytes s = encodeOrDie(soup, m.options);
      check((s[5] & 0x10) != 0, std::string("copies-") + m.suffix + ": COPIES is not set");
      writeMustDecode(decode_dir, std::string("copies-") + m.suffix, s, &soup, m.options);
    }
  }
  wfc::Mesh mobius_mesh = mobiusStrip(5);
  writeMustDecode(decode_dir, "moebius-strip-q14", encodeOrDie(mobius_mesh, plain), &mobius_mesh, plain);
  {
    // Attributes (format-spec 16) in the default, keep-order and lossless
    // (every attribute bit 0) modes.
    const wfc::Mesh mesh = attributed();
    wfc::EncodeOptions keep_order, lossless;
    keep_order.keep_order = true;
    lossless.lossless_positions = true;
    lossless.normal_bits = lossless.texcoord_bits = lossless.color_bits = lossless.generic_bits = 0;
    writeMustDecode(decode_dir, "attributes-q14", encodeOrDie(mesh, plain), &mesh, plain);
    writeMustDecode(decode_dir, "attributes-q14-keep-order", encodeOrDie(mesh, keep_order), &mesh, keep_order);
    writeMustDecode(decode_dir, "attributes-lossless", encodeOrDie(mesh, lossless), &mesh, lossless);
  }

  // Streams no encoder writes that a decoder MUST still decode (format-spec
  // 13, "Not corrupted"): an edge that no face uses, vertices out of
  // canonical order, listed edge face counts.
  {
    // A triangle and an isolated vertex, with the edge (2, 3) added. The
    // vertex stream is predicted over the edges (the isolated vertex's
    // parent changes), so it is rewritten from the base's cells over the
    // new edges: the same positions.
    wfc::Mesh mesh = triangle();
    mesh.positions.insert(mesh.positions.end(), {5, 5, 5});
    Bytes base = encodeOrDie(mesh, plain);
    RawContainer c = unpack(base);
    EdgeList edges = frontEdgesOf(c);
    check(edges == EdgeList{{0, 1}, {0, 2}, {1, 2}}, "unused-edge: the triangle is not vertices 0 1 2");
    wfc::Mesh canonical;
    check(wfc::decode(base.data(), base.size(), wfc::DecodeLimits{}, canonical).ok(), "unused-edge: base");
    std::vector<int32_t> cells;
    const Bytes& vs = c.raw[kVertex];
    const wfc_test::ReferenceFaces faces = wfc_test::referenceFaces(canonical.triangles, edges);
    wfc::Status st = wfc::readPredictedCells(vs.data(), vs.size(), 4, wfc::PredictorFaces::ofCandidates(faces.candidates, faces.instances), edges, 0,
                                             (1 << 14) - 1, false, cells);
    check(st.ok(), "unused-edge: base cells: " + st.message);
    edges.emplace_back(2, 3);
    c.raw[kEdge] = frontEdges(4, edges);
    const wfc_test::ReferenceFaces new_faces = wfc_test::referenceFaces(canonical.triangles, edges);
    wfc::VertexStreamOptions on_the_grid;  // the cells of a 14-bit default grid
    on_the_grid.min_cell = 0, on_the_grid.max_cell = (1 << 14) - 1;
    wfc::writePredictedCells(cells, wfc::PredictorFaces::ofCandidates(new_faces.candidates, new_faces.instances), edges, on_the_grid, c.raw[kVertex]);
    putU32(c.fixed + 16, 4);  // edge_count
    Bytes crafted = pack(c);
    wfc::Mesh got;
    wfc::decode(crafted.data(), crafted.size(), wfc::DecodeLimits{}, got);
    check(got.positions == canonical.positions && got.triangles == canonical.triangles,
          "crafted-unused-edge decodes differently from its base");
    writeMustDecode(decode_dir, "crafted-unused-edge", crafted, nullptr, plain);
  }
  {
    // Vertices in reverse canonical order, lossless: K4 has the same edge
    // stream in any numbering, so the same mesh up to vertex numbering.
    wfc::Mesh mesh = tetrahedron();
    wfc::EncodeOptions lossless;
    lossless.lossless_positions = true;
    Bytes base = encodeOrDie(mesh, lossless);
    RawContainer c = unpack(base);
    std::vector<uint8_t>& v = c.raw[kVertex];
    std::vector<uint8_t> reversed;
    for (size_t i = v.size() / 12; i-- > 0;) reversed.insert(reversed.end(), v.begin() + long(12 * i), v.begin() + long(12 * i + 12));
    v = reversed;
    check(c.raw[kEdge] == frontEdges(4, completeGraph(4)), "noncanonical: tetrahedron edge stream is not K4");
    c.raw[kWinding].clear();
    Bytes crafted = pack(c);
    wfc::Status st = decodeStatus(crafted);
    check(st.ok(), "crafted-noncanonical-vertex-order: " + st.message);
    writeMustDecode(decode_dir, "crafted-noncanonical-vertex-order", crafted, nullptr, lossless);
  }
  {
    // Hints listing every edge's face count that is not 2 (the encoder's
    // third hint set): the reconstruction needs no correction and no
    // decision for this mesh with or without them, so the same mesh decodes.
    wfc::Mesh mesh = pagesOnAStrip();
    Bytes base = encodeOrDie(mesh, plain);
    wfc::Mesh canonical;
    wfc::decode(base.data(), base.size(), wfc::DecodeLimits{}, canonical);
    std::vector<std::pair<uint32_t, uint32_t>> edges;
    for (size_t k = 0; k < canonical.triangleCount(); ++k)
      for (int j = 0; j < 3; ++j) {
        uint32_t a = canonical.triangles[3 * k + j], b = canonical.triangles[3 * k + (j + 1) % 3];
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(edges.begin(), edges.end(), wfc::edgeOrderLess);  // the edge list's order (6.1)
    std::vector<std::pair<uint32_t, uint32_t>> counts;  // (edge id, faces)
    for (size_t i = 0, id = 0; i < edges.size(); ++id) {
      size_t j = i;
      while (j < edges.size() && edges[j] == edges[i]) ++j;
      if (j - i != 2) counts.emplace_back(uint32_t(id), uint32_t(j - i));
      i = j;
    }
    wfc::Hints hints;  // no decision
    for (const auto& count : counts) hints.edge_face_counts.push_back({count.first, count.second});
    RawContainer c = unpack(base);
    wfc::writeHints(hints, c.raw[kHint]);
    Bytes crafted = pack(c);
    writeMustDecode(decode_dir, "crafted-listed-edge-face-counts", crafted, &mesh, plain);
  }

  // ---- must-fail, the current version ----
  std::printf("must-fail:\n");
  const Bytes tet = encodeOrDie(tetrahedron(), plain);                 // no correction, no winding
  wfc::EncodeOptions keep;
  keep.keep_order = true;
  const Bytes corr_keep = encodeOrDie(corrections(), keep);            // every stream but hints
  wfc::EncodeOptions lossless;
  lossless.lossless_positions = true;
  const Bytes tet_lossless = encodeOrDie(tetrahedron(), lossless);
  const Bytes torus = encodeOrDie(csaszarTorus(), plain);              // decision bits
  const Bytes strip = encodeOrDie(pagesOnAStrip(), plain);             // listed edge face counts
  const Bytes mobius = encodeOrDie(mobius_mesh, plain);                // a twisted edge
  const Bytes two_tet = encodeOrDie(twoTetrahedra(), plain);
  const Bytes empty = encodeOrDie(wfc::Mesh{}, plain);
  for (const Bytes* s : {&tet, &corr_keep, &tet_lossless, &torus, &strip, &mobius, &two_tet, &empty})
    check((*s)[4] == kCurrentVersion, "a must-fail base stream is not of the current version");

  // Header fields are edited in the raw container (the bytes of the
  // fixed fields, the counts as u32 at 8, 12, 16, 20, the grid at 24) and
  // packed again, so that the checksum is right and the field check fires.
  auto header = [](const Bytes& s, size_t at, std::initializer_list<uint8_t> bytes) {
    RawContainer c = unpack(s);
    for (uint8_t b : bytes) c.fixed[at++] = b;
    return pack(c);
  };
  auto headerU32 = [](const Bytes& s, size_t at, uint32_t v) {
    RawContainer c = unpack(s);
    putU32(c.fixed + at, v);
    return pack(c);
  };
  auto raw = [](const Bytes& s, const std::function<void(RawContainer&)>& edit) {
    RawContainer c = unpack(s);
    edit(c);
    return pack(c);
  };
  // A correction stream written from c, with the header's counts to match.
  auto withCorrections = [&](const Bytes& s, const wfc::Corrections& c, uint32_t triangles) {
    return raw(s, [&](RawContainer& r) {
      wfc::writeCorrections(c, r.raw[kCorrection]);
      putU32(r.fixed + 20, uint32_t(c.count()));
      putU32(r.fixed + 12, triangles);
    });
  };
  auto withWinding = [&](const Bytes& s, const wfc::WindingHints& w) {
    return raw(s, [&](RawContainer& r) { wfc::writeWinding(w, r.raw[kWinding]); });
  };
  auto withHints = [&](const Bytes& s, const wfc::Hints& h) {
    return raw(s, [&](RawContainer& r) { wfc::writeHints(h, r.raw[kHint]); });
  };
  auto hintsOf = [&](const Bytes& s) {
    RawContainer c = unpack(s);
    wfc::Hints h;
    const Bytes& b = c.raw[kHint];
    check(wfc::readHints(b.data(), b.size(), fixedU32(c, 16), 1u << 20, h).ok(), "hints of an encoder stream");
    return h;
  };
  auto windingOf = [&](const Bytes& s) {
    RawContainer c = unpack(s);
    wfc::WindingHints w;
    const Bytes& b = c.raw[kWinding];
    check(wfc::readWinding(b.data(), b.size(), fixedU32(c, 16), fixedU32(c, 12), w).ok(), "winding of an encoder stream");
    return w;
  };

  // Header and container (format-spec 14, items 1 to 12).
  writeMustFail(fail_dir, "truncated-empty-file", {});
  writeMustFail(fail_dir, "truncated-magic", {'W', 'F', 'C'});
  writeMustFail(fail_dir, "truncated-header", Bytes(tet.begin(), tet.begin() + 10));
  writeMustFail(fail_dir, "truncated-header-count-varint", [&] {
    Bytes s = headerU32(tet, 8, 1000);  // a two-byte vertex_count varint
    return Bytes(s.begin(), s.begin() + 9);  // cut after its first byte
  }());
  writeMustFail(fail_dir, "truncated-last-stream", Bytes(tet.begin(), tet.end() - 5));
  writeMustFail(fail_dir, "truncated-checksum", Bytes(tet.begin(), tet.end() - 1));
  writeMustFail(fail_dir, "bad_magic", [&] {
    Bytes s = tet;
    s[2] = 'D';
    return s;
  }());
  writeMustFail(fail_dir, "bad_magic-ply-file", Bytes{'p', 'l', 'y', '\n', 'f', 'o', 'r', 'm', 'a', 't'});
  writeMustFail(fail_dir, "unsupported_version-0", header(tet, 4, {0}));
  // An older version: never released, so no longer decodable (format-spec 1.3).
  writeMustFail(fail_dir, "unsupported_version-" + std::to_string(kCurrentVersion - 1) + "-older",
                header(tet, 4, {uint8_t(kCurrentVersion - 1)}));
  writeMustFail(fail_dir, "unsupported_version-" + std::to_string(kCurrentVersion + 1), header(tet, 4, {uint8_t(kCurrentVersion + 1)}));
  writeMustFail(fail_dir, "unsupported_version-255", header(tet, 4, {255}));
  writeMustFail(fail_dir, "unsupported_version-reconstruction-2", header(tet, 7, {2}));
  writeMustFail(fail_dir, "corrupt_stream-count-above-32-bits", [&] {
    // vertex_count as the five-byte varint of 2^32 (the checksum fixed).
    Bytes s(tet.begin(), tet.begin() + 8);
    s.insert(s.end(), {0x80, 0x80, 0x80, 0x80, 0x10});
    Bytes rest(tet.begin() + 9, tet.end() - 4);  // the tetrahedron's vertex_count is one byte
    s.insert(s.end(), rest.begin(), rest.end());
    const uint32_t crc = wfc::crc32(s.data(), s.size());
    for (int i = 0; i < 4; ++i) s.push_back(uint8_t(crc >> (8 * i)));
    return s;
  }());
  writeMustFail(fail_dir, "checksum_mismatch-header", [&] {
    Bytes s = tet;
    s[8] ^= 2;  // vertex_count 4 -> 6, checksum not fixed (the sizes still add up)
    return s;
  }());
  writeMustFail(fail_dir, "checksum_mismatch-stream", [&] {
    Bytes s = tet;
    s[s.size() - 8] ^= 0x10;  // inside the last stream
    return s;
  }());
  writeMustFail(fail_dir, "checksum_mismatch-checksum", [&] {
    Bytes s = tet;
    s.back() ^= 1;
    return s;
  }());
  writeMustFail(fail_dir, "reserved_bits_set-flags", header(tet, 5, {0x20}));
  writeMustFail(fail_dir, "reserved_bits_set-flags-bit7", header(tet, 5, {0x80}));
  writeMustFail(fail_dir, "corrupt_stream-quantization-bits-31", header(tet, 6, {31}));
  writeMustFail(fail_dir, "corrupt_stream-quantization-bits-0", header(tet, 6, {0}));
  writeMustFail(fail_dir, "corrupt_stream-float-positions-with-quantization-bits", header(tet_lossless, 6, {14}));
  writeMustFail(fail_dir, "corrupt_stream-float-positions-with-explicit-grid", header(tet_lossless, 5, {0x06}));
  writeMustFail(fail_dir, "corrupt_stream-float-positions-with-copies", header(tet_lossless, 5, {0x12}));
  writeMustFail(fail_dir, "corrupt_stream-grid-origin-infinite", header(tet, 24, {0, 0, 0x80, 0x7f}));
  writeMustFail(fail_dir, "corrupt_stream-grid-step-nan", header(tet, 36, {0, 0, 0, 0, 0, 0, 0xf8, 0x7f}));
  writeMustFail(fail_dir, "corrupt_stream-grid-step-zero", header(tet, 36, {0, 0, 0, 0, 0, 0, 0, 0}));
  writeMustFail(fail_dir, "corrupt_stream-order-stream-without-keep-order", header(corr_keep, 5, {0x00}));
  writeMustFail(fail_dir, "corrupt_stream-hint-stream-for-paper-reconstruction", header(torus, 7, {0}));
  writeMustFail(fail_dir, "trailing_bytes", [&] {
    Bytes s = tet;
    s.push_back(0);
    return s;
  }());
  writeMustFail(fail_dir, "limit_exceeded-vertices", headerU32(tet, 8, (1u << 28) + 1));
  writeMustFail(fail_dir, "limit_exceeded-triangles", headerU32(tet, 12, (1u << 29) + 1));
  writeMustFail(fail_dir, "limit_exceeded-edges", headerU32(tet, 16, (1u << 29) + 1));
  // Counts within the count limits whose working memory exceeds the
  // default 2 GiB budget (format-spec 13): a few bytes may not make the
  // decoder reserve gigabytes.
  writeMustFail(fail_dir, "limit_exceeded-memory-budget", raw(tet, [](RawContainer& c) {
    putU32(c.fixed + 8, 1u << 24);   // 16M vertices
    putU32(c.fixed + 16, 3u << 23);  // 25M edges
    putU32(c.fixed + 12, 1u << 25);  // 33M triangles
  }));

  // Streams, forged through raw containers so the checksum is right. The
  // coded streams (format-spec 2.4) are found damaged by the coder's
  // exact-end rule (the state back at its start, every byte read, an even
  // size), its initial-state rule, or by the counts the symbols add up to.
  writeMustFail(fail_dir, "corrupt_stream-edge-stream-cut-short", raw(tet, [](RawContainer& c) { c.raw[kEdge].resize(c.raw[kEdge].size() - 2); }));
  writeMustFail(fail_dir, "corrupt_stream-edge-stream-odd-size",
                raw(tet, [](RawContainer& c) { c.raw[kEdge].push_back(0); }));
  writeMustFail(fail_dir, "corrupt_stream-edge-stream-trailing-word",
                raw(tet, [](RawContainer& c) { c.raw[kEdge].insert(c.raw[kEdge].end(), {0, 0}); }));
  writeMustFail(fail_dir, "corrupt_stream-edge-stream-bad-initial-state", raw(tet, [](RawContainer& c) {
    c.raw[kEdge][2] = 0, c.raw[kEdge][3] = 0;  // a state below 2^16
  }));
  writeMustFail(fail_dir, "corrupt_stream-edge-stream-empty-with-vertices",
                raw(tet, [](RawContainer& c) { c.raw[kEdge].clear(); }));
  writeMustFail(fail_dir, "corrupt_stream-edge-stream-without-vertices", raw(empty, [&](RawContainer& c) {
    c.raw[kEdge] = unpack(tet).raw[kEdge];  // the bytes of a tetrahedron, no vertex to put them on
  }));
  writeMustFail(fail_dir, "corrupt_stream-edge-count-below-stream", headerU32(tet, 16, 5));
  writeMustFail(fail_dir, "corrupt_stream-edge-count-above-stream", headerU32(tet, 16, 7));
  writeMustFail(fail_dir, "corrupt_stream-edge-count-far-above-stream", headerU32(tet, 16, 1000));
  writeMustFail(fail_dir, "corrupt_stream-vertex-count-above-stream", headerU32(tet, 8, 5));
  writeMustFail(fail_dir, "corrupt_stream-vertex-count-far-above-stream", headerU32(tet, 8, 1000));
  {
    // More new neighbours announced than vertices remain.
    Bytes s;
    check(searchByteChange(torus, kEdge, wfc::Error::kCorruptStream, "vertices are left", s),
          "no single-byte change of the torus edge stream announces more neighbours than vertices");
    writeMustFail(fail_dir, "corrupt_stream-edge-neighbours-beyond-vertices-left", s);
  }
  writeMustFail(fail_dir, "limit_exceeded-candidates-complete-graph-30", raw(tet_lossless, [](RawContainer& c) {
    // K30: 4060 3-cycles, above the default 4 x 435 + 1024 (found before
    // the positions, which the decoder reads last).
    c.raw[kVertex].assign(12 * 30, 0);
    c.raw[kEdge] = frontEdges(30, completeGraph(30));
    putU32(c.fixed + 8, 30);
    putU32(c.fixed + 16, 435);
  }));
  // The quantized vertex stream (format-spec 9.1), read last.
  {
    // A copy that names a vertex not decoded yet (9.1.7, rule 4).
    const Bytes soup = encodeOrDie(soupOf(twoTetrahedra()), plain);
    Bytes s;
    check(searchByteChange(soup, kVertex, wfc::Error::kCorruptStream, "places back, but only", s),
          "no single-byte change of the soup's vertex stream makes a copy name a vertex not yet decoded");
    writeMustFail(fail_dir, "corrupt_stream-copy-beyond-decoded-vertices", s);
    // COPIES set on a stream written without: the first vertex after the
    // first reads a copy decision where a residual was coded.
    writeMustFail(fail_dir, "corrupt_stream-copies-flag-on-a-stream-without", header(tet, 5, {0x10}));
  }
  writeMustFail(fail_dir, "corrupt_stream-vertex-stream-cut-short", raw(tet, [](RawContainer& c) { c.raw[kVertex].resize(c.raw[kVertex].size() - 2); }));
  // The vertex stream is the size of its rANS part (one varint byte for the
  // tetrahedron), that part, the raw bits (format-spec 2.5).
  writeMustFail(fail_dir, "corrupt_stream-vertex-stream-rans-part-odd-size",
                raw(tet, [](RawContainer& c) { ++c.raw[kVertex][0]; }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-stream-rans-part-past-the-end",
                raw(tet, [](RawContainer& c) { c.raw[kVertex][0] = uint8_t(c.raw[kVertex].size()); }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-stream-rans-size-not-canonical", raw(tet, [](RawContainer& c) {
    std::vector<uint8_t>& v = c.raw[kVertex];
    v[0] |= 0x80;  // the same value with a redundant zero group (format-spec 2.2)
    v.insert(v.begin() + 1, 0x00);
  }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-stream-trailing-byte",
                raw(tet, [](RawContainer& c) { c.raw[kVertex].push_back(0); }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-stream-trailing-word",
                raw(tet, [](RawContainer& c) { c.raw[kVertex].insert(c.raw[kVertex].end(), {0, 0}); }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-stream-raw-padding-bit-set",
                raw(tet, [](RawContainer& c) { c.raw[kVertex].back() |= 0x80; }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-stream-bad-initial-state", raw(tet, [](RawContainer& c) {
    c.raw[kVertex][3] = 0, c.raw[kVertex][4] = 0;  // the state's upper half: below 2^16
  }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-stream-empty-with-vertices",
                raw(tet, [](RawContainer& c) { c.raw[kVertex].clear(); }));
  // The cells of a 14-bit stream read on a 1-bit grid (cells 0 and 1).
  writeMustFail(fail_dir, "corrupt_stream-vertex-cell-outside-grid", header(tet, 6, {1}));
  {
    Bytes s;
    check(searchByteChange(tet, kVertex, wfc::Error::kCorruptStream, "outside the grid", s),
          "no single-byte change of the tetrahedron vertex stream puts a cell outside the grid");
    writeMustFail(fail_dir, "corrupt_stream-vertex-cell-outside-grid-byte-changed", s);
  }
  writeMustFail(fail_dir, "corrupt_stream-float-vertex-nan", raw(tet_lossless, [](RawContainer& c) {
    std::vector<uint8_t>& v = c.raw[kVertex];
    v[0] = 0, v[1] = 0, v[2] = 0xc0, v[3] = 0x7f;
  }));
  writeMustFail(fail_dir, "corrupt_stream-float-vertex-stream-size", raw(tet_lossless, [](RawContainer& c) { c.raw[kVertex].resize(47); }));
  // Streams of another mesh in a consistent container: each stream is
  // well formed, but not for this header and these other streams.
  writeMustFail(fail_dir, "corrupt_stream-edge-stream-of-another-mesh",
                raw(tet, [&](RawContainer& c) { c.raw[kEdge] = unpack(two_tet).raw[kEdge]; }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-stream-of-another-mesh",
                raw(tet, [&](RawContainer& c) { c.raw[kVertex] = unpack(two_tet).raw[kVertex]; }));
  writeMustFail(fail_dir, "corrupt_stream-float-vertex-stream-of-another-mesh",
                raw(tet_lossless, [&](RawContainer& c) { c.raw[kVertex] = unpack(encodeOrDie(twoTetrahedra(), lossless)).raw[kVertex]; }));
  writeMustFail(fail_dir, "corrupt_stream-quantized-vertex-stream-with-float-flag", raw(tet, [&](RawContainer& c) {
    c.raw[kVertex] = unpack(tet_lossless).raw[kVertex];
  }));
  // Corrections (the tetrahedron's four candidates are all faces).
  auto corrections = [](std::vector<uint32_t> removed, std::vector<uint32_t> added,
                        std::vector<wfc::CornerTriple> explicit_faces) {
    wfc::Corrections c;
    c.removed = std::move(removed);
    c.added = std::move(added);
    c.explicit_faces = std::move(explicit_faces);
    return c;
  };
  writeMustFail(fail_dir, "corrupt_stream-correction-stream-cut-short", raw(withCorrections(tet, corrections({}, {1}, {}), 5), [](RawContainer& c) {
    c.raw[kCorrection].resize(c.raw[kCorrection].size() - 2);
  }));
  writeMustFail(fail_dir, "corrupt_stream-correction-count-mismatch", headerU32(tet, 20, 1));
  writeMustFail(fail_dir, "corrupt_stream-triangle-count-mismatch", headerU32(tet, 12, 5));
  writeMustFail(fail_dir, "corrupt_stream-correction-stream-without-entries", raw(tet, [](RawContainer& c) {
    wfc::RansEncoder e;  // three zero counts: "nothing" is said by an empty stream
    wfc::AscendingListModels removed, added;
    wfc::GammaModel explicit_count;
    wfc::encodeAscending(e, removed, {}, true);
    wfc::encodeAscending(e, added, {}, false);
    wfc::encodeGamma(e, explicit_count, 0);
    e.finish(c.raw[kCorrection]);
  }));
  writeMustFail(fail_dir, "corrupt_stream-correction-removed-out-of-range", withCorrections(tet, corrections({4}, {}, {}), 3));
  {
    // A candidate the reconstruction rejected: the false triangle of the
    // two-tetrahedra input, found by trying each.
    bool found = false;
    for (uint32_t t = 0; t < 64 && !found; ++t) {
      const Bytes s = withCorrections(two_tet, corrections({t}, {}, {}), fixedU32(unpack(two_tet), 12) - 1);
      const wfc::Status st = decodeStatus(s);
      if (st.message.find("is not a reconstructed face") != std::string::npos) {
        writeMustFail(fail_dir, "corrupt_stream-correction-removed-not-accepted", s);
        found = true;
      }
    }
    check(found, "no rejected candidate to remove in two-tetrahedra");
  }
  writeMustFail(fail_dir, "corrupt_stream-correction-removed-and-added", withCorrections(tet, corrections({2}, {2}, {}), 4));
  writeMustFail(fail_dir, "corrupt_stream-correction-added-out-of-range", withCorrections(tet, corrections({}, {4}, {}), 5));
  writeMustFail(fail_dir, "corrupt_stream-correction-explicit-face-with-distinct-vertices",
                withCorrections(tet, corrections({}, {}, {{0, 1, 2}}), 5));
  writeMustFail(fail_dir, "corrupt_stream-correction-explicit-face-not-smallest-rotation",
                withCorrections(tet, corrections({}, {}, {{1, 3, 1}}), 5));  // (1, 1, 3) rotated
  writeMustFail(fail_dir, "corrupt_stream-correction-explicit-vertex-out-of-range",
                withCorrections(tet, corrections({}, {}, {{0, 0, 4}}), 5));
  writeMustFail(fail_dir, "corrupt_stream-correction-explicit-faces-unsorted",
                withCorrections(tet, corrections({}, {}, {{1, 1, 3}, {1, 1, 2}}), 6));
  // Winding stream: twisted edges, then flipped components.
  auto winding = [](std::vector<uint32_t> twisted, std::vector<uint32_t> flipped) {
    wfc::WindingHints w;
    w.twisted_edges = std::move(twisted);
    w.flipped_components = std::move(flipped);
    return w;
  };
  writeMustFail(fail_dir, "corrupt_stream-winding-twisted-edge-out-of-range", withWinding(tet, winding({6}, {})));
  writeMustFail(fail_dir, "corrupt_stream-winding-flipped-component-out-of-range", withWinding(tet, winding({}, {4})));
  writeMustFail(fail_dir, "corrupt_stream-winding-stream-without-entries", raw(tet, [](RawContainer& c) {
    wfc::RansEncoder e;
    wfc::AscendingListModels twisted, flipped;
    wfc::encodeAscending(e, twisted, {}, true);
    wfc::encodeAscending(e, flipped, {}, true);
    e.finish(c.raw[kWinding]);
  }));
  writeMustFail(fail_dir, "corrupt_stream-winding-trailing-word", raw(withWinding(tet, winding({}, {0})), [](RawContainer& c) {
    c.raw[kWinding].insert(c.raw[kWinding].end(), {0, 0});
  }));
  writeMustFail(fail_dir, "corrupt_stream-winding-twisted-edge-not-manifold",
                withWinding(encodeOrDie(triangle(), plain), winding({0}, {})));
  writeMustFail(fail_dir, "corrupt_stream-winding-flipped-component-does-not-exist", withWinding(tet, winding({}, {1})));
  {
    // A Moebius strip has no consistent orientation: without its twisted
    // edges the joins around the strip contradict.
    wfc::WindingHints w = windingOf(mobius);
    check(!w.twisted_edges.empty(), "mobius winding stream: expected twisted edges");
    w.twisted_edges.clear();
    writeMustFail(fail_dir, "corrupt_stream-winding-edge-contradicts", withWinding(mobius, w));
  }
  // Order stream (format-spec 11).
  writeMustFail(fail_dir, "corrupt_stream-order-stream-missing", raw(corr_keep, [](RawContainer& c) { c.raw[kOrder].clear(); }));
  writeMustFail(fail_dir, "corrupt_stream-order-stream-cut-short",
                raw(corr_keep, [](RawContainer& c) { c.raw[kOrder].resize(c.raw[kOrder].size() - 2); }));
  writeMustFail(fail_dir, "corrupt_stream-order-stream-trailing-word",
                raw(corr_keep, [](RawContainer& c) { c.raw[kOrder].insert(c.raw[kOrder].end(), {0, 0}); }));
  {
    Bytes s;
    check(searchByteChange(corr_keep, kOrder, wfc::Error::kCorruptStream, "names no", s),
          "no single-byte change of the corrections keep-order stream names a placed vertex or face");
    writeMustFail(fail_dir, "corrupt_stream-order-names-nothing-left", s);
  }
  // Hint stream.
  writeMustFail(fail_dir, "corrupt_stream-hint-stream-without-hints", raw(torus, [](RawContainer& c) {
    wfc::RansEncoder e;
    wfc::AscendingListModels listed;
    wfc::GammaModel decision_count;
    wfc::encodeAscending(e, listed, {}, true);
    wfc::encodeGamma(e, decision_count, 0);
    e.finish(c.raw[kHint]);
  }));
  {
    wfc::Hints h = hintsOf(torus);
    check(!h.decisions.empty(), "torus hint stream: expected decisions");
    wfc::Hints more = h, fewer = h;
    more.decisions.push_back(0);
    fewer.decisions.pop_back();
    writeMustFail(fail_dir, "corrupt_stream-hint-decisions-left-unused", withHints(torus, more));
    writeMustFail(fail_dir, "corrupt_stream-hint-decisions-run-short", withHints(torus, fewer));
  }
  writeMustFail(fail_dir, "corrupt_stream-hint-trailing-word",
                raw(torus, [](RawContainer& c) { c.raw[kHint].insert(c.raw[kHint].end(), {0, 0}); }));
  {
    wfc::Hints h;
    h.edge_face_counts = {{fixedU32(unpack(strip), 16), 1}};  // edge id E: out of range
    writeMustFail(fail_dir, "corrupt_stream-hint-listed-edge-out-of-range", withHints(strip, h));
    h.edge_face_counts = {{0, 0}};  // written as the code 2^32 - 2, one past the largest count
    writeMustFail(fail_dir, "corrupt_stream-hint-edge-face-count-too-large", withHints(strip, h));
  }

  // Attributes (format-spec 16): descriptors (16.2) and streams. The
  // attributes of attributed(): 0 normal (octahedral), 1 texcoord (grid),
  // 2 color (integer), 3 label (integer), 4 weight (raw). A descriptor's
  // bytes: kind, type, components, coding, name length, name, fields.
  {
    const Bytes attr = encodeOrDie(attributed(), plain);
    auto descriptor = [&](size_t a, size_t at, uint8_t value) {
      return raw(attr, [=](RawContainer& c) { c.attribute_fields[a][at] = value; });
    };
    const size_t fields_of_texcoord = 5 + std::strlen("texcoord");  // its bits byte
    writeMustFail(fail_dir, "corrupt_stream-attribute-unknown-kind", descriptor(3, 0, 4));
    writeMustFail(fail_dir, "corrupt_stream-attribute-unknown-type", descriptor(2, 1, 7));
    writeMustFail(fail_dir, "corrupt_stream-attribute-components-zero", descriptor(2, 2, 0));
    writeMustFail(fail_dir, "corrupt_stream-attribute-unknown-coding", descriptor(4, 3, 4));
    writeMustFail(fail_dir, "corrupt_stream-attribute-octahedral-not-a-normal", descriptor(0, 0, 3));
    // The texture coordinates (grid, 2 components) relabelled a normal: a
    // normal is 3 float32 components in every coding.
    writeMustFail(fail_dir, "corrupt_stream-attribute-normal-of-two-components", descriptor(1, 0, 0));
    writeMustFail(fail_dir, "corrupt_stream-attribute-octahedral-bits-17", descriptor(0, 5 + 6, 17));
    writeMustFail(fail_dir, "corrupt_stream-attribute-grid-bits-31", descriptor(1, fields_of_texcoord, 31));
    writeMustFail(fail_dir, "corrupt_stream-attribute-grid-of-an-integer-type", descriptor(1, 1, 2));
    // label: int16 with minimum -300 (zigzag 599: 0xd7 0x04) and range 1300;
    // a minimum of 32767 (zigzag 65534: 0xfe 0xff 0x03) puts the range past
    // the type's largest value.
    writeMustFail(fail_dir, "corrupt_stream-attribute-integer-range-outside-type", raw(attr, [](RawContainer& c) {
      std::vector<uint8_t>& f = c.attribute_fields[3];
      const size_t at = 5 + std::strlen("label");
      f.erase(f.begin() + long(at), f.begin() + long(at) + 2);
      f.insert(f.begin() + long(at), {0xfe, 0xff, 0x03});
    }));
    writeMustFail(fail_dir, "corrupt_stream-attribute-raw-stream-size",
                  raw(attr, [](RawContainer& c) { c.attribute_raw[4].pop_back(); }));
    for (size_t a : {size_t(0), size_t(1), size_t(2)}) {
      const std::string what = a == 0 ? "normal" : a == 1 ? "grid" : "integer";
      writeMustFail(fail_dir, "corrupt_stream-attribute-" + what + "-stream-cut-short",
                    raw(attr, [=](RawContainer& c) { c.attribute_raw[a].resize(c.attribute_raw[a].size() - 2); }));
      writeMustFail(fail_dir, "corrupt_stream-attribute-" + what + "-stream-trailing-word",
                    raw(attr, [=](RawContainer& c) { c.attribute_raw[a].insert(c.attribute_raw[a].end(), {0, 0}); }));
    }
    // A cell outside its grid: the first single-byte change of the normal
    // stream that the range check catches.
    {
      const RawContainer c0 = unpack(attr);
      bool found = false;
      for (size_t i = 0; i < c0.attribute_raw[0].size() && !found; ++i)
        for (int v = 0; v < 256 && !found; ++v) {
          RawContainer c = c0;
          c.attribute_raw[0][i] = uint8_t(v);
          const Bytes s = pack(c);
          const wfc::Status st = decodeStatus(s);
          if (st.code == wfc::Error::kCorruptStream && st.message.find("outside the grid") != std::string::npos) {
            writeMustFail(fail_dir, "corrupt_stream-attribute-normal-outside-grid", s);
            found = true;
          }
        }
      check(found, "no single-byte change of the normal stream leaves the grid");
    }
    // ATTRIBUTES set and a count of 0.
    {
      Bytes s = tet;
      wfc::Header h;
      check(wfc::readHeader(s.data(), s.size(), h).ok(), "tetrahedron header");
      s.insert(s.begin() + long(h.header_bytes), 0);
      s[5] |= wfc::kFlagAttributes;
      s.resize(s.size() - 4);
      const uint32_t crc = wfc::crc32(s.data(), s.size());
      for (int i = 0; i < 4; ++i) s.push_back(uint8_t(crc >> (8 * i)));
      writeMustFail(fail_dir, "corrupt_stream-attribute-flag-without-attributes", s);
    }
    // The memory budget counts the attributes (format-spec 13).
    writeMustFail(fail_dir, "limit_exceeded-attribute-memory", raw(attr, [](RawContainer& c) {
      // Many 4-component attributes over 2^22 vertices: within the count
      // limits, past 2 GiB only with the attributes' working memory.
      putU32(c.fixed + 8, 1u << 22);
      for (int k = 0; k < 60; ++k) {
        c.attribute_fields.push_back({3, 2, 4, 0, 0});  // generic uint8 x4, raw, no name
        c.attribute_raw.push_back({});
      }
    }));
  }

  if (failures) {
    std::fprintf(stderr, "make_golden: %d failure(s)\n", failures);
    return 1;
  }
  return 0;
}
