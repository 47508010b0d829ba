// wfc_alloc_probe: small hostile streams that ask the decoder for as much
// memory (or time) as the format lets them, to measure the allocation bound
// (tests/fuzz/README.md, "Allocation bound"):
//   wfc_alloc_probe write DIR SCALE   write the probe streams (SCALE 0..6, sizes double per step)
//   wfc_alloc_probe decode FILE...    decode each with default DecodeLimits; print the
//                                     result, the counts and the seconds
// Measure peak memory with:  /usr/bin/time -v wfc_alloc_probe decode FILE  (Maximum resident set size)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "byte_io.h"
#include "crc32.h"
#include "raw_container.h"
#include "wfc/default_mesh.h"
#include "wfc/wfc.h"

namespace fs = std::filesystem;
using Bytes = std::vector<uint8_t>;

namespace {

void putU32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = uint8_t(v >> (8 * i));
}
void appendU32(Bytes& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

// One zstd frame of n copies of `byte`, made of RLE blocks (4 bytes per
// 128 KiB): the densest expansion zstd has, near format-spec 3.3's 2^15.
Bytes rleFrame(uint64_t n, uint8_t byte) {
  Bytes f = {0x28, 0xb5, 0x2f, 0xfd, 0xe0};  // magic; FHD: 8-byte content size, single segment
  for (int i = 0; i < 8; ++i) f.push_back(uint8_t(n >> (8 * i)));
  do {
    const uint64_t block = std::min<uint64_t>(n, 128 * 1024);
    n -= block;
    const uint32_t header = (n == 0 ? 1u : 0u) | (1u << 1) | uint32_t(block << 3);  // last?, RLE, size
    f.insert(f.end(), {uint8_t(header), uint8_t(header >> 8), uint8_t(header >> 16), byte});
  } while (n > 0);
  return f;
}

// A version 2 container from the fixed header fields and stored streams.
Bytes container(const uint8_t fixed[44], const std::vector<Bytes>& stored, const std::vector<uint64_t>& raw_sizes) {
  Bytes out(fixed, fixed + 44);
  out[0] = 'W', out[1] = 'F', out[2] = 'C', out[3] = 0x1A, out[4] = 2;
  for (int s = 0; s < 6; ++s) {
    appendU32(out, uint32_t(stored[s].size()));
    appendU32(out, uint32_t(raw_sizes[s]));
    appendU32(out, wfc::crc32(stored[s].data(), stored[s].size()));
  }
  appendU32(out, wfc::crc32(out.data(), out.size()));
  for (const Bytes& s : stored) out.insert(out.end(), s.begin(), s.end());
  return out;
}

void header(uint8_t fixed[44], uint32_t v, uint32_t t, uint32_t e) {
  std::memset(fixed, 0, 44);
  fixed[6] = 14;  // quantization bits
  fixed[7] = 1;   // propagate
  putU32(fixed + 8, v);
  putU32(fixed + 12, t);
  putU32(fixed + 16, e);
  const double step = 1.0 / 16383;
  std::memcpy(fixed + 36, &step, 8);
}

void write(const fs::path& path, const Bytes& b) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
  std::printf("%-40s %10zu bytes\n", path.filename().c_str(), b.size());
}

Bytes packed(const wfc_test::RawContainer& c) {
  Bytes s;
  wfc_test::packStream(c, s);
  return s;
}

int writeProbes(const fs::path& dir, int scale) {
  fs::create_directories(dir);
  const uint32_t k = 1u << scale;
  uint8_t fixed[44];

  // 1. zstd bomb: a tetrahedron-sized header whose winding, correction and
  //    hint streams are RLE frames of zeros (k x 64 MiB each, at most 1 GiB).
  {
    header(fixed, 4, 4, 6);
    const uint64_t n = std::min<uint64_t>(uint64_t(k) << 26, uint64_t(1) << 30);
    std::vector<Bytes> stored(6);
    std::vector<uint64_t> raw(6, 0);
    stored[0] = rleFrame(12, 0), raw[0] = 12;
    Bytes edges;
    wfc::ByteWriter w(edges);
    for (uint32_t a = 0; a < 4; ++a) {
      w.varint(3 - a);
      for (uint32_t b = a + 1; b < 4; ++b) w.varint(0);
    }
    wfc_test::RawContainer tmp;
    for (int s : {2, 3, 5}) stored[s] = rleFrame(n, 0), raw[s] = n;
    // The edge stream as a plain frame: compress it through a raw container.
    std::memcpy(tmp.fixed, fixed, 44);
    tmp.fixed[4] = 2;
    tmp.raw[1] = edges;
    Bytes t = packed(tmp);
    stored[1].assign(t.begin() + 120, t.end());
    raw[1] = edges.size();
    write(dir / "zstd-bomb.wfc", container(fixed, stored, raw));
  }

  // 2. Point cloud: V = k x 2^20 vertices at cell 0, no edge, no face. Valid.
  {
    const uint32_t v = k << 20;
    header(fixed, v, 0, 0);
    std::vector<Bytes> stored(6);
    std::vector<uint64_t> raw(6, 0);
    stored[0] = rleFrame(3ull * v, 0), raw[0] = 3ull * v;
    stored[1] = rleFrame(v, 0), raw[1] = v;
    write(dir / "point-cloud.wfc", container(fixed, stored, raw));
  }

  // 3. Edges and no face: the complete bipartite graph between the even and
  //    the odd vertices, n = 256 k of each (E = n^2): no 3-cycle, and the
  //    interleaved ids make 3-cycle listing do its O(E sqrt E) worst. Valid.
  {
    const uint32_t n = 256 * k;
    wfc_test::RawContainer c;
    header(c.fixed, 2 * n, 0, n * n);
    c.fixed[4] = 2;
    c.raw[0].assign(6ull * n, 0);
    wfc::ByteWriter w(c.raw[1]);
    for (uint32_t a = 0; a < 2 * n; ++a) {
      // Neighbours of a: the vertices of the other parity above a.
      const uint32_t first = a + 1;
      const uint32_t degree = (2 * n - first + 1) / 2;
      w.varint(degree);
      for (uint32_t j = 0; j < degree; ++j) w.varint(j == 0 ? 0 : 1);
    }
    write(dir / "bipartite-edges.wfc", packed(c));
  }

  // 4. Candidates: 4096 k disjoint copies of K13 (78 edges, 286 3-cycles
  //    each: 3.67 per edge, under the default limit of 4 per edge + 1024).
  //    The reconstruction runs; the stream then fails (no face declared).
  {
    const uint32_t copies = 4096 * k, v = 13 * copies, e = 78 * copies;
    wfc_test::RawContainer c;
    header(c.fixed, v, 0, e);
    c.fixed[4] = 2;
    c.raw[0].assign(3ull * v, 0);
    wfc::ByteWriter w(c.raw[1]);
    for (uint32_t i = 0; i < copies; ++i)
      for (uint32_t a = 0; a < 13; ++a) {
        w.varint(12 - a);
        for (uint32_t b = a + 1; b < 13; ++b) w.varint(0);
      }
    write(dir / "candidates.wfc", packed(c));
  }
  // 5. Time: k copies of K64 (the widest link the propagation's vertex rule
  //    looks at), each followed by a path of 8 400 edges that lifts the
  //    default candidate limit above its 41 664 3-cycles. The vertex rule
  //    re-runs over a vertex's 1 953 candidates whenever one of them
  //    changes: quadratic work per vertex.
  {
    const uint32_t copies = k, clique = 64, path = 8400;
    const uint32_t v = copies * (clique + path), e = copies * (clique * (clique - 1) / 2 + path);
    wfc_test::RawContainer c;
    header(c.fixed, v, 0, e);
    c.fixed[4] = 2;
    c.raw[0].assign(3ull * v, 0);
    wfc::ByteWriter w(c.raw[1]);
    for (uint32_t i = 0; i < copies; ++i) {
      for (uint32_t a = 0; a < clique; ++a) {
        // The last clique vertex also starts the path.
        const uint32_t degree = clique - 1 - a + (a == clique - 1 ? 1 : 0);
        w.varint(degree);
        for (uint32_t b = 0; b < degree; ++b) w.varint(0);
      }
      for (uint32_t j = 0; j < path; ++j) {
        const bool last = j == path - 1;
        w.varint(last ? 0 : 1);  // the path's last vertex ends it
        if (!last) w.varint(0);
      }
    }
    write(dir / "dense-links.wfc", packed(c));
  }

  // 6. For comparison, a real mesh: the trefoil knot tube with 36 k x 1024
  //    vertices and twice as many triangles.
  {
    wfc::Mesh mesh = wfc::defaultMesh(int(576 * k), 64);
    Bytes s;
    wfc::encode(mesh, wfc::EncodeOptions{}, s);
    write(dir / "real-mesh.wfc", s);
  }
  return 0;
}

int decodeFiles(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    wfc::StreamInfo info;
    wfc::readInfo(bytes.data(), bytes.size(), info);
    uint64_t raw = 0;
    for (uint64_t r : info.raw_bytes) raw += r;
    auto start = std::chrono::steady_clock::now();
    wfc::Mesh mesh;
    wfc::Status st = wfc::decode(bytes.data(), bytes.size(), wfc::DecodeLimits{}, mesh);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s: %zu bytes, V %llu T %llu E %llu, raw %llu: %s%s%s in %.3f s\n", argv[i], bytes.size(),
                (unsigned long long)info.vertex_count, (unsigned long long)info.triangle_count,
                (unsigned long long)info.edge_count, (unsigned long long)raw, wfc::errorName(st.code),
                st.ok() ? "" : ": ", st.message.c_str(), seconds);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "write") == 0) return writeProbes(argv[2], std::atoi(argv[3]));
  if (argc >= 3 && std::strcmp(argv[1], "decode") == 0) return decodeFiles(argc, argv);
  std::fprintf(stderr, "usage: wfc_alloc_probe write DIR SCALE | decode FILE...\n");
  return 2;
}
