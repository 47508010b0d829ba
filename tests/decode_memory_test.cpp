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

// Encodes mesh, then decodes the stream and checks the decoder's peak heap
// against B + 40 C, C the 3-cycles the encoder found (the decoder lists the
// same graph); then that B + 40 C is exactly the least max_memory_bytes that
// admits the stream, and that a limit below it, at the listing (B + 40 C - 1)
// or at the header (B - 1), fails with limit_exceeded, an empty mesh and a
// peak below the limit given.
void expectDecodeWithinSpecMemoryBound(const char* name, const wfc::Mesh& mesh,
                                       const wfc::EncodeOptions& options = wfc::EncodeOptions{}) {
  SCOPED_TRACE(name);
  std::vector<uint8_t> stream;
  wfc::EncodeReport report;
  wfc::Status st = wfc::encode(mesh, options, stream, &report);
  ASSERT_TRUE(st.ok()) << st.message;
  wfc::StreamInfo info;
  ASSERT_TRUE(wfc::readInfo(stream.data(), stream.size(), info).ok());
  const uint64_t before_listing = memoryBoundBeforeListing(info);
  const uint64_t cycles = report.candidate_triangles;
  const uint64_t bound = before_listing + kBytesPerCycle * cycles;

  const Measured full = measuredDecode(stream, wfc::DecodeLimits{});
  ASSERT_TRUE(full.status.ok()) << full.status.message;
  EXPECT_EQ(full.triangles, mesh.triangleCount());
  std::printf("[ memory   ] %-28s %s, V %llu E %llu T %llu C %llu: peak %zu bytes, bound B + 40 C = %llu (%.1f%%)\n",
              name, info.reconstruction == wfc::Reconstruction::kPaper ? "paper" : "propagate",
              (unsigned long long)info.vertex_count, (unsigned long long)info.edge_count,
              (unsigned long long)info.triangle_count, (unsigned long long)cycles, full.peak,
              (unsigned long long)bound, 100.0 * double(full.peak) / double(bound));
  EXPECT_LE(full.peak, bound) << "decoder's peak heap above format-spec 13's B + 40 C";

  wfc::DecodeLimits limits;
  limits.max_memory_bytes = bound;
  const Measured at_bound = measuredDecode(stream, limits);
  EXPECT_TRUE(at_bound.status.ok()) << "max_memory_bytes = B + 40 C: " << at_bound.status.message;
  EXPECT_LE(at_bound.peak, bound);

  for (const uint64_t limit : {bound - 1, before_listing - 1}) {
    limits.max_memory_bytes = limit;
    const Measured refused = measuredDecode(stream, limits);
    EXPECT_EQ(refused.status.code, wfc::Error::kLimitExceeded)
        << "max_memory_bytes = " << limit << ": " << refused.status.message;
    EXPECT_NE(refused.status.message.find("max_memory_bytes"), std::string::npos) << refused.status.message;
    EXPECT_TRUE(refused.empty) << "max_memory_bytes = " << limit << ": output mesh not left empty";
    EXPECT_LT(refused.peak, limit) << "max_memory_bytes = " << limit << ": refused after taking the memory";
    std::printf("[ memory   ] %-28s max_memory_bytes %llu: %s, peak %zu bytes\n", name, (unsigned long long)limit,
                wfc::errorName(refused.status.code), refused.peak);
  }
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

}  // namespace
