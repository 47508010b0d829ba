// wfc's mesh-file readers against an independent one, OpenMesh 9's: on every
// fixture below, on what wfc's writers write, and on every mesh file of the
// folder WFC_TEST_CORPUS names (when set: the benchmark corpus, say), the two
// readings must be the same mesh bit for bit wherever OpenMesh can read the
// file exactly. OpenMesh is known to read a file differently when:
//   - PLY: faces come as tristrips; a list other than the face list is
//     skipped (it skips lists as scalars); in binary, x y z nx ny nz u v s t
//     are not floats or the face indices are not integers; a property name
//     is a type name; a skipped value is not finite;
//   - OFF: the keyword is not plain "OFF", there are comments, or a face
//     line carries values after its indices (it reads face colours only
//     after COFF);
//   - OBJ: a face repeats a corner (it removes repeated corners);
//   - STL: always (it welds corners within an epsilon): not compared.
// Those files are read by wfc's parser only; the conditions are why it
// exists (wfc/mesh_io.h).
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/IOInstances.hh>
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "ply_header.h"
#include "test_meshes.h"
#include "text_cursor.h"
#include "wfc/mesh_io.h"
#include "wfc/wfc.h"

namespace {

namespace fs = std::filesystem;
using wfc::Mesh;
using wfc::MeshFileFormat;
using wfc::detail::PlyElement;
using wfc::detail::PlyFormat;
using wfc::detail::PlyHeader;
using wfc::detail::PlyLayout;
using wfc::detail::PlyProperty;
using wfc::detail::PlyType;
using wfc::detail::plyTypeFromName;
using wfc::detail::plyTypeIsFloat;
using wfc::detail::plyTypeName;
using wfc::detail::plyTypeSize;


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



// Receives what an OpenMesh reader parsed into plain arrays, fan-triangulating
// polygons as wfc's loader does. Keeps every face as given (no halfedge
// structure, so nothing is "complex" or refused).
class ArrayImporter : public OpenMesh::IO::BaseImporter {
 public:
  using VertexHandle = OpenMesh::VertexHandle;
  using FaceHandle = OpenMesh::FaceHandle;
  using HalfedgeHandle = OpenMesh::HalfedgeHandle;
  using EdgeHandle = OpenMesh::EdgeHandle;
  using StatusInfo = OpenMesh::Attributes::StatusInfo;

  const wfc::Mesh& mesh() const { return mesh_; }
  bool valid() const { return valid_; }

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
    mesh_.positions.insert(mesh_.positions.end(), {p[0], p[1], p[2]});
    return VertexHandle(int(mesh_.vertexCount() - 1));
  }
  VertexHandle add_vertex() override { return add_vertex(OpenMesh::Vec3f(0, 0, 0)); }
  void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override {
    if (vh.is_valid() && size_t(vh.idx()) < mesh_.vertexCount())
      for (int d = 0; d < 3; ++d) mesh_.positions[3 * size_t(vh.idx()) + d] = p[d];
  }
  FaceHandle add_face(const VHandles& corners) override {
    ++polygons_;
    if (corners.size() < 3) valid_ = false;
    for (const VertexHandle& vh : corners) valid_ = valid_ && vh.is_valid();
    for (size_t i = 1; valid_ && i + 1 < corners.size(); ++i)
      mesh_.triangles.insert(mesh_.triangles.end(), {uint32_t(corners[0].idx()), uint32_t(corners[i].idx()),
                                                     uint32_t(corners[i + 1].idx())});
    return FaceHandle(int(polygons_ - 1));
  }
  size_t n_vertices() const override { return mesh_.vertexCount(); }
  size_t n_faces() const override { return polygons_; }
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
  wfc::Mesh mesh_;
  size_t polygons_ = 0;
  bool valid_ = true;
};



// OpenMesh's reading of bytes given with a file extension; false when it
// refuses them.
bool readWithOpenMesh(const std::string& bytes, const char* extension, Mesh& out) {
  ArrayImporter importer;
  bool read_ok = false;
  {
    OpenMeshCall call;
    std::istringstream in(bytes, std::ios::in | std::ios::binary);
    OpenMesh::IO::Options options = OpenMesh::IO::Options::Default;
    read_ok = OpenMesh::IO::IOManager().read(in, extension, importer, options);
  }
  out = importer.mesh();
  return read_ok && importer.valid();
}

// OpenMesh reads PLY exactly when: faces come as a "face"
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

// The OBJ file OpenMesh is given: only the v and f lines (given mtllib it
// would open files relative to the working directory), re-spaced (it trims
// only " \t\r\n" and skips a line that then starts with other white
// space), continuation lines joined. Empty when a face repeats a corner.
std::string objForOpenMesh(const std::string& bytes) {
  std::string out, logical;
  std::istringstream in(bytes);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t last = line.find_last_not_of(" \t");
    if (last != std::string::npos && line[last] == '\\') {
      logical += line.substr(0, last) + " ";
      continue;
    }
    logical += line;
    const size_t hash = logical.find('#');
    if (hash != std::string::npos) logical.resize(hash);
    std::istringstream words(logical);
    std::vector<std::string> tokens((std::istream_iterator<std::string>(words)), std::istream_iterator<std::string>());
    logical.clear();
    if (tokens.empty() || (tokens[0] != "v" && tokens[0] != "f")) continue;
    if (tokens[0] == "f") {
      std::vector<std::string> corners;
      for (size_t i = 1; i < tokens.size(); ++i) corners.push_back(tokens[i].substr(0, tokens[i].find('/')));
      std::sort(corners.begin(), corners.end());
      if (std::adjacent_find(corners.begin(), corners.end()) != corners.end()) return "";
    }
    for (size_t i = 0; i < tokens.size(); ++i) out += (i ? " " : "") + tokens[i];
    out += '\n';
  }
  return out;
}

// The OFF file OpenMesh is given: the counts on their own line (it reads the
// edge count into an unsigned int, so that is 0), LF line ends. Empty when it
// cannot read the file exactly: another keyword, comments, or values after a
// face's indices.
std::string offForOpenMesh(const std::string& bytes, const Mesh& ours) {
  if (bytes.find('#') != std::string::npos) return "";
  std::string text = bytes;
  std::replace(text.begin(), text.end(), '\r', '\n');
  std::istringstream in(text);
  std::string keyword;
  uint64_t v = 0, f = 0, e = 0;
  if (!(in >> keyword >> v >> f >> e) || keyword != "OFF") return "";
  std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The last f non-empty lines are the faces: each holds its count and indices only.
  std::vector<std::string> lines;
  std::istringstream body(rest);
  for (std::string line; std::getline(body, line);)
    if (line.find_first_not_of(" \t") != std::string::npos) lines.push_back(line);
  if (lines.size() < f) return "";
  for (size_t k = lines.size() - f; k < lines.size(); ++k) {
    std::istringstream words(lines[k]);
    size_t n = 0, tokens = 0;
    std::string token;
    words >> n;
    while (words >> token) ++tokens;
    if (tokens != n) return "";
  }
  (void)ours;
  return "OFF\n" + std::to_string(v) + " " + std::to_string(f) + " 0" + rest + "\n";
}

// The normalized bytes OpenMesh reads exactly, with the extension to read
// them as; empty when it cannot.
std::string forOpenMesh(const std::string& bytes, MeshFileFormat format, const Mesh& ours, const char*& extension) {
  switch (format) {
    case MeshFileFormat::kObj:
      extension = ".obj";
      return objForOpenMesh(bytes);
    case MeshFileFormat::kOff:
      extension = ".off";
      return offForOpenMesh(bytes, ours);
    case MeshFileFormat::kPly: {
      extension = ".ply";
      PlyHeader header;
      PlyLayout layout;
      if (!wfc::detail::parsePlyHeader(bytes, "ply", header).ok()) return "";
      if (!wfc::detail::plyLayout(header, "ply", bytes.size() - header.body_offset, layout).ok()) return "";
      if (!plyOpenMeshReadsExactly(header, layout)) return "";
      // A non-finite value in a skipped ASCII property fails OpenMesh's operator>>.
      if (header.format == PlyFormat::kAscii) {
        std::string body = bytes.substr(header.body_offset);
        for (char& c : body) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (body.find("nan") != std::string::npos || body.find("inf") != std::string::npos) return "";
      }
      return plyForOpenMesh(bytes, header, layout);
    }
    case MeshFileFormat::kStl:
    case MeshFileFormat::kGltf:  // OpenMesh reads no glTF
    case MeshFileFormat::kGlb:
      return "";
  }
  return "";
}

// 1 when both readers read the file and agree, 0 when OpenMesh cannot read
// it exactly (not compared); a test failure when they disagree.
int expectSameReading(const std::string& bytes, MeshFileFormat format, const std::string& name) {
  Mesh ours;
  const wfc::Status st = wfc::readMesh(bytes, format, name, ours);
  if (!st.ok()) return 0;  // refused files are the other tests' business
  const char* extension = "";
  const std::string normalized = forOpenMesh(bytes, format, ours, extension);
  if (normalized.empty()) return 0;
  Mesh theirs;
  EXPECT_TRUE(readWithOpenMesh(normalized, extension, theirs)) << name << ": OpenMesh refuses what wfc read";
  EXPECT_EQ(theirs.triangles, ours.triangles) << name;
  EXPECT_EQ(theirs.positions.size(), ours.positions.size()) << name;
  if (theirs.positions.size() == ours.positions.size() && !ours.positions.empty()) {
    EXPECT_EQ(std::memcmp(theirs.positions.data(), ours.positions.data(), ours.positions.size() * sizeof(float)), 0)
        << name << ": positions differ";
  }
  return 1;
}

const char* const kFixtures[][2] = {
    {"obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n"},
    {"obj", "# comment\r\nmtllib missing.mtl\r\no thing\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0 0.5 0.5 0.5\r\nv 0 1 0\r\n"
            "vt 0 0\r\nvn 0 0 1\r\nv 2 0 \\\r\n 0\r\nf 1/1 2/1 3/1 4/1\r\nf -5//1 -4//1 -1//1\r\nf 1 2 3\r\n"},
    {"obj", "v 1e-3 -2.5E+2 3\nv 0.1 0.2 0.3\nv 7 8 9\nv 4 5 6\nf 1 2 3 4\nf 4 3 2\n"},
    {"ply", "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"},
    {"ply", "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\nproperty double x\nproperty double y\n"
            "property double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
            "element face 2\nproperty list uchar uint vertex_indices\nend_header\n"
            "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 9 9 9\n4 0 1 2 3\n3 3 2 0\n"},
    {"off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"},
    {"off", "OFF\r\n4 2 5\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n4 0 1 2 3\r\n3 0 2 3\r\n"},
};

MeshFileFormat formatOf(const std::string& extension) {
  MeshFileFormat format = MeshFileFormat::kPly;
  EXPECT_TRUE(wfc::meshFileFormatFromPath("x." + extension, format)) << extension;
  return format;
}

TEST(OpenMeshReference, fixturesReadTheSameAsOpenMeshReadsThem) {
  int compared = 0;
  for (const auto& fixture : kFixtures)
    compared += expectSameReading(fixture[1], formatOf(fixture[0]), std::string("fixture.") + fixture[0]);
  EXPECT_EQ(compared, int(std::size(kFixtures)));
}

TEST(OpenMeshReference, whatWfcWritesOpenMeshReadsTheSame) {
  int compared = 0;
  for (const char* name : {"icosphere2", "mobius_strip", "duplicate_faces", "tetrahedra_union"}) {
    const Mesh mesh = wfc_test::testMesh(name).mesh;
    for (MeshFileFormat format : {MeshFileFormat::kPly, MeshFileFormat::kObj, MeshFileFormat::kOff}) {
      std::string bytes;
      ASSERT_TRUE(wfc::writeMesh(mesh, format, bytes).ok()) << name;
      compared += expectSameReading(bytes, format, name);
    }
  }
  EXPECT_EQ(compared, 12);
}

// WFC_TEST_CORPUS=DIR: every mesh file there (the benchmark corpus, say).
TEST(OpenMeshReference, corpusFolderReadsTheSameAsOpenMeshReadsIt) {
  const char* dir = std::getenv("WFC_TEST_CORPUS");
  if (!dir || !*dir) GTEST_SKIP() << "set WFC_TEST_CORPUS to a folder of mesh files";
  int files = 0, compared = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    MeshFileFormat format;
    if (!e.is_regular_file() || !wfc::meshFileFormatFromPath(e.path().string(), format)) continue;
    std::ifstream in(e.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ++files;
    compared += expectSameReading(bytes, format, e.path().filename().string());
  }
  std::printf("OpenMesh reference: %d files, %d compared\n", files, compared);
  EXPECT_GT(files, 0);
}

}  // namespace
