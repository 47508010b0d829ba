// Writes the golden streams of tests/golden (README there):
//   must-decode/v2/NAME.wfc + NAME.off   streams of the current encoder (format
//                                        version 2) and the meshes they decode to
//   must-fail/ERROR-WHAT.wfc             streams that must fail with wfc::errorName
//                                        ERROR, each crafted so that exactly the
//                                        intended check fires (every CRC correct
//                                        unless the CRC is the point)
// must-decode/v1 is copied from format-spec/test-vectors (version 1), not written here.
//
//   wfc_make_golden tests/golden
//
// Every file is checked as it is written: a must-decode stream must decode to
// a mesh equal to its input (wfc::verifyDecoded; bit for bit in lossless +
// keep-order mode), a must-fail stream must give the error its name says.
// The committed files are the test; rerun this only to change them, and
// review the diff (a changed must-decode stream is a format change).
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "byte_io.h"
#include "crc32.h"
#include "raw_container.h"
#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace fs = std::filesystem;
using wfc::Error;
using wfc_test::RawContainer;
using Bytes = std::vector<uint8_t>;

namespace {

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

wfc::Mesh pointCloud() { return {{0, 0, 0, 1, 2, 3, -1, 0.5f, 2, 1, 2, 3}, {}}; }

struct Mode {
  const char* suffix;
  wfc::EncodeOptions options;
};

std::vector<Mode> modes() {
  std::vector<Mode> m(6);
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

void writeMustDecode(const fs::path& dir, const std::string& name, const Bytes& stream, const wfc::Mesh* input,
                     const wfc::EncodeOptions& options) {
  wfc::Mesh decoded;
  wfc::Status st = wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, decoded);
  check(st.ok(), name + ": does not decode: " + st.message);
  if (input) {
    st = wfc::verifyDecoded(*input, options, decoded);
    check(st.ok(), name + ": decodes to another mesh: " + st.message);
    if (options.lossless_positions && options.keep_order)
      check(decoded.positions == input->positions && decoded.triangles == input->triangles,
            name + ": lossless keep-order mesh differs bitwise");
  }
  writeFile(dir / (name + ".wfc"), stream);
  writeFile(dir / (name + ".off"), offText(decoded));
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

size_t headerBytes(const Bytes& s) { return s[4] == 1 ? 108 : 120; }
size_t streamCount(const Bytes& s) { return s[4] == 1 ? 5 : 6; }

// Recompute the header CRC after editing header fields.
Bytes fixHeaderCrc(Bytes s) {
  const size_t h = headerBytes(s);
  putU32(s, h - 4, wfc::crc32(s.data(), h - 4));
  return s;
}

// Offset of stream k's stored bytes.
size_t streamOffset(const Bytes& s, int k) {
  size_t at = headerBytes(s);
  for (int i = 0; i < k; ++i) at += getU32(s, 44 + 12 * size_t(i));
  return at;
}

// Replace stream k's stored bytes (not a zstd frame necessarily), fixing the
// table's stored_size and crc32 (raw_size given) and the header CRC.
Bytes withStoredStream(const Bytes& s, int k, const Bytes& stored, uint32_t raw_size) {
  Bytes out(s.begin(), s.begin() + long(headerBytes(s)));
  for (size_t i = 0; i < streamCount(s); ++i) {
    size_t at = streamOffset(s, int(i)), n = getU32(s, 44 + 12 * i);
    if (int(i) == k) {
      out.insert(out.end(), stored.begin(), stored.end());
      putU32(out, 44 + 12 * i, uint32_t(stored.size()));
      putU32(out, 48 + 12 * i, raw_size);
      putU32(out, 52 + 12 * i, wfc::crc32(stored.data(), stored.size()));
    } else {
      out.insert(out.end(), s.begin() + long(at), s.begin() + long(at + n));
    }
  }
  return fixHeaderCrc(out);
}

Bytes storedStream(const Bytes& s, int k) {
  size_t at = streamOffset(s, k);
  return Bytes(s.begin() + long(at), s.begin() + long(at + getU32(s, 44 + 12 * size_t(k))));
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

// Raw edge stream of the complete graph on n vertices.
Bytes completeGraphEdges(uint32_t n) {
  Bytes out;
  wfc::ByteWriter w(out);
  for (uint32_t a = 0; a < n; ++a) {
    w.varint(n - 1 - a);
    for (uint32_t b = a + 1; b < n; ++b) w.varint(0);
  }
  return out;
}

void writeMustFail(const fs::path& dir, const std::string& name, const Bytes& stream) {
  const std::string expected = name.substr(0, name.find('-'));
  wfc::Mesh out;
  wfc::Status st = wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, out);
  check(!st.ok() && expected == wfc::errorName(st.code),
        name + ": gives " + wfc::errorName(st.code) + " (" + st.message + "), not " + expected);
  std::printf("  %-58s %s\n", (name + ".wfc").c_str(), st.message.c_str());
  writeFile(dir / (name + ".wfc"), stream);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: wfc_make_golden GOLDEN_DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  const fs::path v2 = root / "must-decode" / "v2", fail_dir = root / "must-fail";
  fs::create_directories(v2);
  fs::create_directories(fail_dir);
  for (const fs::path& d : {v2, fail_dir})
    for (const auto& e : fs::directory_iterator(d)) fs::remove(e.path());

  // ---- must-decode, version 2 ----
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
      writeMustDecode(v2, std::string(in.name) + "-" + m.suffix, s, &in.mesh, m.options);
    }
  wfc::EncodeOptions plain;
  writeMustDecode(v2, "empty-q14", encodeOrDie(wfc::Mesh{}, plain), nullptr, plain);
  wfc::Mesh cloud = pointCloud();
  writeMustDecode(v2, "point-cloud-q14", encodeOrDie(cloud, plain), &cloud, plain);

  // Streams no encoder writes that a decoder MUST still decode (format-spec
  // 13, "Not corrupted"): an edge that no face uses, vertices out of
  // canonical order.
  {
    wfc::Mesh mesh = triangle();
    mesh.positions.insert(mesh.positions.end(), {5, 5, 5});  // an isolated vertex 3
    Bytes base = encodeOrDie(mesh, plain);
    RawContainer c = unpack(base);
    // Vertex 3 is last in canonical order (largest Morton code); vertex 2's
    // forward degree goes from 0 to 1 with the edge (2, 3).
    std::vector<uint8_t>& edges = c.raw[kEdge];
    check(edges.size() == 7 && edges[5] == 0 && edges[6] == 0, "unused-edge: unexpected edge stream");
    edges = {edges[0], edges[1], edges[2], edges[3], edges[4], 1, 0, 0};
    putU32(c.fixed + 16, 4);  // edge_count
    Bytes crafted = pack(c);
    wfc::Mesh expected, got;
    wfc::decode(base.data(), base.size(), wfc::DecodeLimits{}, expected);
    wfc::decode(crafted.data(), crafted.size(), wfc::DecodeLimits{}, got);
    check(got.positions == expected.positions && got.triangles == expected.triangles,
          "crafted-unused-edge decodes differently from its base");
    writeMustDecode(v2, "crafted-unused-edge", crafted, nullptr, plain);
  }
  {
    // Vertices in reverse canonical order, lossless, with the edge stream
    // renumbered to match: the same mesh up to vertex numbering.
    wfc::Mesh mesh = tetrahedron();
    wfc::EncodeOptions lossless;
    lossless.lossless_positions = true;
    Bytes base = encodeOrDie(mesh, lossless);
    RawContainer c = unpack(base);
    std::vector<uint8_t>& v = c.raw[kVertex];
    std::vector<uint8_t> reversed;
    for (size_t i = v.size() / 12; i-- > 0;) reversed.insert(reversed.end(), v.begin() + long(12 * i), v.begin() + long(12 * i + 12));
    v = reversed;
    // Complete graph K4 in any numbering: the same edge stream.
    check(c.raw[kEdge] == completeGraphEdges(4), "noncanonical: tetrahedron edge stream is not K4");
    c.raw[kWinding].clear();
    Bytes crafted = pack(c);
    wfc::Mesh got;
    wfc::Status st = wfc::decode(crafted.data(), crafted.size(), wfc::DecodeLimits{}, got);
    check(st.ok(), "crafted-noncanonical-vertex-order: " + st.message);
    writeMustDecode(v2, "crafted-noncanonical-vertex-order", crafted, nullptr, lossless);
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
    std::sort(edges.begin(), edges.end());
    std::vector<std::pair<uint32_t, uint32_t>> counts;  // (edge id, faces)
    for (size_t i = 0, id = 0; i < edges.size(); ++id) {
      size_t j = i;
      while (j < edges.size() && edges[j] == edges[i]) ++j;
      if (j - i != 2) counts.emplace_back(uint32_t(id), uint32_t(j - i));
      i = j;
    }
    Bytes hint;
    wfc::ByteWriter w(hint);
    w.varint(counts.size());
    for (size_t k = 0; k < counts.size(); ++k) {
      w.varint(k == 0 ? counts[k].first : counts[k].first - counts[k - 1].first - 1);
      w.varint(counts[k].second == 1 ? 0 : counts[k].second - 2);
    }
    w.varint(0);  // no decision
    RawContainer c = unpack(base);
    c.raw[kHint] = hint;
    Bytes crafted = pack(c);
    writeMustDecode(v2, "crafted-listed-edge-face-counts", crafted, &mesh, plain);
  }

  // ---- must-fail ----
  std::printf("must-fail:\n");
  const Bytes tet = encodeOrDie(tetrahedron(), plain);                 // v2, no correction, no winding
  wfc::EncodeOptions keep;
  keep.keep_order = true;
  const Bytes corr_keep = encodeOrDie(corrections(), keep);            // every stream but hints
  wfc::EncodeOptions lossless;
  lossless.lossless_positions = true;
  const Bytes tet_lossless = encodeOrDie(tetrahedron(), lossless);
  const Bytes torus = encodeOrDie(csaszarTorus(), plain);              // decision bits
  const Bytes strip = encodeOrDie(pagesOnAStrip(), plain);             // listed edge face counts
  const Bytes mobius = encodeOrDie(mobiusStrip(5), plain);             // a twisted edge
  const Bytes tet_v1 = [] {
    // Version 1 = version 2 without the hint stream, paper reconstruction only.
    wfc::EncodeOptions paper;
    paper.reconstruction = wfc::Reconstruction::kPaper;
    RawContainer c = unpack(encodeOrDie(tetrahedron(), paper));
    c.fixed[4] = 1;
    c.raw[kHint].clear();
    return pack(c);
  }();
  {
    wfc::Mesh m;
    check(wfc::decode(tet_v1.data(), tet_v1.size(), wfc::DecodeLimits{}, m).ok(), "crafted v1 tetrahedron");
  }

  auto header = [](Bytes s, size_t at, std::initializer_list<uint8_t> bytes) {
    for (uint8_t b : bytes) s[at++] = b;
    return fixHeaderCrc(s);
  };
  auto headerU32 = [](Bytes s, size_t at, uint32_t v) {
    putU32(s, at, v);
    return fixHeaderCrc(s);
  };
  auto raw = [](const Bytes& s, const std::function<void(RawContainer&)>& edit) {
    RawContainer c = unpack(s);
    edit(c);
    return pack(c);
  };

  // Header and container (format-spec 13, items 1 to 17).
  writeMustFail(fail_dir, "truncated-empty-file", {});
  writeMustFail(fail_dir, "truncated-magic", {'W', 'F', 'C'});
  writeMustFail(fail_dir, "truncated-header", Bytes(tet.begin(), tet.begin() + 60));
  writeMustFail(fail_dir, "truncated-last-stream", Bytes(tet.begin(), tet.end() - 1));
  writeMustFail(fail_dir, "bad_magic", header(tet, 0, {'W', 'F', 'D'}));
  writeMustFail(fail_dir, "bad_magic-ply-file", Bytes{'p', 'l', 'y', '\n', 'f', 'o', 'r', 'm', 'a', 't'});
  writeMustFail(fail_dir, "unsupported_version-0", header(tet, 4, {0}));
  writeMustFail(fail_dir, "unsupported_version-3", header(tet, 4, {3}));
  writeMustFail(fail_dir, "unsupported_version-reconstruction-2", header(tet, 7, {2}));
  writeMustFail(fail_dir, "unsupported_version-v1-reconstruction-1", header(tet_v1, 7, {1}));
  writeMustFail(fail_dir, "checksum_mismatch-header", [&] {
    Bytes s = tet;
    s[8] ^= 1;  // vertex_count, CRC not fixed
    return s;
  }());
  writeMustFail(fail_dir, "reserved_bits_set-flags", header(tet, 5, {0x08}));
  writeMustFail(fail_dir, "reserved_bits_set-flags-bit7", header(tet, 5, {0x80}));
  writeMustFail(fail_dir, "corrupt_stream-quantization-bits-31", header(tet, 6, {31}));
  writeMustFail(fail_dir, "corrupt_stream-quantization-bits-0", header(tet, 6, {0}));
  writeMustFail(fail_dir, "corrupt_stream-float-positions-with-quantization-bits", header(tet_lossless, 6, {14}));
  writeMustFail(fail_dir, "corrupt_stream-float-positions-with-grid", header(tet_lossless, 36, {0, 0, 0, 0, 0, 0, 0xf0, 0x3f}));
  writeMustFail(fail_dir, "corrupt_stream-grid-origin-infinite", header(tet, 24, {0, 0, 0x80, 0x7f}));
  writeMustFail(fail_dir, "corrupt_stream-grid-step-nan", header(tet, 36, {0, 0, 0, 0, 0, 0, 0xf8, 0x7f}));
  writeMustFail(fail_dir, "corrupt_stream-grid-step-zero", header(tet, 36, {0, 0, 0, 0, 0, 0, 0, 0}));
  writeMustFail(fail_dir, "corrupt_stream-order-stream-without-keep-order", header(corr_keep, 5, {0x00}));
  writeMustFail(fail_dir, "corrupt_stream-hint-stream-for-paper-reconstruction", header(torus, 7, {0}));
  writeMustFail(fail_dir, "corrupt_stream-stored-size-without-raw-size", headerU32(tet, 48 + 12 * kVertex, 0));
  writeMustFail(fail_dir, "corrupt_stream-raw-size-beyond-zstd-expansion",
                headerU32(tet, 48 + 12 * kVertex, (getU32(tet, 44) << 15) + 1));
  writeMustFail(fail_dir, "trailing_bytes", [&] {
    Bytes s = tet;
    s.push_back(0);
    return s;
  }());
  writeMustFail(fail_dir, "limit_exceeded-vertices", headerU32(tet, 8, (1u << 28) + 1));
  writeMustFail(fail_dir, "limit_exceeded-triangles", headerU32(tet, 12, (1u << 29) + 1));
  writeMustFail(fail_dir, "limit_exceeded-edges", headerU32(tet, 16, (1u << 29) + 1));
  // Raw sizes beyond what the header's counts let a stream hold, found
  // before anything is decompressed (the allocation bound).
  writeMustFail(fail_dir, "corrupt_stream-raw-size-beyond-counts-winding",
                raw(tet, [](RawContainer& c) { c.raw[kWinding].assign(1000, 0); }));
  writeMustFail(fail_dir, "corrupt_stream-raw-size-beyond-counts-vertex",
                raw(tet, [](RawContainer& c) { c.raw[kVertex].assign(121, 0); }));
  writeMustFail(fail_dir, "corrupt_stream-raw-size-beyond-counts-correction-without-corrections",
                raw(tet, [](RawContainer& c) { c.raw[kCorrection] = {0, 0, 1, 0, 0, 0}; }));
  writeMustFail(fail_dir, "limit_exceeded-raw-size-beyond-candidate-limit-hint",
                raw(tet, [](RawContainer& c) { c.raw[kHint].assign(300, 0); }));
  writeMustFail(fail_dir, "limit_exceeded-correction-count-beyond-candidate-limit", headerU32(tet, 20, 2000));
  writeMustFail(fail_dir, "checksum_mismatch-edge-stream", [&] {
    Bytes s = tet;
    s[streamOffset(s, kEdge) + 5] ^= 0x10;  // inside the frame, CRC not fixed
    return s;
  }());
  writeMustFail(fail_dir, "checksum_mismatch-empty-stream-with-crc", headerU32(tet, 52 + 12 * kCorrection, 1));
  writeMustFail(fail_dir, "decompression_failed-not-a-zstd-frame", [&] {
    Bytes stored = storedStream(tet, kEdge);
    stored[0] ^= 0xff;  // magic number
    return withStoredStream(tet, kEdge, stored, getU32(tet, 48 + 12 * kEdge));
  }());
  writeMustFail(fail_dir, "decompression_failed-legacy-frame-magic", [&] {
    Bytes stored = storedStream(tet, kEdge);
    putU32(stored.data(), 0xFD2FB527u);  // zstd v0.7 frame magic
    return withStoredStream(tet, kEdge, stored, getU32(tet, 48 + 12 * kEdge));
  }());
  writeMustFail(fail_dir, "decompression_failed-skippable-frame", [&] {
    Bytes stored = {0x50, 0x2a, 0x4d, 0x18, 4, 0, 0, 0, 1, 2, 3, 4};
    return withStoredStream(tet, kEdge, stored, 1);
  }());
  writeMustFail(fail_dir, "decompression_failed-content-size-differs", [&] {
    Bytes stored = storedStream(tet, kEdge);
    return withStoredStream(tet, kEdge, stored, getU32(tet, 48 + 12 * kEdge) + 1);
  }());
  writeMustFail(fail_dir, "decompression_failed-two-frames", [&] {
    Bytes stored = storedStream(tet, kEdge);
    Bytes twice = stored;
    twice.insert(twice.end(), stored.begin(), stored.end());
    return withStoredStream(tet, kEdge, twice, getU32(tet, 48 + 12 * kEdge));
  }());
  writeMustFail(fail_dir, "decompression_failed-frame-cut-short", [&] {
    Bytes stored = storedStream(tet, kVertex);
    stored.pop_back();
    return withStoredStream(tet, kVertex, stored, getU32(tet, 48 + 12 * kVertex));
  }());
  writeMustFail(fail_dir, "decompression_failed-corrupt-block", [&] {
    // A raw block whose header claims more bytes than the frame has.
    const Bytes raw_edges = unpack(tet).raw[kEdge];
    Bytes frame = {0x28, 0xb5, 0x2f, 0xfd, 0x20, uint8_t(raw_edges.size())};  // single segment, 1-byte FCS
    const uint32_t block = 1u | (0u << 1) | (uint32_t(raw_edges.size() + 5) << 3);  // last, raw, too long
    frame.insert(frame.end(), {uint8_t(block), uint8_t(block >> 8), uint8_t(block >> 16)});
    frame.insert(frame.end(), raw_edges.begin(), raw_edges.end());
    return withStoredStream(tet, kEdge, frame, uint32_t(raw_edges.size()));
  }());

  // Streams (format-spec 13, items 18 to 25, and the hint stream of
  // version 2), forged through raw containers so every CRC and frame is right.
  writeMustFail(fail_dir, "truncated-vertex-varint", raw(tet, [](RawContainer& c) { c.raw[kVertex].back() |= 0x80; }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-count-beyond-stream", headerU32(tet, 8, 1000));
  writeMustFail(fail_dir, "corrupt_stream-vertex-varint-redundant-zero", raw(tet, [](RawContainer& c) {
    // The first coordinate, 0, written as 80 00; the stream loses its last
    // (zero) byte to keep 3 V varints.
    std::vector<uint8_t>& v = c.raw[kVertex];
    v.insert(v.begin(), 0x80);
  }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-varint-overflow", raw(tet, [](RawContainer& c) {
    std::vector<uint8_t>& v = c.raw[kVertex];
    v.erase(v.begin());
    const uint8_t eleven[] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x7f};
    v.insert(v.begin(), eleven, eleven + 10);
  }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-cell-outside-grid", raw(tet, [](RawContainer& c) {
    std::vector<uint8_t>& v = c.raw[kVertex];
    v.erase(v.begin());
    Bytes big = varints({uint64_t(1) << 15});  // zigzag: cell 2^14, grid 0..2^14 - 1
    v.insert(v.begin(), big.begin(), big.end());
  }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-cell-negative", raw(tet, [](RawContainer& c) {
    c.raw[kVertex][0] = 1;  // zigzag 1 = -1
  }));
  writeMustFail(fail_dir, "corrupt_stream-vertex-unread-bytes", raw(tet, [](RawContainer& c) { c.raw[kVertex].push_back(0); }));
  writeMustFail(fail_dir, "corrupt_stream-float-vertex-nan", raw(tet_lossless, [](RawContainer& c) {
    std::vector<uint8_t>& v = c.raw[kVertex];
    v[0] = 0, v[1] = 0, v[2] = 0xc0, v[3] = 0x7f;
  }));
  writeMustFail(fail_dir, "corrupt_stream-float-vertex-stream-size", raw(tet_lossless, [](RawContainer& c) { c.raw[kVertex].resize(47); }));
  writeMustFail(fail_dir, "corrupt_stream-edge-out-of-range", raw(tet, [](RawContainer& c) {
    // K4: vertex 0 lists 1, 2, 3 as gaps 0 0 0; a last gap of 1 names vertex 4.
    check(c.raw[kEdge] == completeGraphEdges(4), "edge-out-of-range: tetrahedron edge stream is not K4");
    c.raw[kEdge][3] = 1;
  }));
  writeMustFail(fail_dir, "corrupt_stream-edge-forward-degree-too-large", raw(tet, [](RawContainer& c) { c.raw[kEdge][0] = 4; }));
  writeMustFail(fail_dir, "corrupt_stream-edge-count-below-stream", headerU32(tet, 16, 5));
  writeMustFail(fail_dir, "corrupt_stream-edge-count-above-stream", headerU32(tet, 16, 7));
  writeMustFail(fail_dir, "corrupt_stream-edge-stream-too-short-for-counts", headerU32(tet, 16, 1000));
  writeMustFail(fail_dir, "corrupt_stream-edge-unread-bytes", raw(tet, [](RawContainer& c) { c.raw[kEdge].push_back(0); }));
  writeMustFail(fail_dir, "limit_exceeded-candidates-complete-graph-30", raw(tet, [](RawContainer& c) {
    // K30: 4060 3-cycles, above the default 4 x 435 + 1024.
    c.raw[kVertex].assign(90, 0);
    c.raw[kEdge] = completeGraphEdges(30);
    putU32(c.fixed + 8, 30);
    putU32(c.fixed + 16, 435);
  }));
  writeMustFail(fail_dir, "corrupt_stream-correction-count-mismatch", headerU32(tet, 20, 1));
  writeMustFail(fail_dir, "corrupt_stream-triangle-count-mismatch", headerU32(tet, 12, 5));
  writeMustFail(fail_dir, "corrupt_stream-correction-stream-without-entries",
                raw(tet, [](RawContainer& c) { c.raw[kCorrection] = {0, 0, 0}; }));
  writeMustFail(fail_dir, "corrupt_stream-correction-removed-not-accepted", raw(tet, [](RawContainer& c) {
    c.raw[kCorrection] = varints({1, 0, 0, 4});  // candidate 4 of 4
    putU32(c.fixed + 20, 1);
  }));
  writeMustFail(fail_dir, "corrupt_stream-correction-removed-and-added", raw(tet, [](RawContainer& c) {
    c.raw[kCorrection] = varints({1, 1, 0, 2, 2});
    putU32(c.fixed + 20, 2);
  }));
  writeMustFail(fail_dir, "corrupt_stream-correction-added-out-of-range", raw(tet, [](RawContainer& c) {
    c.raw[kCorrection] = varints({0, 1, 0, 4});
    putU32(c.fixed + 20, 1);
    putU32(c.fixed + 12, 5);
  }));
  writeMustFail(fail_dir, "corrupt_stream-correction-explicit-face-with-distinct-vertices", raw(tet, [](RawContainer& c) {
    c.raw[kCorrection] = varints({0, 0, 1, 0, 1, 2});
    putU32(c.fixed + 20, 1);
    putU32(c.fixed + 12, 5);
  }));
  writeMustFail(fail_dir, "corrupt_stream-correction-explicit-face-not-smallest-rotation", raw(tet, [](RawContainer& c) {
    c.raw[kCorrection] = varints({0, 0, 1, 1, 0, 1});
    putU32(c.fixed + 20, 1);
    putU32(c.fixed + 12, 5);
  }));
  writeMustFail(fail_dir, "corrupt_stream-correction-explicit-vertex-out-of-range", raw(tet, [](RawContainer& c) {
    c.raw[kCorrection] = varints({0, 0, 1, 0, 0, 4});
    putU32(c.fixed + 20, 1);
    putU32(c.fixed + 12, 5);
  }));
  writeMustFail(fail_dir, "corrupt_stream-correction-explicit-faces-unsorted", raw(tet, [](RawContainer& c) {
    c.raw[kCorrection] = varints({0, 0, 2, 1, 1, 2, 0, 0, 1});
    putU32(c.fixed + 20, 2);
    putU32(c.fixed + 12, 6);
  }));
  // Winding stream (version 2): twisted edges, then flipped components.
  writeMustFail(fail_dir, "corrupt_stream-winding-twisted-edge-out-of-range",
                raw(tet, [](RawContainer& c) { c.raw[kWinding] = varints({1, 6, 0}); }));
  writeMustFail(fail_dir, "corrupt_stream-winding-flipped-component-out-of-range",
                raw(tet, [](RawContainer& c) { c.raw[kWinding] = varints({0, 1, 4}); }));
  writeMustFail(fail_dir, "corrupt_stream-winding-stream-without-entries",
                raw(tet, [](RawContainer& c) { c.raw[kWinding] = varints({0, 0}); }));
  writeMustFail(fail_dir, "corrupt_stream-winding-unread-bytes",
                raw(tet, [](RawContainer& c) { c.raw[kWinding] = varints({0, 1, 0, 0}); }));
  writeMustFail(fail_dir, "corrupt_stream-winding-twisted-edge-not-manifold",
                raw(encodeOrDie(triangle(), plain), [](RawContainer& c) { c.raw[kWinding] = varints({1, 0, 0}); }));
  writeMustFail(fail_dir, "corrupt_stream-winding-flipped-component-does-not-exist",
                raw(tet, [](RawContainer& c) { c.raw[kWinding] = varints({0, 1, 1}); }));
  writeMustFail(fail_dir, "corrupt_stream-winding-edge-contradicts", raw(mobius, [](RawContainer& c) {
    // A Moebius strip has no consistent orientation: without its twisted
    // edge the joins around the strip contradict.
    std::vector<uint8_t>& w = c.raw[kWinding];
    check(w.size() >= 2 && w[0] == 1, "mobius winding stream: expected one twisted edge");
    w.erase(w.begin() + 1);
    w[0] = 0;
    if (w == Bytes{0, 0}) w.clear();
  }));
  writeMustFail(fail_dir, "corrupt_stream-order-vertex-order-not-a-permutation", raw(corr_keep, [](RawContainer& c) {
    std::vector<uint8_t>& o = c.raw[kOrder];
    o[1] = o[0];  // the first two vertex_order values (single-byte varints for 13 vertices)
  }));
  writeMustFail(fail_dir, "corrupt_stream-order-face-order-not-a-permutation", raw(corr_keep, [](RawContainer& c) {
    std::vector<uint8_t>& o = c.raw[kOrder];
    check(o.size() == 13 + 10, "order stream of corrections-keep-order is not 23 single-byte varints");
    o[14] = o[13];  // the first two face codes
  }));
  writeMustFail(fail_dir, "corrupt_stream-order-face-code-out-of-range", raw(corr_keep, [](RawContainer& c) {
    c.raw[kOrder][13] = 30;  // 3 T = 30
  }));
  writeMustFail(fail_dir, "corrupt_stream-order-stream-missing", raw(corr_keep, [](RawContainer& c) { c.raw[kOrder].clear(); }));
  writeMustFail(fail_dir, "corrupt_stream-hint-stream-without-hints", raw(tet, [](RawContainer& c) { c.raw[kHint] = {0, 0}; }));
  writeMustFail(fail_dir, "corrupt_stream-hint-decisions-left-unused", raw(torus, [](RawContainer& c) {
    // One decision more in the same bytes (the reconstruction asks for as many as before).
    std::vector<uint8_t>& h = c.raw[kHint];
    check(h.size() >= 3 && h[0] == 0 && h[1] % 8 != 0, "torus hint stream: unexpected layout");
    h[1] += 1;
  }));
  writeMustFail(fail_dir, "corrupt_stream-hint-decisions-run-short", raw(torus, [](RawContainer& c) {
    std::vector<uint8_t>& h = c.raw[kHint];
    uint8_t n = h[1];
    h[1] = uint8_t(n - 1);
    h.back() &= uint8_t((1u << ((n - 1) % 8)) - 1);  // clear the dropped bit (now padding)
    if ((n - 1) % 8 == 0) h.pop_back();
  }));
  writeMustFail(fail_dir, "reserved_bits_set-hint-decision-padding", raw(torus, [](RawContainer& c) {
    c.raw[kHint].back() |= 0x80;
  }));
  writeMustFail(fail_dir, "corrupt_stream-hint-bytes-for-decisions", raw(torus, [](RawContainer& c) { c.raw[kHint].push_back(0); }));
  writeMustFail(fail_dir, "corrupt_stream-hint-listed-edge-out-of-range", raw(strip, [](RawContainer& c) {
    // Replace the hints by one listed edge id E (out of range) and no decision.
    uint32_t e = uint32_t(c.fixed[16]) | uint32_t(c.fixed[17]) << 8;
    c.raw[kHint] = varints({1, e, 1, 0});
  }));
  writeMustFail(fail_dir, "corrupt_stream-hint-edge-face-count-too-large", raw(strip, [](RawContainer& c) {
    c.raw[kHint] = varints({1, 0, uint64_t(UINT32_MAX) - 1, 0});
  }));

  if (failures) {
    std::fprintf(stderr, "make_golden: %d failure(s)\n", failures);
    return 1;
  }
  return 0;
}
