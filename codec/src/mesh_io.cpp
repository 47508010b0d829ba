// Mesh files in and out, the only place that talks to OpenMesh.
//
// Reading. OpenMesh 9's readers are not safe on untrusted input and change
// meshes silently: the PLY reader loops forever on a header without
// end_header, misaligns on list properties it skips, does not read tristrips
// and cannot parse CR-only headers; the OFF reader trusts its counts and
// cannot read comments or face colors after plain "OFF"; the OBJ reader
// removes repeated corners from every face (remove_duplicated_vertices), which
// turns "f 1 2 1" into nothing, and skips "v" lines it cannot parse, which
// shifts every later index; the STL reader welds with an epsilon (+0 and -0
// become one vertex) and drops facets whose welded corners coincide.
//
// So each format is first read by a strict parser of our own that checks
// every count against the bytes before allocating and keeps every face. Where
// OpenMesh reads the file exactly (plyOpenMeshReadsExactly, and the conditions
// in readOff and readObj), it then reads a normalized copy through our
// BaseImporter over plain arrays, and its result must equal ours bit for bit:
// a difference is an error, never a silent change. STL is read by our parser
// only: OpenMesh's importer never sees the raw corners.
//
// Writing goes through OpenMesh's writers with an exporter over the arrays:
// binary PLY and STL store float32 as is, OBJ and OFF are written with
// max_digits10 (9) significant digits so that every float reads back exactly.
#include "wfc/mesh_io.h"

#include <OpenMesh/Core/IO/IOInstances.hh>
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/exporter/BaseExporter.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/Mesh/BaseKernel.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace wfc {
namespace {

constexpr int kFloatDigits = std::numeric_limits<float>::max_digits10;  // 9
constexpr size_t kStlHeaderBytes = 84;
constexpr size_t kStlFacetBytes = 50;

Status malformed(const std::string& name, const std::string& why) {
  return Status::failure(Error::kMalformedFile, name + ": " + why);
}

Status invalidMesh(const std::string& name, const std::string& why) {
  return Status::failure(Error::kInvalidMesh, name + ": " + why);
}

const char* formatName(MeshFileFormat format) {
  switch (format) {
    case MeshFileFormat::kPly: return "PLY";
    case MeshFileFormat::kObj: return "OBJ";
    case MeshFileFormat::kOff: return "OFF";
    case MeshFileFormat::kStl: return "STL";
  }
  return "?";
}

// ---------------------------------------------------------------------------
// Numbers in text formats.

enum class NumberParse { kOk, kNotANumber, kNonFinite };

bool isNonFiniteWord(std::string_view token) {
  if (!token.empty() && (token[0] == '+' || token[0] == '-')) token.remove_prefix(1);
  std::string lower(token.substr(0, 8));
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  return lower.rfind("nan", 0) == 0 || lower.rfind("inf", 0) == 0;
}

// Decimal float token to float32, rounded once as strtof does (this is what
// OpenMesh's operator>> gives too). Locale-independent.
NumberParse parseFloat(std::string_view token, float& out) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty() || token[0] == '+') return NumberParse::kNotANumber;
  if (isNonFiniteWord(token)) return NumberParse::kNonFinite;
  const char* end = token.data() + token.size();
  auto result = std::from_chars(token.data(), end, out);
  if (result.ec == std::errc() && result.ptr == end) return NumberParse::kOk;
  if (result.ec != std::errc::result_out_of_range || result.ptr != end) return NumberParse::kNotANumber;
  // from_chars reports underflow and overflow alike; tell them apart.
  double wide = 0;
  auto wide_result = std::from_chars(token.data(), end, wide);
  if (wide_result.ec == std::errc::result_out_of_range) {
    wide = std::strtod(std::string(token).c_str(), nullptr);
  }
  if (!std::isfinite(wide) || std::fabs(wide) > double(std::numeric_limits<float>::max())) {
    return NumberParse::kNonFinite;
  }
  out = static_cast<float>(wide);  // a value below the smallest subnormal
  return NumberParse::kOk;
}

bool parseInteger(std::string_view token, int64_t& out) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty() || token[0] == '+') return false;
  const char* end = token.data() + token.size();
  auto result = std::from_chars(token.data(), end, out);
  return result.ec == std::errc() && result.ptr == end;
}

std::string quoted(std::string_view token) {
  std::string shown(token.substr(0, 40));
  if (token.size() > 40) shown += "...";
  return "'" + shown + "'";
}

// ---------------------------------------------------------------------------
// A cursor over text: tokens separated by white space, with line positions for
// messages. A line ends at LF, CRLF or a lone CR.

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool isLineBreak(char c) { return c == '\n' || c == '\r'; }

class TextCursor {
 public:
  TextCursor(const char* begin, const char* end) : begin_(begin), p_(begin), end_(end) {}

  void skipSpace(bool comments) {
    while (p_ != end_) {
      if (isSpace(*p_)) {
        ++p_;
      } else if (comments && *p_ == '#') {
        while (p_ != end_ && !isLineBreak(*p_)) ++p_;
      } else {
        break;
      }
    }
  }

  // The next token, or false at the end of the text.
  bool next(std::string_view& token, bool comments) {
    skipSpace(comments);
    if (p_ == end_) return false;
    const char* start = p_;
    while (p_ != end_ && !isSpace(*p_) && !(comments && *p_ == '#')) ++p_;
    token = std::string_view(start, size_t(p_ - start));
    return true;
  }

  // Whether a token follows before the end of the current line.
  bool tokenBeforeLineEnd(bool comments) const {
    for (const char* q = p_; q != end_ && !isLineBreak(*q); ++q) {
      if (comments && *q == '#') return false;
      if (!isSpace(*q)) return true;
    }
    return false;
  }

  void skipRestOfLine() {
    while (p_ != end_ && !isLineBreak(*p_)) ++p_;
    if (p_ != end_ && *p_ == '\r') ++p_;
    if (p_ != end_ && *p_ == '\n') ++p_;  // LF, or the LF of CRLF
  }

  bool atEnd(bool comments) {
    skipSpace(comments);
    return p_ == end_;
  }

  const char* position() const { return p_; }
  void setPosition(const char* p) { p_ = p; }

  // 1-based line of the current position (counted only for messages).
  uint64_t line() const {
    uint64_t line = 1;
    for (const char* q = begin_; q < p_; ++q) {
      if (*q == '\n' || (*q == '\r' && (q + 1 == end_ || q[1] != '\n'))) ++line;
    }
    return line;
  }

  std::string where() const { return "line " + std::to_string(line()); }

 private:
  const char* begin_;
  const char* p_;
  const char* end_;
};

// ---------------------------------------------------------------------------
// MeshBuilder: collects vertices and polygons, fan-triangulates, and keeps the
// first problem. Index range is checked at the end, because PLY may list faces
// before vertices and OBJ faces may refer forward.

class MeshBuilder {
 public:
  void reserve(uint64_t vertices, uint64_t triangles) {
    mesh_.positions.reserve(size_t(vertices) * 3);
    mesh_.triangles.reserve(size_t(triangles) * 3);
  }

  // Non-finite coordinates are kept here and reported by finish().
  void addVertex(float x, float y, float z) {
    mesh_.positions.push_back(x);
    mesh_.positions.push_back(y);
    mesh_.positions.push_back(z);
  }

  void setVertex(size_t index, float x, float y, float z) {
    mesh_.positions[3 * index] = x;
    mesh_.positions[3 * index + 1] = y;
    mesh_.positions[3 * index + 2] = z;
  }

  size_t vertexCount() const { return mesh_.vertexCount(); }
  uint64_t polygonCount() const { return polygon_count_; }

  // Corners are 0-based; "unit number" (e.g. "face 12", "line 40") names the
  // polygon in messages. Returns false, keeping the first problem, for fewer
  // than three corners or an index that is negative or above 2^32 - 1.
  bool addPolygon(const int64_t* corners, size_t count, const char* unit, uint64_t number) {
    ++polygon_count_;
    if (count < 3) {
      keepProblem(std::string(unit) + " " + std::to_string(number) + ": polygon with " + std::to_string(count) +
                  " corners (needs at least 3)");
      return false;
    }
    for (size_t i = 0; i < count; ++i) {
      if (corners[i] < 0 || corners[i] > int64_t(std::numeric_limits<uint32_t>::max())) {
        keepProblem(std::string(unit) + " " + std::to_string(number) + ": vertex index " +
                    std::to_string(corners[i]) + " out of range");
        return false;
      }
      if (corners[i] > max_index_) {
        max_index_ = corners[i];
        max_index_unit_ = unit;
        max_index_number_ = number;
      }
    }
    for (size_t i = 1; i + 1 < count; ++i) {
      mesh_.triangles.push_back(uint32_t(corners[0]));
      mesh_.triangles.push_back(uint32_t(corners[i]));
      mesh_.triangles.push_back(uint32_t(corners[i + 1]));
    }
    return true;
  }

  const std::string& problem() const { return problem_; }

  // Moves the mesh out; kInvalidMesh for the first problem, an index past the
  // last vertex, or a non-finite coordinate.
  Status finish(const std::string& name, Mesh& out) {
    if (!problem_.empty()) return invalidMesh(name, problem_);
    if (max_index_ >= 0 && uint64_t(max_index_) >= mesh_.vertexCount()) {
      return invalidMesh(name, std::string(max_index_unit_) + " " + std::to_string(max_index_number_) + ": vertex index " + std::to_string(max_index_) +
                                   " out of range (" + std::to_string(mesh_.vertexCount()) + " vertices)");
    }
    for (size_t i = 0; i < mesh_.positions.size(); ++i) {
      float value = mesh_.positions[i];
      if (!std::isfinite(value)) {
        return invalidMesh(name, "vertex " + std::to_string(i / 3) + " has a " +
                                     (std::isnan(value) ? "NaN" : "infinite") + " coordinate");
      }
    }
    out = std::move(mesh_);
    mesh_ = Mesh();
    return Status::success();
  }

 private:
  void keepProblem(std::string problem) {
    if (problem_.empty()) problem_ = std::move(problem);
  }

  Mesh mesh_;
  uint64_t polygon_count_ = 0;
  int64_t max_index_ = -1;
  const char* max_index_unit_ = "face";
  uint64_t max_index_number_ = 0;
  std::string problem_;
};

// ---------------------------------------------------------------------------
// OpenMesh glue: a quiet, serialized call, an importer and an exporter over
// plain arrays.

// OpenMesh's readers and writers are singletons with per-call state, and its
// log streams are global: one call at a time, with the streams muted so that
// the CLI's output stays clean.
class OpenMeshCall {
 public:
  OpenMeshCall() : lock_(mutex()) {
    err_ = ::omerr().is_enabled();
    out_ = ::omout().is_enabled();
    log_ = ::omlog().is_enabled();
    ::omerr().disable();
    ::omout().disable();
    ::omlog().disable();
  }
  ~OpenMeshCall() {
    if (err_) ::omerr().enable();
    if (out_) ::omout().enable();
    if (log_) ::omlog().enable();
  }
  OpenMeshCall(const OpenMeshCall&) = delete;
  OpenMeshCall& operator=(const OpenMeshCall&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  bool err_, out_, log_;
};

// Receives what an OpenMesh reader parsed, into a MeshBuilder. Keeps every face
// as given (no halfedge structure, so nothing is "complex" or refused).
class ArrayImporter : public OpenMesh::IO::BaseImporter {
 public:
  using VertexHandle = OpenMesh::VertexHandle;
  using FaceHandle = OpenMesh::FaceHandle;
  using HalfedgeHandle = OpenMesh::HalfedgeHandle;
  using EdgeHandle = OpenMesh::EdgeHandle;
  using StatusInfo = OpenMesh::Attributes::StatusInfo;

  MeshBuilder& builder() { return builder_; }

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
    builder_.addVertex(p[0], p[1], p[2]);
    return VertexHandle(int(builder_.vertexCount() - 1));
  }
  VertexHandle add_vertex() override { return add_vertex(OpenMesh::Vec3f(0, 0, 0)); }
  void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override {
    if (vh.is_valid() && size_t(vh.idx()) < builder_.vertexCount()) builder_.setVertex(size_t(vh.idx()), p[0], p[1], p[2]);
  }
  FaceHandle add_face(const VHandles& corners) override {
    corners_.clear();
    for (const VertexHandle& vh : corners) corners_.push_back(vh.idx());
    builder_.addPolygon(corners_.data(), corners_.size(), "face", builder_.polygonCount());
    return FaceHandle(int(builder_.polygonCount() - 1));
  }
  size_t n_vertices() const override { return builder_.vertexCount(); }
  size_t n_faces() const override { return size_t(builder_.polygonCount()); }
  size_t n_edges() const override { return 0; }

  // Everything else a reader may offer (normals, colors, texture coordinates,
  // halfedge topology) is not part of a wfc::Mesh.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  MeshBuilder builder_;
  std::vector<int64_t> corners_;
};

// Runs an OpenMesh reader over normalized bytes and checks that it read
// exactly what our parser read.
Status crossCheckWithOpenMesh(const std::string& bytes, MeshFileFormat format, const std::string& name,
                              const Mesh& ours) {
  ArrayImporter importer;
  bool read_ok = false;
  {
    OpenMeshCall call;
    std::istringstream in(bytes, std::ios::in | std::ios::binary);
    OpenMesh::IO::Options options = OpenMesh::IO::Options::Default;
    const char* extension = format == MeshFileFormat::kPly ? ".ply" : format == MeshFileFormat::kObj ? ".obj" : ".off";
    read_ok = OpenMesh::IO::IOManager().read(in, extension, importer, options);
  }
  Mesh theirs;
  Status built = importer.builder().finish(name, theirs);
  auto summary = [](const Mesh& m) {
    return std::to_string(m.vertexCount()) + " vertices, " + std::to_string(m.triangleCount()) + " triangles";
  };
  if (!read_ok || !built.ok()) {
    return malformed(name, std::string("OpenMesh's ") + formatName(format) + " reader rejects what wfc's parser read as " +
                               summary(ours));
  }
  bool same = theirs.positions.size() == ours.positions.size() && theirs.triangles == ours.triangles &&
              (ours.positions.empty() ||
               std::memcmp(theirs.positions.data(), ours.positions.data(), ours.positions.size() * sizeof(float)) == 0);
  if (!same) {
    return malformed(name, std::string("OpenMesh's ") + formatName(format) + " reader read " + summary(theirs) +
                               " where wfc's parser read " + summary(ours));
  }
  return Status::success();
}

// Serves a wfc::Mesh to OpenMesh's writers: positions and triangles only.
class ArrayExporter : public OpenMesh::IO::BaseExporter {
 public:
  using VertexHandle = OpenMesh::VertexHandle;
  using FaceHandle = OpenMesh::FaceHandle;
  using HalfedgeHandle = OpenMesh::HalfedgeHandle;
  using EdgeHandle = OpenMesh::EdgeHandle;
  using StatusInfo = OpenMesh::Attributes::StatusInfo;

  explicit ArrayExporter(const Mesh& mesh) : mesh_(mesh) {}

  OpenMesh::Vec3f point(VertexHandle vh) const override {
    const float* p = &mesh_.positions[3 * size_t(vh.idx())];
    return OpenMesh::Vec3f(p[0], p[1], p[2]);
  }
  OpenMesh::Vec3d pointd(VertexHandle vh) const override { return OpenMesh::Vec3d(point(vh)); }
  bool is_point_double() const override { return false; }
  unsigned int get_vhandles(FaceHandle fh, std::vector<VertexHandle>& corners) const override {
    corners.clear();
    for (int k = 0; k < 3; ++k) corners.push_back(VertexHandle(int(mesh_.triangles[3 * size_t(fh.idx()) + k])));
    return 3;
  }
  size_t n_vertices() const override { return mesh_.vertexCount(); }
  size_t n_faces() const override { return mesh_.triangleCount(); }
  size_t n_edges() const override { return 0; }
  bool is_triangle_mesh() const override { return true; }
  // The PLY writer walks the kernel's custom properties; this one has none.
  const OpenMesh::BaseKernel* kernel() override { return &kernel_; }

  OpenMesh::Vec3f normal(VertexHandle) const override { return OpenMesh::Vec3f(0, 0, 0); }
  OpenMesh::Vec3d normald(VertexHandle) const override { return OpenMesh::Vec3d(0, 0, 0); }
  bool is_normal_double() const override { return false; }
  OpenMesh::Vec3uc color(VertexHandle) const override { return OpenMesh::Vec3uc(0, 0, 0); }
  OpenMesh::Vec4uc colorA(VertexHandle) const override { return OpenMesh::Vec4uc(0, 0, 0, 0); }
  OpenMesh::Vec3ui colori(VertexHandle) const override { return OpenMesh::Vec3ui(0, 0, 0); }
  OpenMesh::Vec4ui colorAi(VertexHandle) const override { return OpenMesh::Vec4ui(0, 0, 0, 0); }
  OpenMesh::Vec3f colorf(VertexHandle) const override { return OpenMesh::Vec3f(0, 0, 0); }
  OpenMesh::Vec4f colorAf(VertexHandle) const override { return OpenMesh::Vec4f(0, 0, 0, 0); }
  OpenMesh::Vec2f texcoord(VertexHandle) const override { return OpenMesh::Vec2f(0, 0); }
  OpenMesh::Vec2f texcoord(HalfedgeHandle) const override { return OpenMesh::Vec2f(0, 0); }
  StatusInfo status(VertexHandle) const override { return StatusInfo(); }
  HalfedgeHandle getHeh(FaceHandle, VertexHandle) const override { return HalfedgeHandle(); }
  unsigned int get_face_texcoords(std::vector<OpenMesh::Vec2f>&) const override { return 0; }
  OpenMesh::Vec3f normal(FaceHandle) const override { return OpenMesh::Vec3f(0, 0, 0); }
  OpenMesh::Vec3d normald(FaceHandle) const override { return OpenMesh::Vec3d(0, 0, 0); }
  OpenMesh::Vec3uc color(FaceHandle) const override { return OpenMesh::Vec3uc(0, 0, 0); }
  OpenMesh::Vec4uc colorA(FaceHandle) const override { return OpenMesh::Vec4uc(0, 0, 0, 0); }
  OpenMesh::Vec3ui colori(FaceHandle) const override { return OpenMesh::Vec3ui(0, 0, 0); }
  OpenMesh::Vec4ui colorAi(FaceHandle) const override { return OpenMesh::Vec4ui(0, 0, 0, 0); }
  OpenMesh::Vec3f colorf(FaceHandle) const override { return OpenMesh::Vec3f(0, 0, 0); }
  OpenMesh::Vec4f colorAf(FaceHandle) const override { return OpenMesh::Vec4f(0, 0, 0, 0); }
  StatusInfo status(FaceHandle) const override { return StatusInfo(); }
  OpenMesh::Vec3uc color(EdgeHandle) const override { return OpenMesh::Vec3uc(0, 0, 0); }
  OpenMesh::Vec4uc colorA(EdgeHandle) const override { return OpenMesh::Vec4uc(0, 0, 0, 0); }
  OpenMesh::Vec3ui colori(EdgeHandle) const override { return OpenMesh::Vec3ui(0, 0, 0); }
  OpenMesh::Vec4ui colorAi(EdgeHandle) const override { return OpenMesh::Vec4ui(0, 0, 0, 0); }
  OpenMesh::Vec3f colorf(EdgeHandle) const override { return OpenMesh::Vec3f(0, 0, 0); }
  OpenMesh::Vec4f colorAf(EdgeHandle) const override { return OpenMesh::Vec4f(0, 0, 0, 0); }
  StatusInfo status(EdgeHandle) const override { return StatusInfo(); }
  int get_halfedge_id(VertexHandle) override { return -1; }
  int get_halfedge_id(FaceHandle) override { return -1; }
  int get_next_halfedge_id(HalfedgeHandle) override { return -1; }
  int get_to_vertex_id(HalfedgeHandle) override { return -1; }
  int get_face_id(HalfedgeHandle) override { return -1; }
  StatusInfo status(HalfedgeHandle) const override { return StatusInfo(); }

 private:
  const Mesh& mesh_;
  OpenMesh::BaseKernel kernel_;
};

// ---------------------------------------------------------------------------
// PLY.

enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };
enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;  // of the value, or of a list's entries
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  size_t body_offset = 0;
};

bool plyTypeFromName(const std::string& word, PlyType& type) {
  static const struct { const char* name; PlyType type; } kTypes[] = {
      {"char", PlyType::kInt8},     {"int8", PlyType::kInt8},      {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},   {"short", PlyType::kInt16},    {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16}, {"uint16", PlyType::kUint16},  {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},   {"uint", PlyType::kUint32},    {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32}, {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& entry : kTypes) {
    if (word == entry.name) {
      type = entry.type;
      return true;
    }
  }
  return false;
}

size_t plyTypeSize(PlyType type) {
  switch (type) {
    case PlyType::kInt8: case PlyType::kUint8: return 1;
    case PlyType::kInt16: case PlyType::kUint16: return 2;
    case PlyType::kInt32: case PlyType::kUint32: case PlyType::kFloat32: return 4;
    case PlyType::kFloat64: return 8;
  }
  return 1;
}

const char* plyTypeName(PlyType type) {
  switch (type) {
    case PlyType::kInt8: return "char";
    case PlyType::kUint8: return "uchar";
    case PlyType::kInt16: return "short";
    case PlyType::kUint16: return "ushort";
    case PlyType::kInt32: return "int";
    case PlyType::kUint32: return "uint";
    case PlyType::kFloat32: return "float";
    case PlyType::kFloat64: return "double";
  }
  return "?";
}

bool plyTypeIsFloat(PlyType type) { return type == PlyType::kFloat32 || type == PlyType::kFloat64; }

// Whether an ASCII integer fits its declared type (OpenMesh's operator>>
// fails on values that do not fit an int).
bool fitsPlyType(int64_t value, PlyType type) {
  switch (type) {
    case PlyType::kInt8: return value >= -128 && value <= 127;
    case PlyType::kUint8: return value >= 0 && value <= 255;
    case PlyType::kInt16: return value >= -32768 && value <= 32767;
    case PlyType::kUint16: return value >= 0 && value <= 65535;
    case PlyType::kInt32: return value >= INT32_MIN && value <= INT32_MAX;
    case PlyType::kUint32: return value >= 0 && value <= int64_t(UINT32_MAX);
    case PlyType::kFloat32: case PlyType::kFloat64: return true;
  }
  return false;
}

std::vector<std::string> splitWords(std::string_view line) {
  std::vector<std::string> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) words.emplace_back(line.substr(start, i - start));
  }
  return words;
}

// Parses the header strictly. Lines may end in LF, CRLF or CR (some exporters
// write CR only, which OpenMesh cannot read).
Status parsePlyHeader(const std::string& bytes, const std::string& name, PlyHeader& header) {
  size_t pos = 0;
  bool have_format = false;
  uint64_t line_number = 0;
  while (true) {
    if (pos >= bytes.size()) return malformed(name, "PLY header has no end_header line");
    size_t end = pos;
    while (end < bytes.size() && !isLineBreak(bytes[end])) ++end;
    if (end == bytes.size()) return malformed(name, "PLY header has no end_header line");
    std::string_view line(bytes.data() + pos, end - pos);
    size_t next = end + 1;
    if (bytes[end] == '\r' && next < bytes.size() && bytes[next] == '\n') ++next;
    ++line_number;
    std::vector<std::string> words = splitWords(line);
    std::string where = "PLY header line " + std::to_string(line_number);
    if (line_number == 1) {
      if (words.size() != 1 || words[0] != "ply") return malformed(name, "not a PLY file (first line is not 'ply')");
    } else if (words.empty()) {
      // blank line: tolerated
    } else if (words[0] == "format") {
      if (words.size() != 3 || have_format) return malformed(name, where + ": bad format line");
      if (words[1] == "ascii") header.format = PlyFormat::kAscii;
      else if (words[1] == "binary_little_endian") header.format = PlyFormat::kBinaryLittleEndian;
      else if (words[1] == "binary_big_endian") header.format = PlyFormat::kBinaryBigEndian;
      else return malformed(name, where + ": unknown format " + quoted(words[1]));
      if (words[2] != "1.0" && words[2] != "1") return malformed(name, where + ": unsupported version " + quoted(words[2]));
      have_format = true;
    } else if (words[0] == "comment" || words[0] == "obj_info") {
      // free text
    } else if (words[0] == "element") {
      int64_t count = 0;
      if (words.size() != 3 || !parseInteger(words[2], count) || count < 0) {
        return malformed(name, where + ": bad element line");
      }
      for (const PlyElement& element : header.elements) {
        if (element.name == words[1]) return malformed(name, where + ": element " + quoted(words[1]) + " declared twice");
      }
      header.elements.push_back(PlyElement{words[1], uint64_t(count), {}});
    } else if (words[0] == "property") {
      if (header.elements.empty()) return malformed(name, where + ": property before any element");
      PlyProperty property;
      bool fine = false;
      if (words.size() == 5 && words[1] == "list") {
        property.is_list = true;
        property.name = words[4];
        fine = plyTypeFromName(words[2], property.count_type) && plyTypeFromName(words[3], property.type) &&
               !plyTypeIsFloat(property.count_type);
      } else if (words.size() == 3) {
        property.name = words[2];
        fine = plyTypeFromName(words[1], property.type);
      }
      if (!fine) return malformed(name, where + ": bad property line");
      PlyElement& element = header.elements.back();
      for (const PlyProperty& other : element.properties) {
        if (other.name == property.name) return malformed(name, where + ": property " + quoted(property.name) + " declared twice");
      }
      element.properties.push_back(property);
    } else if (words[0] == "end_header") {
      if (words.size() != 1) return malformed(name, where + ": bad end_header line");
      header.body_offset = next;
      break;
    } else {
      return malformed(name, where + ": unknown keyword " + quoted(words[0]));
    }
    pos = next;
  }
  if (!have_format) return malformed(name, "PLY header has no format line");
  return Status::success();
}

int findProperty(const PlyElement& element, std::initializer_list<const char*> names) {
  for (size_t i = 0; i < element.properties.size(); ++i) {
    for (const char* candidate : names) {
      if (element.properties[i].name == candidate) return int(i);
    }
  }
  return -1;
}

// What each element means to us.
struct PlyLayout {
  int vertex_element = -1;
  int xyz[3] = {-1, -1, -1};
  int face_element = -1;
  int face_indices = -1;
  int strip_element = -1;
  int strip_indices = -1;
};

Status plyLayout(const PlyHeader& header, const std::string& name, size_t body_bytes, PlyLayout& layout) {
  bool binary = header.format != PlyFormat::kAscii;
  // Each record needs at least this many bytes; checked before anything is
  // allocated, so that a header declaring 10^9 vertices in 200 bytes fails here.
  uint64_t needed = 0;
  for (size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    uint64_t record = 0;
    for (const PlyProperty& property : element.properties) {
      record += binary ? (property.is_list ? plyTypeSize(property.count_type) : plyTypeSize(property.type)) : 2;
    }
    if (element.count > 0 && record == 0) {
      return malformed(name, "PLY element " + quoted(element.name) + " has " + std::to_string(element.count) +
                                 " records but no properties");
    }
    if (element.count > (uint64_t(body_bytes) + 1) / std::max<uint64_t>(record, 1)) {
      return malformed(name, "PLY header declares " + std::to_string(element.count) + " " + element.name +
                                 " records, more than the " + std::to_string(body_bytes) + " bytes after the header can hold");
    }
    needed += element.count * record;
    if (needed > uint64_t(body_bytes) + 1) {
      return malformed(name, "PLY header declares more records than the " + std::to_string(body_bytes) +
                                 " bytes after the header can hold");
    }
    if (element.name == "vertex") {
      layout.vertex_element = int(e);
      const char* axes[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        layout.xyz[k] = findProperty(element, {axes[k]});
        if (layout.xyz[k] < 0 || element.properties[size_t(layout.xyz[k])].is_list) {
          return malformed(name, std::string("PLY vertex element has no scalar property ") + axes[k]);
        }
      }
    } else if (element.name == "face" || element.name == "tristrips") {
      int indices = findProperty(element, {"vertex_indices", "vertex_index"});
      if (indices < 0 || !element.properties[size_t(indices)].is_list) {
        return malformed(name, "PLY " + element.name + " element has no vertex_indices list");
      }
      (element.name == "face" ? layout.face_element : layout.strip_element) = int(e);
      (element.name == "face" ? layout.face_indices : layout.strip_indices) = indices;
    }
  }
  if (layout.vertex_element < 0) return malformed(name, "PLY file has no vertex element");
  return Status::success();
}

// Reads PLY values from the body, binary or ASCII, with every read checked
// against the end.
class PlyValueReader {
 public:
  PlyValueReader(const std::string& bytes, const PlyHeader& header)
      : format_(header.format),
        p_(reinterpret_cast<const unsigned char*>(bytes.data()) + header.body_offset),
        begin_(p_),
        end_(reinterpret_cast<const unsigned char*>(bytes.data()) + bytes.size()),
        text_(bytes.data() + header.body_offset, bytes.data() + bytes.size()) {}

  // Integer value (list counts, indices). False with problem() set on error.
  bool readInteger(PlyType type, int64_t& value) {
    if (format_ == PlyFormat::kAscii) {
      std::string_view token;
      if (!text_.next(token, false)) return fail("the data ends early");
      if (plyTypeIsFloat(type)) {
        float f = 0;
        if (parseFloat(token, f) != NumberParse::kOk || f != std::floor(f) || std::fabs(f) > 4e9f) {
          return fail("expected an integer, found " + quoted(token));
        }
        value = int64_t(f);
        return true;
      }
      if (!parseInteger(token, value) || !fitsPlyType(value, type)) {
        return fail(std::string("expected an integer of type ") + plyTypeName(type) + ", found " + quoted(token));
      }
      return true;
    }
    unsigned char raw[8] = {};
    if (!take(plyTypeSize(type), raw)) return false;
    switch (type) {
      case PlyType::kInt8: { int8_t v; std::memcpy(&v, raw, 1); value = v; break; }
      case PlyType::kUint8: value = raw[0]; break;
      case PlyType::kInt16: { int16_t v; std::memcpy(&v, raw, 2); value = v; break; }
      case PlyType::kUint16: { uint16_t v; std::memcpy(&v, raw, 2); value = v; break; }
      case PlyType::kInt32: { int32_t v; std::memcpy(&v, raw, 4); value = v; break; }
      case PlyType::kUint32: { uint32_t v; std::memcpy(&v, raw, 4); value = v; break; }
      case PlyType::kFloat32: case PlyType::kFloat64: {
        double d = 0;
        if (type == PlyType::kFloat32) { float f; std::memcpy(&f, raw, 4); d = f; } else { std::memcpy(&d, raw, 8); }
        if (!std::isfinite(d) || d != std::floor(d) || std::fabs(d) > 4e9) return fail("a list entry is not an integer");
        value = int64_t(d);
        break;
      }
    }
    return true;
  }

  // A coordinate, as float32. Non-finite values are returned (the builder
  // reports them); text that is no number is an error.
  bool readCoordinate(PlyType type, float& value) {
    if (format_ == PlyFormat::kAscii) {
      std::string_view token;
      if (!text_.next(token, false)) return fail("the data ends early");
      NumberParse parsed = parseFloat(token, value);
      if (parsed == NumberParse::kNonFinite) {
        // Kept for the builder's message: "nan..." or an infinity/overflow.
        bool nan = token.find_first_of("nN") != std::string_view::npos && token.find_first_of("iI") == std::string_view::npos;
        value = nan ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
        return true;
      }
      if (parsed != NumberParse::kOk) return fail("expected a number, found " + quoted(token));
      return true;
    }
    if (type == PlyType::kFloat32) {
      unsigned char raw[4] = {};
      if (!take(4, raw)) return false;
      std::memcpy(&value, raw, 4);
      return true;
    }
    if (type == PlyType::kFloat64) {
      unsigned char raw[8] = {};
      if (!take(8, raw)) return false;
      double d;
      std::memcpy(&d, raw, 8);
      // Narrowed like OpenMesh does; out-of-range doubles become infinite
      // (and are reported) instead of undefined behaviour.
      if (std::isnan(d)) value = std::numeric_limits<float>::quiet_NaN();
      else if (std::fabs(d) > double(std::numeric_limits<float>::max())) value = d > 0 ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
      else value = static_cast<float>(d);
      return true;
    }
    int64_t integer = 0;
    if (!readInteger(type, integer)) return false;
    value = static_cast<float>(integer);
    return true;
  }

  // Skips a value we do not keep, checking that it is a number of its type:
  // OpenMesh reads some of them (colors, normals) as numbers.
  bool skip(PlyType type) {
    if (format_ == PlyFormat::kAscii) {
      std::string_view token;
      if (!text_.next(token, false)) return fail("the data ends early");
      if (plyTypeIsFloat(type)) {
        float value;
        NumberParse parsed = parseFloat(token, value);
        if (parsed == NumberParse::kNotANumber) return fail("expected a number, found " + quoted(token));
        if (parsed == NumberParse::kNonFinite) saw_non_finite_ = true;  // OpenMesh's operator>> fails on it
        return true;
      }
      int64_t value;
      if (!parseInteger(token, value) || !fitsPlyType(value, type)) {
        return fail(std::string("expected an integer of type ") + plyTypeName(type) + ", found " + quoted(token));
      }
      return true;
    }
    size_t size = plyTypeSize(type);
    if (size_t(end_ - p_) < size) return fail("the data ends early");
    p_ += size;
    return true;
  }

  // Bytes or tokens left after the last element: a header that lies.
  bool hasTrailingData() {
    if (format_ == PlyFormat::kAscii) return !text_.atEnd(false);
    return p_ != end_;
  }

  std::string where() const {
    if (format_ == PlyFormat::kAscii) return "PLY data " + text_.where();
    return "PLY data byte " + std::to_string(p_ - begin_);
  }
  const std::string& problem() const { return problem_; }
  bool sawNonFiniteSkippedValue() const { return saw_non_finite_; }

 private:
  bool take(size_t size, unsigned char* raw) {
    if (size_t(end_ - p_) < size) return fail("the data ends early (truncated file)");
    if (format_ == PlyFormat::kBinaryBigEndian) {
      for (size_t i = 0; i < size; ++i) raw[i] = p_[size - 1 - i];
    } else {
      std::memcpy(raw, p_, size);
    }
    p_ += size;
    return true;
  }
  bool fail(std::string problem) {
    if (problem_.empty()) problem_ = where() + ": " + std::move(problem);
    return false;
  }

  PlyFormat format_;
  const unsigned char* p_;
  const unsigned char* begin_;
  const unsigned char* end_;
  TextCursor text_;
  std::string problem_;
  bool saw_non_finite_ = false;
};

// Our PLY body reader: every element in order, vertices from x/y/z, faces from
// vertex_indices lists and triangles from tristrips.
//
// OpenMesh 9's PLY reader treats "tristrips" as an unknown element and skips it
// as if its list were one scalar, so tristrip files are read here only. A strip
// lists vertices; -1 ends a strip; triangle k of a strip is (s[k], s[k+1],
// s[k+2]) for even k and (s[k+1], s[k], s[k+2]) for odd k, so that all keep
// the strip's winding. Triangles with a repeated corner (strip joins) are kept
// like any other face.
Status readPlyBody(const std::string& bytes, const PlyHeader& header, const PlyLayout& layout,
                   const std::string& name, Mesh& out, bool& non_finite_skipped) {
  PlyValueReader reader(bytes, header);
  MeshBuilder builder;
  const PlyElement& vertices = header.elements[size_t(layout.vertex_element)];
  uint64_t faces = layout.face_element >= 0 ? header.elements[size_t(layout.face_element)].count : 0;
  builder.reserve(vertices.count, faces);
  std::vector<int64_t> list;
  auto readFailed = [&]() { return malformed(name, reader.problem()); };

  for (size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    bool is_vertex = int(e) == layout.vertex_element;
    bool is_face = int(e) == layout.face_element;
    bool is_strip = int(e) == layout.strip_element;
    int indices = is_face ? layout.face_indices : is_strip ? layout.strip_indices : -1;
    for (uint64_t r = 0; r < element.count; ++r) {
      float xyz[3] = {0, 0, 0};
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.is_list) {
          int64_t count = 0;
          if (!reader.readInteger(property.count_type, count)) return readFailed();
          if (count < 0) return malformed(name, reader.where() + ": negative list length " + std::to_string(count));
          bool keep = int(p) == indices;
          // A list cannot be longer than the bytes left; checked before resizing.
          if (uint64_t(count) > bytes.size()) return malformed(name, reader.where() + ": list length " + std::to_string(count) + " exceeds the file");
          if (keep) list.resize(size_t(count));
          for (int64_t i = 0; i < count; ++i) {
            if (keep) {
              if (!reader.readInteger(property.type, list[size_t(i)])) return readFailed();
            } else if (!reader.skip(property.type)) {
              return readFailed();
            }
          }
          if (keep && is_face) {
            builder.addPolygon(list.data(), list.size(), "face", r);
          } else if (keep && is_strip) {
            size_t start = 0;
            for (size_t i = 0; i <= list.size(); ++i) {
              if (i < list.size() && list[i] != -1) continue;
              for (size_t k = start; k + 2 < i; ++k) {
                bool odd = (k - start) % 2 == 1;
                int64_t triangle[3] = {list[odd ? k + 1 : k], list[odd ? k : k + 1], list[k + 2]};
                builder.addPolygon(triangle, 3, "tristrip entry", k + 2);
              }
              start = i + 1;
            }
          }
        } else if (is_vertex && (int(p) == layout.xyz[0] || int(p) == layout.xyz[1] || int(p) == layout.xyz[2])) {
          int axis = int(p) == layout.xyz[0] ? 0 : int(p) == layout.xyz[1] ? 1 : 2;
          if (!reader.readCoordinate(property.type, xyz[axis])) return readFailed();
        } else if (!reader.skip(property.type)) {
          return readFailed();
        }
      }
      if (is_vertex) builder.addVertex(xyz[0], xyz[1], xyz[2]);
    }
  }
  if (reader.hasTrailingData()) {
    return malformed(name, reader.where() + ": data after the last element the header declares");
  }
  non_finite_skipped = reader.sawNonFiniteSkippedValue();
  return builder.finish(name, out);
}

// OpenMesh's PLY reader reads the file exactly when: faces come as a "face"
// element (no tristrips); no list is skipped (it skips lists as scalars);
// in binary, the properties it converts to float (x y z nx ny nz u v s t) are
// floats, and the face indices are integers; no property name is a type name
// (its header parser guesses which word is the type).
bool plyOpenMeshReadsExactly(const PlyHeader& header, const PlyLayout& layout) {
  if (layout.strip_element >= 0) return false;
  PlyType dummy;
  bool binary = header.format != PlyFormat::kAscii;
  for (size_t e = 0; e < header.elements.size(); ++e) {
    if (layout.face_element >= 0 && int(e) > layout.face_element) break;  // it stops after the faces
    const PlyElement& element = header.elements[e];
    for (size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (plyTypeFromName(property.name, dummy) || property.name == "list") return false;
      bool is_face_list = int(e) == layout.face_element && int(p) == layout.face_indices;
      if (property.is_list && !is_face_list) return false;
      if (is_face_list && binary && plyTypeIsFloat(property.type)) return false;
      if (binary && int(e) == layout.vertex_element && !plyTypeIsFloat(property.type)) {
        static const char* kFloatNames[] = {"x", "y", "z", "nx", "ny", "nz", "u", "v", "s", "t"};
        for (const char* float_name : kFloatNames) {
          if (property.name == float_name) return false;
        }
      }
    }
  }
  return true;
}

// The file OpenMesh is given: a header it parses right (LF line ends, no
// comments, list counts of the sizes it knows, nothing after the faces,
// the body right after end_header) followed by the original body.
std::string plyForOpenMesh(const std::string& bytes, const PlyHeader& header, const PlyLayout& layout) {
  bool binary = header.format != PlyFormat::kAscii;
  std::string text = "ply\nformat ";
  text += header.format == PlyFormat::kAscii ? "ascii" : header.format == PlyFormat::kBinaryLittleEndian
                                                             ? "binary_little_endian" : "binary_big_endian";
  text += " 1.0\n";
  for (size_t e = 0; e < header.elements.size(); ++e) {
    if (layout.face_element >= 0 && int(e) > layout.face_element) break;
    const PlyElement& element = header.elements[e];
    text += "element " + element.name + " " + std::to_string(element.count) + "\n";
    for (const PlyProperty& property : element.properties) {
      if (property.is_list) {
        // It accepts only uchar, uint16 and int counts; same-sized names read
        // the same bytes (our parser has checked that the counts are >= 0).
        size_t size = plyTypeSize(property.count_type);
        const char* count_name = !binary ? "int" : size == 1 ? "uchar" : size == 2 ? "uint16" : "int";
        text += std::string("property list ") + count_name + " " + plyTypeName(property.type) + " " + property.name + "\n";
      } else {
        text += std::string("property ") + plyTypeName(property.type) + " " + property.name + "\n";
      }
    }
  }
  text += "end_header\n";
  text.append(bytes, header.body_offset, std::string::npos);
  // Its ASCII reader returns false if an element starts at end of file.
  if (!binary) text += "\n";
  return text;
}

Status readPly(const std::string& bytes, const std::string& name, Mesh& out) {
  PlyHeader header;
  Status status = parsePlyHeader(bytes, name, header);
  if (!status.ok()) return status;
  PlyLayout layout;
  status = plyLayout(header, name, bytes.size() - header.body_offset, layout);
  if (!status.ok()) return status;
  Mesh mesh;
  bool non_finite_skipped = false;
  status = readPlyBody(bytes, header, layout, name, mesh, non_finite_skipped);
  if (!status.ok()) return status;
  if (!non_finite_skipped && plyOpenMeshReadsExactly(header, layout)) {
    status = crossCheckWithOpenMesh(plyForOpenMesh(bytes, header, layout), MeshFileFormat::kPly, name, mesh);
    if (!status.ok()) return status;
  }
  out = std::move(mesh);
  return Status::success();
}

// ---------------------------------------------------------------------------
// OFF (ASCII): [ST][C][N]OFF, then counts "vertices faces edges" (on the same
// line or the next), then per vertex x y z and optional values to the end of
// the line, then per face n i0 .. in-1 (which may run over several lines) and
// optional color values to the end of the line. '#' starts a comment.

struct OffInfo {
  bool plain_keyword = false;       // exactly "OFF"
  bool face_line_extras = false;    // values after a face's indices
  const char* body = nullptr;       // just after the three counts
  int64_t counts[3] = {0, 0, 0};
};

Status readOffText(const std::string& bytes, const std::string& name, Mesh& out, OffInfo& info) {
  TextCursor text(bytes.data(), bytes.data() + bytes.size());
  std::string_view token;
  if (!text.next(token, true)) return malformed(name, "OFF file has no header");
  std::string keyword(token);
  size_t k = 0;
  if (keyword.compare(0, 2, "ST") == 0) k = 2;
  if (k < keyword.size() && keyword[k] == 'C') ++k;
  if (k < keyword.size() && keyword[k] == 'N') ++k;
  if (keyword.compare(k, std::string::npos, "OFF") != 0) {
    return malformed(name, "not an OFF file (header " + quoted(keyword) + "; 4OFF and nOFF are not supported)");
  }
  info.plain_keyword = keyword == "OFF";
  if (text.tokenBeforeLineEnd(true)) {
    const char* save = text.position();
    text.next(token, true);
    if (token == "BINARY") return malformed(name, "binary OFF is not supported");
    text.setPosition(save);
  }
  const char* count_names[3] = {"vertex", "face", "edge"};
  for (int i = 0; i < 3; ++i) {
    if (!text.next(token, true) || !parseInteger(token, info.counts[i]) || info.counts[i] < 0) {
      return malformed(name, text.where() + ": bad or missing " + count_names[i] + " count in OFF header");
    }
  }
  info.body = text.position();
  uint64_t vertex_count = uint64_t(info.counts[0]);
  uint64_t face_count = uint64_t(info.counts[1]);
  // A vertex takes at least 6 bytes ("0 0 0\n"), a face at least 8.
  uint64_t left = uint64_t(bytes.data() + bytes.size() - info.body);
  if (vertex_count > left || face_count > left || vertex_count * 6 + face_count * 8 > left + 2) {
    return malformed(name, "OFF header declares " + std::to_string(vertex_count) + " vertices and " +
                               std::to_string(face_count) + " faces, more than the " + std::to_string(left) +
                               " bytes after it can hold");
  }
  MeshBuilder builder;
  builder.reserve(vertex_count, face_count);
  for (uint64_t v = 0; v < vertex_count; ++v) {
    float xyz[3];
    for (int axis = 0; axis < 3; ++axis) {
      if (!text.next(token, true)) return malformed(name, "OFF file ends in vertex " + std::to_string(v) + " (header lies)");
      NumberParse parsed = parseFloat(token, xyz[axis]);
      if (parsed == NumberParse::kNonFinite) {
        return invalidMesh(name, text.where() + ": vertex " + std::to_string(v) + " has a non-finite coordinate " + quoted(token));
      }
      if (parsed != NumberParse::kOk) return malformed(name, text.where() + ": expected a coordinate, found " + quoted(token));
    }
    builder.addVertex(xyz[0], xyz[1], xyz[2]);
    text.skipRestOfLine();  // normals, colors, texture coordinates
  }
  std::vector<int64_t> corners;
  for (uint64_t f = 0; f < face_count; ++f) {
    int64_t count = 0;
    if (!text.next(token, true)) return malformed(name, "OFF file ends before face " + std::to_string(f) + " (header lies)");
    if (!parseInteger(token, count) || count < 0) {
      return malformed(name, text.where() + ": expected the corner count of face " + std::to_string(f) + ", found " + quoted(token));
    }
    if (uint64_t(count) > left) return malformed(name, text.where() + ": face " + std::to_string(f) + " has more corners than the file has bytes");
    corners.resize(size_t(count));
    for (int64_t i = 0; i < count; ++i) {
      if (!text.next(token, true)) return malformed(name, "OFF file ends in face " + std::to_string(f) + " (header lies)");
      if (!parseInteger(token, corners[size_t(i)])) {
        return malformed(name, text.where() + ": expected a vertex index, found " + quoted(token));
      }
    }
    if (text.tokenBeforeLineEnd(true)) info.face_line_extras = true;
    text.skipRestOfLine();  // face color
    builder.addPolygon(corners.data(), corners.size(), "face", f);
  }
  if (!text.atEnd(true)) {
    return malformed(name, text.where() + ": data after the " + std::to_string(face_count) +
                               " faces the OFF header declares (header lies)");
  }
  return builder.finish(name, out);
}

Status readOff(const std::string& bytes, const std::string& name, Mesh& out) {
  OffInfo info;
  Mesh mesh;
  Status status = readOffText(bytes, name, mesh, info);
  if (!status.ok()) return status;
  // OpenMesh reads OFF exactly when the header is plain "OFF" (the counts go
  // on the next line in its copy), there are no comments, and face lines end with their
  // indices (it reads face colors only after "COFF"). Line ends become LF
  // because it reads the rest of a vertex line with getline.
  bool has_comment = bytes.find('#') != std::string::npos;
  if (info.plain_keyword && !info.face_line_extras && !has_comment) {
    // The edge count is unused, and OpenMesh reads it into an unsigned int.
    std::string text = "OFF\n" + std::to_string(info.counts[0]) + " " + std::to_string(info.counts[1]) + " 0";
    text.append(info.body, bytes.data() + bytes.size());
    std::replace(text.begin(), text.end(), '\r', '\n');
    text += "\n";
    status = crossCheckWithOpenMesh(text, MeshFileFormat::kOff, name, mesh);
    if (!status.ok()) return status;
  }
  out = std::move(mesh);
  return Status::success();
}

// ---------------------------------------------------------------------------
// OBJ: "v x y z [w | r g b]" and "f a b c ..." where a corner is v, v/vt,
// v//vn or v/vt/vn, 1-based, negative counting back from the last "v" so far.
// Other statements (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) carry nothing
// a wfc::Mesh keeps. A trailing backslash continues a line; '#' starts a comment.

Status readObjText(const std::string& bytes, const std::string& name, Mesh& out, std::string& for_openmesh,
                   bool& repeated_corner) {
  MeshBuilder builder;
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  uint64_t line_number = 0;
  std::string logical;
  std::vector<int64_t> corners, sorted;
  repeated_corner = false;
  for_openmesh.clear();
  while (p < end) {
    // One logical line: physical lines joined where they end in a backslash.
    logical.clear();
    uint64_t first_line = line_number + 1;
    while (p < end) {
      const char* line_end = p;
      while (line_end < end && !isLineBreak(*line_end)) ++line_end;
      ++line_number;
      std::string_view physical(p, size_t(line_end - p));
      p = line_end;
      if (p < end && *p == '\r') ++p;
      if (p < end && *p == '\n') ++p;  // LF, or the LF of CRLF
      size_t last = physical.find_last_not_of(" \t");
      if (last != std::string_view::npos && physical[last] == '\\') {
        logical.append(physical.substr(0, last));
        logical += ' ';
        continue;
      }
      logical.append(physical);
      break;
    }
    size_t hash = logical.find('#');
    if (hash != std::string::npos) logical.resize(hash);
    TextCursor words(logical.data(), logical.data() + logical.size());
    std::string_view keyword;
    if (!words.next(keyword, false)) continue;
    auto where = [first_line] { return "line " + std::to_string(first_line); };
    if (keyword == "v") {
      float xyz[3];
      for (int axis = 0; axis < 3; ++axis) {
        std::string_view token;
        if (!words.next(token, false)) return malformed(name, where() + ": vertex with fewer than 3 coordinates");
        NumberParse parsed = parseFloat(token, xyz[axis]);
        if (parsed == NumberParse::kNonFinite) {
          return invalidMesh(name, where() + ": vertex " + std::to_string(builder.vertexCount()) +
                                       " has a non-finite coordinate " + quoted(token));
        }
        if (parsed != NumberParse::kOk) return malformed(name, where() + ": expected a coordinate, found " + quoted(token));
      }
      builder.addVertex(xyz[0], xyz[1], xyz[2]);
    } else if (keyword == "f") {
      corners.clear();
      std::string_view token;
      while (words.next(token, false)) {
        std::string_view index = token.substr(0, token.find('/'));
        int64_t value = 0;
        if (!parseInteger(index, value)) return malformed(name, where() + ": bad face corner " + quoted(token));
        if (value == 0) return invalidMesh(name, where() + ": face vertex index 0 (OBJ indices start at 1)");
        // Negative indices count back from the vertices read so far.
        value = value < 0 ? int64_t(builder.vertexCount()) + value : value - 1;
        if (value < 0) return invalidMesh(name, where() + ": relative face index " + std::string(index) + " before the first vertex");
        corners.push_back(value);
      }
      if (!repeated_corner) {
        sorted.assign(corners.begin(), corners.end());
        std::sort(sorted.begin(), sorted.end());
        repeated_corner = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
      }
      if (!builder.addPolygon(corners.data(), corners.size(), "line", first_line)) {
        return invalidMesh(name, builder.problem());
      }
    } else {
      continue;
    }
    // Re-spaced: OpenMesh trims only " \t\r\n" and skips a line that then
    // starts with other white space.
    TextCursor again(logical.data(), logical.data() + logical.size());
    std::string_view token;
    const char* separator = "";
    while (again.next(token, false)) {
      for_openmesh += separator;
      for_openmesh += token;
      separator = " ";
    }
    for_openmesh += '\n';
  }
  return builder.finish(name, out);
}

Status readObj(const std::string& bytes, const std::string& name, Mesh& out) {
  std::string for_openmesh;
  bool repeated_corner = false;
  Mesh mesh;
  Status status = readObjText(bytes, name, mesh, for_openmesh, repeated_corner);
  if (!status.ok()) return status;
  // OpenMesh's OBJ reader drops repeated corners from a face, so it cannot
  // read such a file exactly. It gets only the v and f lines: given mtllib it
  // would open files relative to the working directory.
  if (!repeated_corner) {
    status = crossCheckWithOpenMesh(for_openmesh, MeshFileFormat::kObj, name, mesh);
    if (!status.ok()) return status;
  }
  out = std::move(mesh);
  return Status::success();
}

// ---------------------------------------------------------------------------
// STL. Read here only: OpenMesh 9's STL reader welds corners whose
// coordinates differ by at most FLT_MIN (+0 and -0 become one vertex) and
// drops facets whose welded corners coincide, before the importer sees them.
// Corners are welded here exactly when their float bit patterns are equal;
// vertices are numbered in order of first appearance.

class CornerWelder {
 public:
  explicit CornerWelder(MeshBuilder& builder) : builder_(builder) {}

  void reserve(size_t corners) { index_.reserve(corners / 4); }

  int64_t vertex(const float xyz[3]) {
    Key key;
    std::memcpy(key.bits, xyz, sizeof key.bits);
    auto found = index_.find(key);
    if (found != index_.end()) return found->second;
    int64_t index = int64_t(builder_.vertexCount());
    builder_.addVertex(xyz[0], xyz[1], xyz[2]);
    index_.emplace(key, index);
    return index;
  }

 private:
  struct Key {
    uint32_t bits[3];
    bool operator==(const Key& other) const { return std::memcmp(bits, other.bits, sizeof bits) == 0; }
  };
  struct KeyHash {
    size_t operator()(const Key& key) const {
      uint64_t h = 1469598103934665603ull;
      for (uint32_t word : key.bits) h = (h ^ word) * 1099511628211ull;
      return size_t(h ^ (h >> 32));
    }
  };
  MeshBuilder& builder_;
  std::unordered_map<Key, int64_t, KeyHash> index_;
};

Status readStlBinary(const std::string& bytes, const std::string& name, Mesh& out) {
  uint32_t facets = 0;
  std::memcpy(&facets, bytes.data() + 80, 4);  // little-endian hosts only, like the rest of wfc
  MeshBuilder builder;
  builder.reserve(facets / 2, facets);
  CornerWelder welder(builder);
  welder.reserve(size_t(facets) * 3);
  const char* p = bytes.data() + kStlHeaderBytes;
  for (uint32_t f = 0; f < facets; ++f, p += kStlFacetBytes) {
    int64_t corners[3];
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, p + 12 + 12 * c, 12);  // after the facet normal
      if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
        return invalidMesh(name, "facet " + std::to_string(f) + " has a NaN or infinite coordinate");
      }
      corners[c] = welder.vertex(xyz);
    }
    builder.addPolygon(corners, 3, "facet", f);
  }
  return builder.finish(name, out);
}

bool equalsIgnoringCase(std::string_view a, const char* b) {
  size_t n = std::strlen(b);
  if (a.size() != n) return false;
  for (size_t i = 0; i < n; ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
  }
  return true;
}

// ASCII STL: one or more "solid [name] ... endsolid [name]" blocks of
// "facet normal nx ny nz / outer loop / vertex x y z (3 or more) / endloop /
// endfacet". Loops of more than three vertices are fan-triangulated.
Status readStlAscii(const std::string& bytes, const std::string& name, Mesh& out) {
  TextCursor text(bytes.data(), bytes.data() + bytes.size());
  MeshBuilder builder;
  CornerWelder welder(builder);
  welder.reserve(bytes.size() / 40);
  std::string_view token;
  std::vector<int64_t> corners;
  uint64_t facet = 0;
  auto expect = [&](const char* word) {
    return text.next(token, false) && equalsIgnoringCase(token, word);
  };
  auto unexpected = [&](const char* wanted) {
    return malformed(name, text.where() + ": expected '" + wanted + "' in ASCII STL, found " +
                               (text.atEnd(false) ? std::string("end of file") : quoted(token)));
  };
  bool any_solid = false;
  while (!text.atEnd(false)) {
    if (!expect("solid")) return unexpected("solid");
    any_solid = true;
    text.skipRestOfLine();  // the solid's name
    while (true) {
      if (!text.next(token, false)) return unexpected("endsolid");
      if (equalsIgnoringCase(token, "endsolid")) {
        text.skipRestOfLine();
        break;
      }
      if (!equalsIgnoringCase(token, "facet")) return unexpected("facet");
      if (!expect("normal")) return unexpected("normal");
      for (int i = 0; i < 3; ++i) {
        if (!text.next(token, false)) return unexpected("normal component");
      }
      if (!expect("outer")) return unexpected("outer");
      if (!expect("loop")) return unexpected("loop");
      corners.clear();
      while (true) {
        if (!text.next(token, false)) return unexpected("endloop");
        if (equalsIgnoringCase(token, "endloop")) break;
        if (!equalsIgnoringCase(token, "vertex")) return unexpected("vertex");
        float xyz[3];
        for (int axis = 0; axis < 3; ++axis) {
          if (!text.next(token, false)) return unexpected("coordinate");
          NumberParse parsed = parseFloat(token, xyz[axis]);
          if (parsed == NumberParse::kNonFinite) {
            return invalidMesh(name, text.where() + ": facet " + std::to_string(facet) + " has a non-finite coordinate " + quoted(token));
          }
          if (parsed != NumberParse::kOk) return malformed(name, text.where() + ": expected a coordinate, found " + quoted(token));
        }
        corners.push_back(welder.vertex(xyz));
      }
      if (!expect("endfacet")) return unexpected("endfacet");
      if (!builder.addPolygon(corners.data(), corners.size(), "facet", facet)) return invalidMesh(name, builder.problem());
      ++facet;
    }
  }
  if (!any_solid) return malformed(name, "ASCII STL without 'solid'");
  return builder.finish(name, out);
}

Status readStl(const std::string& bytes, const std::string& name, Mesh& out) {
  // Binary exactly when the facet count matches the size: binary headers may
  // begin with "solid" too.
  if (bytes.size() >= kStlHeaderBytes) {
    uint32_t facets = 0;
    std::memcpy(&facets, bytes.data() + 80, 4);
    uint64_t expected = kStlHeaderBytes + uint64_t(facets) * kStlFacetBytes;
    if (expected == bytes.size()) return readStlBinary(bytes, name, out);
    size_t start = 0;
    while (start < bytes.size() && isSpace(bytes[start])) ++start;
    if (bytes.compare(start, 5, "solid") != 0) {
      return malformed(name, "binary STL declares " + std::to_string(facets) + " facets (" + std::to_string(expected) +
                                 " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
    }
    Status ascii = readStlAscii(bytes, name, out);
    if (ascii.code != Error::kMalformedFile) return ascii;
    return malformed(name, "neither binary STL (" + std::to_string(facets) + " facets need " + std::to_string(expected) +
                               " bytes, the file has " + std::to_string(bytes.size()) + ") nor ASCII STL (" +
                               ascii.message.substr(name.size() + 2) + ")");
  }
  return readStlAscii(bytes, name, out);
}

// ---------------------------------------------------------------------------
// Writing.

Status checkWritable(const Mesh& mesh) {
  if (mesh.positions.size() % 3 != 0 || mesh.triangles.size() % 3 != 0) {
    return Status::failure(Error::kInvalidMesh, "mesh arrays are not multiples of 3");
  }
  if (mesh.vertexCount() > size_t(std::numeric_limits<int>::max()) ||
      mesh.triangleCount() > size_t(std::numeric_limits<int>::max())) {
    return Status::failure(Error::kUnrepresentable, "mesh too large for OpenMesh's writers (int indices)");
  }
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!std::isfinite(mesh.positions[i])) {
      return Status::failure(Error::kInvalidMesh, "vertex " + std::to_string(i / 3) + " has a NaN or infinite coordinate");
    }
  }
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (mesh.triangles[i] >= mesh.vertexCount()) {
      return Status::failure(Error::kInvalidMesh, "triangle " + std::to_string(i / 3) + ": vertex index " +
                                                      std::to_string(mesh.triangles[i]) + " out of range");
    }
  }
  return Status::success();
}

}  // namespace

bool meshFileFormatFromPath(const std::string& path, MeshFileFormat& format) {
  size_t slash = path.find_last_of("/\\");
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return false;
  std::string extension = path.substr(dot + 1);
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension == "ply") format = MeshFileFormat::kPly;
  else if (extension == "obj") format = MeshFileFormat::kObj;
  else if (extension == "off") format = MeshFileFormat::kOff;
  else if (extension == "stl") format = MeshFileFormat::kStl;
  else return false;
  return true;
}

Status readMesh(const std::string& bytes, MeshFileFormat format, const std::string& name, Mesh& out) {
  out = Mesh();
  if (bytes.empty()) return malformed(name, "empty file");
  Mesh mesh;
  Status status;
  switch (format) {
    case MeshFileFormat::kPly: status = readPly(bytes, name, mesh); break;
    case MeshFileFormat::kObj: status = readObj(bytes, name, mesh); break;
    case MeshFileFormat::kOff: status = readOff(bytes, name, mesh); break;
    case MeshFileFormat::kStl: status = readStl(bytes, name, mesh); break;
  }
  if (status.ok()) out = std::move(mesh);
  return status;
}

Status readMeshFile(const std::string& path, Mesh& out) {
  out = Mesh();
  MeshFileFormat format;
  if (!meshFileFormatFromPath(path, format)) {
    return Status::failure(Error::kUnsupportedFileFormat,
                           path + ": unknown mesh file extension (expected .ply, .obj, .off or .stl)");
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return Status::failure(Error::kIoError, path + ": cannot open: " + std::strerror(errno));
  std::string bytes;
  char buffer[1 << 16];
  size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0) bytes.append(buffer, got);
  bool failed = std::ferror(file) != 0;
  int error = errno;
  std::fclose(file);
  if (failed) return Status::failure(Error::kIoError, path + ": cannot read: " + std::strerror(error));
  return readMesh(bytes, format, path, out);
}

Status writeMesh(const Mesh& mesh, MeshFileFormat format, std::string& bytes) {
  bytes.clear();
  Status status = checkWritable(mesh);
  if (!status.ok()) return status;
  ArrayExporter exporter(mesh);
  std::ostringstream stream(std::ios::out | std::ios::binary);
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Default;
  const char* extension = ".ply";
  switch (format) {
    case MeshFileFormat::kPly: extension = ".ply"; options += OpenMesh::IO::Options::Binary; options += OpenMesh::IO::Options::LSB; break;
    case MeshFileFormat::kObj: extension = ".obj"; break;
    case MeshFileFormat::kOff: extension = ".off"; break;
    case MeshFileFormat::kStl: extension = ".stl"; options += OpenMesh::IO::Options::Binary; break;
  }
  bool written = false;
  {
    OpenMeshCall call;
    written = OpenMesh::IO::IOManager().write(stream, extension, exporter, options, kFloatDigits);
  }
  if (!written || !stream) {
    return Status::failure(Error::kIoError, std::string("OpenMesh's ") + formatName(format) + " writer failed");
  }
  bytes = stream.str();
  return Status::success();
}

}  // namespace wfc
