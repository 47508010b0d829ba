// The decoder's working memory against the bound format-spec 13 promises:
// B = (96 + A) x V + 72 x E + 40 x T + 2^20 from the header's counts, and
// 40 bytes more per 3-cycle, so B + 40 x C in all; a max_memory_bytes below
// that fails with limit_exceeded before the memory is taken. This program
// replaces the global operator new and delete (every form) to count the
// bytes in use and their peak, and decodes streams that make the
// reconstruction work hard, generated here with the library's own encoder.
// Its own program: the replaced operators count everything the process
// allocates, gtest included, so each measurement is the peak above the heap
// in use just before the call (the input stream is already allocated then).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "test_meshes.h"
#include "wfc/wfc.h"

namespace {

// Bytes the program's operator new has handed out and not taken back, and
// the most of them since the last HeapPeak began. Relaxed atomics: the
// decoder is single-threaded, gtest's threads (if any) only add noise.
std::atomic<size_t> g_heap_in_use{0};
std::atomic<size_t> g_heap_peak{0};

// Each block carries its requested size just before the pointer handed out,
// in a header of max(alignment, 16) bytes, so the pointer keeps the
// alignment asked for and every delete (sized or not) finds the size.
constexpr size_t kMinHeader = alignof(std::max_align_t);

void* countedAllocate(size_t size, size_t alignment) noexcept {
  const size_t header = std::max(alignment, kMinHeader);
  if (size > SIZE_MAX - 2 * header) return nullptr;
  void* base = header == kMinHeader ? std::malloc(header + size)
                                    : std::aligned_alloc(header, (header + size + header - 1) / header * header);
  if (!base) return nullptr;
  unsigned char* p = static_cast<unsigned char*>(base) + header;
  std::memcpy(p - sizeof(size_t), &size, sizeof(size_t));
  const size_t now = g_heap_in_use.fetch_add(size, std::memory_order_relaxed) + size;
  size_t peak = g_heap_peak.load(std::memory_order_relaxed);
  while (now > peak && !g_heap_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
  return p;
}

void countedRelease(void* pointer, size_t alignment) noexcept {
  if (!pointer) return;
  const size_t header = std::max(alignment, kMinHeader);
  unsigned char* p = static_cast<unsigned char*>(pointer);
  size_t size;
  std::memcpy(&size, p - sizeof(size_t), sizeof(size_t));
  g_heap_in_use.fetch_sub(size, std::memory_order_relaxed);
  std::free(p - header);
}

void* countedNew(size_t size, size_t alignment) {
  void* p = countedAllocate(size, alignment);
  if (!p) throw std::bad_alloc();
  return p;
}

}  // namespace

void* operator new(size_t size) { return countedNew(size, kMinHeader); }
void* operator new[](size_t size) { return countedNew(size, kMinHeader); }
void* operator new(size_t size, const std::nothrow_t&) noexcept { return countedAllocate(size, kMinHeader); }
void* operator new[](size_t size, const std::nothrow_t&) noexcept { return countedAllocate(size, kMinHeader); }
void* operator new(size_t size, std::align_val_t a) { return countedNew(size, size_t(a)); }
void* operator new[](size_t size, std::align_val_t a) { return countedNew(size, size_t(a)); }
void* operator new(size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return countedAllocate(size, size_t(a));
}
void* operator new[](size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return countedAllocate(size, size_t(a));
}
void operator delete(void* p) noexcept { countedRelease(p, kMinHeader); }
void operator delete[](void* p) noexcept { countedRelease(p, kMinHeader); }
void operator delete(void* p, const std::nothrow_t&) noexcept { countedRelease(p, kMinHeader); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { countedRelease(p, kMinHeader); }
void operator delete(void* p, size_t) noexcept { countedRelease(p, kMinHeader); }
void operator delete[](void* p, size_t) noexcept { countedRelease(p, kMinHeader); }
void operator delete(void* p, std::align_val_t a) noexcept { countedRelease(p, size_t(a)); }
void operator delete[](void* p, std::align_val_t a) noexcept { countedRelease(p, size_t(a)); }
void operator delete(void* p, std::align_val_t a, const std::nothrow_t&) noexcept { countedRelease(p, size_t(a)); }
void operator delete[](void* p, std::align_val_t a, const std::nothrow_t&) noexcept { countedRelease(p, size_t(a)); }
void operator delete(void* p, size_t, std::align_val_t a) noexcept { countedRelease(p, size_t(a)); }
void operator delete[](void* p, size_t, std::align_val_t a) noexcept { countedRelease(p, size_t(a)); }

namespace {

// The peak heap above what was in use when it began. One at a time.
class HeapPeak {
 public:
  HeapPeak() : base_(g_heap_in_use.load()) { g_heap_peak.store(base_); }
  size_t bytes() const { return g_heap_peak.load() - base_; }

 private:
  size_t base_;
};

// B of format-spec 13, from the stream's header: A is 16 bytes per
// component of each attribute, 32 more for an octahedral one.
uint64_t memoryBoundBeforeListing(const wfc::StreamInfo& info) {
  uint64_t per_vertex = 96;
  for (const wfc::StreamInfo::Attribute& a : info.attributes)
    per_vertex += 16 * uint64_t(a.components) + (std::strcmp(a.coding, "octahedral") == 0 ? 32 : 0);
  return per_vertex * info.vertex_count + 72 * info.edge_count + 40 * info.triangle_count + (uint64_t(1) << 20);
}
constexpr uint64_t kBytesPerCycle = 40;  // format-spec 13

struct Measured {
  size_t peak = 0;
  wfc::Status status;
  size_t triangles = 0;
  bool empty = false;  // no position, triangle or attribute
};

Measured measuredDecode(const std::vector<uint8_t>& stream, const wfc::DecodeLimits& limits) {
  Measured m;
  wfc::Mesh decoded;
  {
    HeapPeak peak;
    m.status = wfc::decode(stream.data(), stream.size(), limits, decoded);
    m.peak = peak.bytes();
  }
  m.triangles = decoded.triangleCount();
  m.empty = decoded.positions.empty() && decoded.triangles.empty() && decoded.attributes.empty();
  return m;
}

// The stream with its header's triangle_count (format-spec 3.1: the second
// varint, after vertex_count at byte 8) replaced, and reconstruction 1
// (propagation) when propagate is set; the CRC-32 of 2.3 recomputed so that
// the header passes 3.4's checks. The count is only compared with the
// decoded faces after the reconstruction (7.1), so until then the decoder
// works from the smaller B the header makes it compute.
uint32_t crc32Of(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (c & 1 ? 0xEDB88320u : 0);
  }
  return c ^ 0xFFFFFFFFu;
}

size_t varintEnd(const std::vector<uint8_t>& s, size_t p) {
  while (s[p] & 0x80) ++p;
  return p + 1;
}

std::vector<uint8_t> withDeclaredTriangles(const std::vector<uint8_t>& stream, uint32_t triangles, bool propagate) {
  const size_t t_begin = varintEnd(stream, 8), t_end = varintEnd(stream, t_begin);
  std::vector<uint8_t> out(stream.begin(), stream.begin() + long(t_begin));
  for (uint32_t v = triangles;; v >>= 7) {
    out.push_back(uint8_t((v & 0x7F) | (v >= 0x80 ? 0x80 : 0)));
    if (v < 0x80) break;
  }
  out.insert(out.end(), stream.begin() + long(t_end), stream.end() - 4);
  if (propagate) out[7] = uint8_t(wfc::Reconstruction::kPropagate);
  const uint32_t crc = crc32Of(out.data(), out.size());
  for (int k = 0; k < 4; ++k) out.push_back(uint8_t(crc >> (8 * k)));
  return out;
}

// Format-spec 13's phase-2 term for a stream that lists no edge (every need
// 2, 6.4), counted here from the mesh's edge graph: P candidates on no edge
// with at most 2 candidates (left to phase 2, 6.4.1), H_E and H_V their
// edges and vertices, S the edges with a candidate at a vertex of H_V, D the
// sum over H_V of deg - 1 where deg <= 64, C the 3-cycles.
uint64_t phase2BytesWithoutListedEdges(const wfc::Mesh& mesh) {
  const uint32_t n = uint32_t(mesh.vertexCount());
  std::vector<std::vector<uint32_t>> adjacent(n);
  for (size_t f = 0; f < mesh.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = mesh.triangles[3 * f + k], b = mesh.triangles[3 * f + (k + 1) % 3];
      if (a == b) continue;
      adjacent[a].push_back(b);
      adjacent[b].push_back(a);
    }
  for (auto& list : adjacent) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  auto key = [](uint32_t a, uint32_t b) { return a < b ? uint64_t(a) << 32 | b : uint64_t(b) << 32 | a; };
  std::vector<std::array<uint32_t, 3>> cycles;
  std::vector<uint64_t> edge_keys;
  for (uint32_t a = 0; a < n; ++a)
    for (uint32_t b : adjacent[a]) {
      if (b <= a) continue;
      edge_keys.push_back(key(a, b));
      for (uint32_t c : adjacent[b])
        if (c > b && std::binary_search(adjacent[a].begin(), adjacent[a].end(), c)) cycles.push_back({a, b, c});
    }
  std::sort(edge_keys.begin(), edge_keys.end());
  auto edgeId = [&](uint32_t a, uint32_t b) {
    return size_t(std::lower_bound(edge_keys.begin(), edge_keys.end(), key(a, b)) - edge_keys.begin());
  };
  std::vector<uint32_t> share(edge_keys.size(), 0);
  for (const auto& t : cycles)
    for (int k = 0; k < 3; ++k) ++share[edgeId(t[k], t[(k + 1) % 3])];
  std::vector<uint8_t> queue_edge(edge_keys.size(), 0), queue_vertex(n, 0);
  uint64_t pending = 0, queue_edges = 0, queue_vertices = 0, notes = 0;
  for (const auto& t : cycles) {
    bool easy = false;
    for (int k = 0; k < 3; ++k) easy = easy || share[edgeId(t[k], t[(k + 1) % 3])] <= 2;
    if (easy) continue;
    ++pending;
    for (int k = 0; k < 3; ++k) {
      uint8_t& e = queue_edge[edgeId(t[k], t[(k + 1) % 3])];
      queue_edges += !e;
      e = 1;
      if (!queue_vertex[t[k]]) {
        queue_vertex[t[k]] = 1;
        ++queue_vertices;
        if (adjacent[t[k]].size() <= 64) notes += adjacent[t[k]].size() - 1;
      }
    }
  }
  if (pending == 0) return 0;
  uint64_t slots = 0;
  for (size_t e = 0; e < edge_keys.size(); ++e)
    slots += share[e] > 0 && (queue_vertex[edge_keys[e] >> 32] || queue_vertex[uint32_t(edge_keys[e])]);
  return 45 * pending + 25 * queue_edges + 26 * queue_vertices + 20 * slots + 12 * notes +
         8 * ((cycles.size() + 63) / 64) + 4;
}

bool refusedForMemory(const wfc::Status& st) {
  return st.code == wfc::Error::kLimitExceeded && st.message.find("max_memory_bytes") != std::string::npos;
}

// Decodes stream (of a mesh of `triangles` faces, with `cycles` 3-cycles)
// and checks the decoder's peak heap against format-spec 13's bound
// B + 40 C + phase 2; then that this is exactly the least max_memory_bytes
// that admits the stream, and that a limit below it, at phase 2 (bound - 1),
// at the listing (B + 40 C - 1) or at the header (B - 1), fails with
// limit_exceeded, an empty mesh and a peak below the limit given.
// expected_phase2: the test's own count of the phase-2 term (UINT64_MAX:
// unknown, the stream lists edges); it is otherwise read from the decoder's
// refusal at max_memory_bytes = B + 40 C. A stream whose header was forged
// (hostile) may fail after the check: only a refusal for memory counts then.
void expectStreamWithinSpecMemoryBound(const std::string& name, const std::vector<uint8_t>& stream,
                                       uint64_t cycles, size_t triangles, bool hostile,
                                       uint64_t expected_phase2 = UINT64_MAX) {
  SCOPED_TRACE(name);
  wfc::StreamInfo info;
  ASSERT_TRUE(wfc::readInfo(stream.data(), stream.size(), info).ok());
  const uint64_t before_listing = memoryBoundBeforeListing(info);
  const uint64_t listed = before_listing + kBytesPerCycle * cycles;
  wfc::DecodeLimits limits;
  limits.max_memory_bytes = listed;
  const Measured at_listed = measuredDecode(stream, limits);
  uint64_t phase2 = 0;
  const std::string kTakes = "phase 2's state takes ";
  if (refusedForMemory(at_listed.status)) {
    const size_t at = at_listed.status.message.find(kTakes);
    ASSERT_NE(at, std::string::npos) << at_listed.status.message;
    phase2 = std::stoull(at_listed.status.message.substr(at + kTakes.size()));
    ASSERT_GT(phase2, 0u);
  }
  if (expected_phase2 != UINT64_MAX) {
    EXPECT_EQ(phase2, expected_phase2) << "phase 2's bytes against format-spec 13";
  }
  const uint64_t bound = listed + phase2;

  const Measured full = measuredDecode(stream, wfc::DecodeLimits{});
  if (hostile) {
    EXPECT_FALSE(refusedForMemory(full.status)) << full.status.message;
  } else {
    ASSERT_TRUE(full.status.ok()) << full.status.message;
    EXPECT_EQ(full.triangles, triangles);
  }
  std::printf("[ memory   ] %-30s %s, V %llu E %llu T %llu C %llu: %s, peak %zu bytes, B + 40 C = %llu (%.3f), "
              "+ phase 2 = %llu (%.3f)\n",
              name.c_str(), info.reconstruction == wfc::Reconstruction::kPaper ? "paper" : "propagate",
              (unsigned long long)info.vertex_count, (unsigned long long)info.edge_count,
              (unsigned long long)info.triangle_count, (unsigned long long)cycles, wfc::errorName(full.status.code),
              full.peak, (unsigned long long)listed, double(full.peak) / double(listed), (unsigned long long)bound,
              double(full.peak) / double(bound));
  EXPECT_LE(full.peak, bound) << "decoder's peak heap above format-spec 13's B + 40 C + phase 2";

  limits.max_memory_bytes = bound;
  const Measured at_bound = measuredDecode(stream, limits);
  if (hostile) {
    EXPECT_FALSE(refusedForMemory(at_bound.status)) << at_bound.status.message;
  } else {
    EXPECT_TRUE(at_bound.status.ok()) << "max_memory_bytes = B + 40 C + phase 2: " << at_bound.status.message;
  }
  EXPECT_LE(at_bound.peak, bound);

  std::vector<uint64_t> below = {bound - 1, before_listing - 1};
  if (phase2 > 0) below.insert(below.begin() + 1, listed - 1);
  for (const uint64_t limit : below) {
    limits.max_memory_bytes = limit;
    const Measured refused = measuredDecode(stream, limits);
    EXPECT_EQ(refused.status.code, wfc::Error::kLimitExceeded)
        << "max_memory_bytes = " << limit << ": " << refused.status.message;
    EXPECT_NE(refused.status.message.find("max_memory_bytes"), std::string::npos) << refused.status.message;
    EXPECT_TRUE(refused.empty) << "max_memory_bytes = " << limit << ": output mesh not left empty";
    EXPECT_LT(refused.peak, limit) << "max_memory_bytes = " << limit << ": refused after taking the memory";
    std::printf("[ memory   ] %-30s max_memory_bytes %llu: %s, peak %zu bytes\n", name.c_str(),
                (unsigned long long)limit, wfc::errorName(refused.status.code), refused.peak);
  }
}

// Encodes mesh and checks its stream with expectStreamWithinSpecMemoryBound.
void expectDecodeWithinSpecMemoryBound(const char* name, const wfc::Mesh& mesh,
                                       const wfc::EncodeOptions& options = wfc::EncodeOptions{}) {
  std::vector<uint8_t> stream;
  wfc::EncodeReport report;
  wfc::Status st = wfc::encode(mesh, options, stream, &report);
  ASSERT_TRUE(st.ok()) << st.message;
  const bool counted = report.listed_edges == 0 && report.reconstruction == wfc::Reconstruction::kPropagate;
  expectStreamWithinSpecMemoryBound(name, stream, report.candidate_triangles, mesh.triangleCount(), false,
                                    counted ? phase2BytesWithoutListedEdges(mesh) : UINT64_MAX);
}

// The same of mesh's stream with its header forged (withDeclaredTriangles)
// to declare no triangle and the propagation: the smallest B the stream's
// edges allow, and every candidate of a graph of cliques in phase 2. Before
// the phase-2 check (format-spec 13) the peak passed B + 40 C by up to 34%
// (K14 cliques, C = 1M), so that max_memory_bytes = B + 40 C let it through.
void expectForgedStreamWithinSpecMemoryBound(const char* name, const wfc::Mesh& mesh) {
  std::vector<uint8_t> stream;
  wfc::EncodeReport report;
  wfc::Status st = wfc::encode(mesh, wfc::EncodeOptions{}, stream, &report);
  ASSERT_TRUE(st.ok()) << st.message;
  const bool counted = report.listed_edges == 0;  // the paper's streams list none
  expectStreamWithinSpecMemoryBound(std::string(name) + " T = 0", withDeclaredTriangles(stream, 0, true),
                                    report.candidate_triangles, 0, true,
                                    counted ? phase2BytesWithoutListedEdges(mesh) : UINT64_MAX);
}

// cube_40k.obj of the corpus for n = 20 (9,261 vertices, 96,000 faces): an
// n x n x n grid of unit cubes, each cut into the 6 tetrahedra around its
// diagonal from (0,0,0) to (1,1,1), and each cube giving the 6 quads below
// (two faces of the tetrahedra each, split along the quad's first corner).
// Edges lie on up to 7 faces, 10,360 3-cycles are not faces and 8,000 faces
// come twice: phase 1 of the propagation (6.4.1) settles almost nothing
// (at 30^3, 418 of 329,340 candidates), the rest goes to phase 2, whose
// state is the decode's peak.
wfc::Mesh tetrahedralCubeGrid(int n) {
  wfc::Mesh m;
  const uint32_t side = uint32_t(n) + 1;
  for (uint32_t z = 0; z < side; ++z)
    for (uint32_t x = 0; x < side; ++x)
      for (uint32_t y = 0; y < side; ++y) m.positions.insert(m.positions.end(), {float(x), float(y), float(z)});
  auto id = [&](uint32_t x, uint32_t y, uint32_t z) { return (z * side + x) * side + y; };
  // Corner offsets (x, y, z) of each quad, in cube_40k.obj's order.
  static const uint8_t kQuads[6][4][3] = {
      {{0, 0, 0}, {0, 1, 0}, {1, 1, 1}, {0, 1, 1}}, {{0, 0, 0}, {1, 1, 1}, {0, 0, 1}, {0, 1, 1}},
      {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 1, 1}}, {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {1, 1, 1}},
      {{0, 0, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 1}}, {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {1, 1, 1}}};
  for (const auto& quad : kQuads)
    for (uint32_t z = 0; z < uint32_t(n); ++z)
      for (uint32_t x = 0; x < uint32_t(n); ++x)
        for (uint32_t y = 0; y < uint32_t(n); ++y) {
          uint32_t q[4];
          for (int k = 0; k < 4; ++k) q[k] = id(x + quad[k][0], y + quad[k][1], z + quad[k][2]);
          m.triangles.insert(m.triangles.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
        }
  return m;
}

// An n x n x n grid of cubes with every square of the grid, inner ones
// included, split into two triangles along its diagonal from its lowest
// corner: a hexahedral volume whose inner edges each lie on 4 faces.
wfc::Mesh hexahedralGridFaces(int n) {
  wfc::Mesh m;
  const uint32_t side = uint32_t(n) + 1;
  auto id = [&](uint32_t x, uint32_t y, uint32_t z) { return (x * side + y) * side + z; };
  for (uint32_t x = 0; x < side; ++x)
    for (uint32_t y = 0; y < side; ++y)
      for (uint32_t z = 0; z < side; ++z) m.positions.insert(m.positions.end(), {float(x), float(y), float(z)});
  for (uint32_t x = 0; x < side; ++x)
    for (uint32_t y = 0; y < side; ++y)
      for (uint32_t z = 0; z < side; ++z)
        for (int normal = 0; normal < 3; ++normal) {
          // The square spanned from (x, y, z) by the two axes other than normal.
          uint32_t u[3] = {0, 0, 0}, v[3] = {0, 0, 0};
          u[(normal + 1) % 3] = 1;
          v[(normal + 2) % 3] = 1;
          if (x + u[0] + v[0] >= side || y + u[1] + v[1] >= side || z + u[2] + v[2] >= side) continue;
          const uint32_t a = id(x, y, z), b = id(x + u[0], y + u[1], z + u[2]);
          const uint32_t c = id(x + u[0] + v[0], y + u[1] + v[1], z + u[2] + v[2]), d = id(x + v[0], y + v[1], z + v[2]);
          m.triangles.insert(m.triangles.end(), {a, b, c, a, c, d});
        }
  return m;
}

// count disjoint copies of the complete graph K_k, each with the faces of
// the fan around its first vertex only: C(k, 3) 3-cycles on C(k - 1, 2)
// faces, every edge off the fan's centre on k - 2 candidates, all pending
// in phase 2. (k = 8: 2.7 3-cycles per face; from k = 10 on the link rule
// passes the work limit and the encoder falls back to the paper's stages.)
wfc::Mesh fanCliques(int count, int k) {
  wfc::Mesh m;
  for (int c = 0; c < count; ++c) {
    const uint32_t base = uint32_t(m.vertexCount());
    for (int i = 0; i < k; ++i)
      m.positions.insert(m.positions.end(), {float(3 * c + i % 2), float(i * i % 7), float(i % 3 + c % 5)});
    for (uint32_t i = 1; i < uint32_t(k); ++i)
      for (uint32_t j = i + 1; j < uint32_t(k); ++j) m.triangles.insert(m.triangles.end(), {base, base + i, base + j});
  }
  return m;
}

// A closed surface with per-vertex normals and texture coordinates, so that
// the attributes' share of B (A of format-spec 13) is measured too.
wfc::Mesh withNormalsAndTexCoords(wfc::Mesh m) {
  wfc::VertexAttribute normal{"normal", wfc::AttributeKind::kNormal, wfc::AttributeType::kFloat32, 3, {}};
  wfc::VertexAttribute uv{"texcoord", wfc::AttributeKind::kTexCoord, wfc::AttributeType::kFloat32, 2, {}};
  std::vector<float> n(m.positions), t;
  for (size_t i = 0; i < m.vertexCount(); ++i) {
    const float* p = &m.positions[3 * i];
    t.push_back(0.5f + std::atan2(p[1], p[0]) / 6.2831853f);
    t.push_back(0.5f + std::asin(std::max(-1.0f, std::min(1.0f, p[2]))) / 3.1415927f);
  }
  normal.data.resize(n.size() * sizeof(float));
  std::memcpy(normal.data.data(), n.data(), normal.data.size());
  uv.data.resize(t.size() * sizeof(float));
  std::memcpy(uv.data.data(), t.data(), uv.data.size());
  m.attributes = {normal, uv};
  return m;
}

// The counter itself: if it counted nothing, every bound below would hold.
TEST(HeapCounter, countsEveryFormOfNewAndGivesItBack) {
  struct alignas(256) OverAligned {
    unsigned char bytes[1000];
  };
  const size_t in_use = g_heap_in_use.load();
  HeapPeak peak;
  {
    std::vector<uint8_t> block(1 << 20);
    std::unique_ptr<OverAligned[]> aligned(new OverAligned[4]);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(aligned.get()) % 256, 0u);
    std::unique_ptr<int> single(new (std::nothrow) int(7));
    EXPECT_GE(g_heap_in_use.load() - in_use, (1u << 20) + 4 * sizeof(OverAligned) + sizeof(int));
  }
  EXPECT_GE(peak.bytes(), (1u << 20) + 4 * sizeof(OverAligned) + sizeof(int));
  EXPECT_EQ(g_heap_in_use.load(), in_use);
}

TEST(DecodeMemory, cube40kStaysWithinTheSpecBound) {
  expectDecodeWithinSpecMemoryBound("cube_40k grid 20^3", tetrahedralCubeGrid(20));
}

TEST(DecodeMemory, cube40kWithThePaperStagesStaysWithinTheSpecBound) {
  wfc::EncodeOptions options;
  options.reconstruction = wfc::Reconstruction::kPaper;
  expectDecodeWithinSpecMemoryBound("cube_40k grid 20^3 paper", tetrahedralCubeGrid(20), options);
}

// A size where the candidate list's unused capacity put the peak 7% above
// the bound (31.3 MB against 29.3 MB) before the decoder cut the list to
// size after the listing (27.7 MB since).
TEST(DecodeMemory, largerCube40kGridStaysWithinTheSpecBound) {
  expectDecodeWithinSpecMemoryBound("cube_40k grid 26^3", tetrahedralCubeGrid(26));
}

TEST(DecodeMemory, hexahedralGridFacesStayWithinTheSpecBound) {
  expectDecodeWithinSpecMemoryBound("hexahedral grid faces 20^3", hexahedralGridFaces(20));
}

TEST(DecodeMemory, stackedTriangulationStaysWithinTheSpecBound) {
  expectDecodeWithinSpecMemoryBound("stacked triangulation 8", wfc_test::stackedTriangulation(8));
}

TEST(DecodeMemory, cliquesWithFewFacesStayWithinTheSpecBound) {
  expectDecodeWithinSpecMemoryBound("fan cliques 1000 x K8", fanCliques(1000, 8));
}

TEST(DecodeMemory, closedSurfaceStaysWithinTheSpecBound) {
  expectDecodeWithinSpecMemoryBound("icosphere 6", wfc_test::icosphere(6));
}

TEST(DecodeMemory, closedSurfaceWithAttributesInInputOrderStaysWithinTheSpecBound) {
  wfc::EncodeOptions options;
  options.keep_order = true;
  expectDecodeWithinSpecMemoryBound("icosphere 5 attributes order", withNormalsAndTexCoords(wfc_test::icosphere(5)),
                                    options);
}

// Hostile streams (expectForgedStreamWithinSpecMemoryBound): graphs whose
// phase 2 holds the most per byte of B + 40 C. Peaks before the phase-2
// check, over B + 40 C: K14 cliques 1.20 (here; 1.34 at C = 1M, where 2^20
// weighs less), K5 1.10, the tetrahedral grid 1.17 (1.28 at 30^3).
TEST(DecodeMemory, forgedTriangleCountOverCliquesIsRefusedBeforePhaseTwo) {
  expectForgedStreamWithinSpecMemoryBound("fan cliques 329 x K14", fanCliques(329, 14));
}

TEST(DecodeMemory, forgedTriangleCountOverSmallCliquesIsRefusedBeforePhaseTwo) {
  expectForgedStreamWithinSpecMemoryBound("fan cliques 12000 x K5", fanCliques(12000, 5));
  expectForgedStreamWithinSpecMemoryBound("fan cliques 2142 x K8", fanCliques(2142, 8));
}

TEST(DecodeMemory, forgedTriangleCountOverAVolumeGridIsRefusedBeforePhaseTwo) {
  expectForgedStreamWithinSpecMemoryBound("cube_40k grid 20^3", tetrahedralCubeGrid(20));
}

}  // namespace
