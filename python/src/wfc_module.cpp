// wfc._wfc: the nanobind extension under the Python package wfc.
//
// A thin layer over the C++ API (wfc/wfc.h, wfc/verify.h, wfc/mesh_io.h). The
// package's Python code (wfc/__init__.py) checks shapes and dtypes and turns
// keyword arguments into the flat arguments here; this file does the work that
// must not hold the GIL: copying numpy arrays of any strides and of the few
// dtypes it takes into a wfc::Mesh, encoding, decoding, parsing mesh files.
// Decoded arrays are handed to numpy without a copy (the vectors' memory is
// owned by a capsule).
//
// Vertex attributes cross as lists of (name, kind, values): the name as bytes
// (free text in the stream, not always UTF-8: the Python side decodes it),
// the kind as wfc::AttributeKind's value going in and its name coming out,
// the values as an (n, k) array of one of the seven component types going in
// and an (n, k) array, (n,) when k is 1, of the attribute's type coming out.
//
// A failed wfc::Status is thrown as CodecError and raised in Python as the
// WfcError subclass of its stable name (wfc/_errors.py builds the instance).
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "wfc/gltf_compression.h"
#include "wfc/mesh_io.h"
#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace nb = nanobind;

namespace {

struct CodecError : std::exception {
  wfc::Status status;
  explicit CodecError(wfc::Status s) : status(std::move(s)) {}
  const char* what() const noexcept override { return status.message.c_str(); }
};

void throwIfFailed(const wfc::Status& st) {
  if (!st.ok()) throw CodecError(st);
}

// Any dtype, shape and strides: the Python side has checked the shape and
// converted other dtypes to one of those handled below.
using AnyArray = nb::ndarray<nb::ro, nb::device::cpu>;
using Bytes = nb::ndarray<nb::ro, uint8_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

template <typename T>
const T* elementAt(const AnyArray& a, size_t i, size_t j) {
  const T* base = static_cast<const T*>(a.data());
  return base + int64_t(i) * a.stride(0) + int64_t(j) * a.stride(1);
}

template <typename T>
void copyPositions(const AnyArray& a, std::vector<float>& out) {
  const size_t n = a.shape(0);
  out.resize(n * 3);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < 3; ++j) out[3 * i + j] = float(*elementAt<T>(a, i, j));
}

// Says which coordinate is not a finite float32, and why (the codec would
// only say "non-finite").
wfc::Status checkFinite(const AnyArray& a, const std::vector<float>& positions) {
  for (size_t k = 0; k < positions.size(); ++k) {
    if (std::isfinite(positions[k])) continue;
    const size_t i = k / 3, j = k % 3;
    double source = a.dtype() == nb::dtype<double>() ? *elementAt<double>(a, i, j) : double(positions[k]);
    std::string what = std::isnan(source)   ? "is NaN"
                       : std::isinf(source) ? "is infinite"
                                            : "does not fit a float32 (" + std::to_string(source) + ")";
    return wfc::Status::failure(wfc::Error::kInvalidMesh,
                                "vertices[" + std::to_string(i) + ", " + std::to_string(j) + "] " + what);
  }
  return wfc::Status::success();
}

template <typename T>
wfc::Status copyFaces(const AnyArray& a, std::vector<uint32_t>& out) {
  const size_t m = a.shape(0);
  out.resize(m * 3);
  bool out_of_range = false;
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < 3; ++j) {
      T v = *elementAt<T>(a, i, j);
      if constexpr (std::is_signed_v<T>) out_of_range |= v < 0;
      if constexpr (sizeof(T) > 4) out_of_range |= uint64_t(v) > UINT32_MAX;
      out[3 * i + j] = uint32_t(v);
    }
  if (!out_of_range) return wfc::Status::success();
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < 3; ++j) {
      T v = *elementAt<T>(a, i, j);
      bool bad = false;
      if constexpr (std::is_signed_v<T>) bad |= v < 0;
      if constexpr (sizeof(T) > 4) bad |= uint64_t(v) > UINT32_MAX;
      if (bad)
        return wfc::Status::failure(wfc::Error::kInvalidMesh, "faces[" + std::to_string(i) + ", " + std::to_string(j) +
                                                                  "] = " + std::to_string(v) + " is not a vertex index");
    }
  return wfc::Status::success();
}

// Called without the GIL: the arrays stay alive as arguments of the call.
wfc::Status toMesh(const AnyArray& vertices, const AnyArray& faces, wfc::Mesh& mesh) {
  if (vertices.dtype() == nb::dtype<float>()) copyPositions<float>(vertices, mesh.positions);
  else if (vertices.dtype() == nb::dtype<double>()) copyPositions<double>(vertices, mesh.positions);
  else return wfc::Status::failure(wfc::Error::kInvalidArgument, "vertices: float32 or float64 expected");
  wfc::Status st = checkFinite(vertices, mesh.positions);
  if (!st.ok()) return st;
  const auto dt = faces.dtype();
  if (dt == nb::dtype<uint32_t>()) return copyFaces<uint32_t>(faces, mesh.triangles);
  if (dt == nb::dtype<int32_t>()) return copyFaces<int32_t>(faces, mesh.triangles);
  if (dt == nb::dtype<int64_t>()) return copyFaces<int64_t>(faces, mesh.triangles);
  if (dt == nb::dtype<uint64_t>()) return copyFaces<uint64_t>(faces, mesh.triangles);
  return wfc::Status::failure(wfc::Error::kInvalidArgument, "faces: int32, int64, uint32 or uint64 expected");
}

// The component type of a dtype, or false for the dtypes the format has no
// type for (the Python side converts those first).
bool attributeTypeOf(const nb::dlpack::dtype& dt, wfc::AttributeType& type) {
  if (dt == nb::dtype<float>()) type = wfc::AttributeType::kFloat32;
  else if (dt == nb::dtype<int8_t>()) type = wfc::AttributeType::kInt8;
  else if (dt == nb::dtype<uint8_t>()) type = wfc::AttributeType::kUint8;
  else if (dt == nb::dtype<int16_t>()) type = wfc::AttributeType::kInt16;
  else if (dt == nb::dtype<uint16_t>()) type = wfc::AttributeType::kUint16;
  else if (dt == nb::dtype<int32_t>()) type = wfc::AttributeType::kInt32;
  else if (dt == nb::dtype<uint32_t>()) type = wfc::AttributeType::kUint32;
  else return false;
  return true;
}

template <typename T>
void copyValues(const AnyArray& a, std::vector<uint8_t>& out) {
  const size_t n = a.shape(0), k = a.shape(1);
  out.resize(n * k * sizeof(T));
  T* dst = reinterpret_cast<T*>(out.data());
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < k; ++j) dst[k * i + j] = *elementAt<T>(a, i, j);
}

// (name, kind, values): what the Python side passes per attribute.
using AttributeIn = std::tuple<nb::bytes, int, AnyArray>;

// The attributes without their values, with the GIL held (the names are
// Python objects). Shapes and kinds were checked on the Python side; the
// counts and the kind's rules are the codec's to check.
std::vector<wfc::VertexAttribute> attributeHeaders(const std::vector<AttributeIn>& in) {
  std::vector<wfc::VertexAttribute> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    const AnyArray& a = std::get<2>(in[i]);
    wfc::VertexAttribute& attr = out[i];
    attr.name.assign(std::get<0>(in[i]).c_str(), std::get<0>(in[i]).size());
    attr.kind = wfc::AttributeKind(std::get<1>(in[i]));
    if (a.ndim() != 2 || !attributeTypeOf(a.dtype(), attr.type))
      throw CodecError(wfc::Status::failure(
          wfc::Error::kInvalidArgument, "attribute '" + attr.name + "': an (n, k) array of a component type expected"));
    attr.components = uint32_t(a.shape(1));
  }
  return out;
}

// The values, without the GIL (the arrays stay alive as the call's arguments
// and are only read).
void copyAttributeValues(const std::vector<AttributeIn>& in, std::vector<wfc::VertexAttribute>& attributes) {
  for (size_t i = 0; i < in.size(); ++i) {
    const AnyArray& a = std::get<2>(in[i]);
    wfc::VertexAttribute& attr = attributes[i];
    switch (attr.type) {
      case wfc::AttributeType::kFloat32: copyValues<float>(a, attr.data); break;
      case wfc::AttributeType::kInt8: copyValues<int8_t>(a, attr.data); break;
      case wfc::AttributeType::kUint8: copyValues<uint8_t>(a, attr.data); break;
      case wfc::AttributeType::kInt16: copyValues<int16_t>(a, attr.data); break;
      case wfc::AttributeType::kUint16: copyValues<uint16_t>(a, attr.data); break;
      case wfc::AttributeType::kInt32: copyValues<int32_t>(a, attr.data); break;
      case wfc::AttributeType::kUint32: copyValues<uint32_t>(a, attr.data); break;
    }
  }
}

void checkShape(const AnyArray& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3) throw nb::value_error((std::string(name) + ": shape (n, 3) expected").c_str());
}

// A vector's memory handed to numpy as an (n, 3) array, without a copy.
template <typename T>
nb::ndarray<nb::numpy, T, nb::shape<-1, 3>> toNumpy(std::vector<T>&& values) {
  auto* owned = new std::vector<T>(std::move(values));
  if (owned->empty()) owned->reserve(3);  // a non-null data pointer for (0, 3)
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  size_t shape[2] = {owned->size() / 3, 3};
  return nb::ndarray<nb::numpy, T, nb::shape<-1, 3>>(owned->data(), 2, shape, owner);
}

// An attribute's bytes handed to numpy as an (n, k) array of T, (n,) when k is
// 1, without a copy.
template <typename T>
nb::object attributeToNumpy(std::vector<uint8_t>&& bytes, size_t n, size_t k) {
  auto* owned = new std::vector<uint8_t>(std::move(bytes));
  if (owned->empty()) owned->reserve(16);  // a non-null data pointer for (0, k)
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<uint8_t>*>(p); });
  size_t shape[2] = {n, k};
  return nb::cast(nb::ndarray<nb::numpy, T>(owned->data(), k == 1 ? 1 : 2, shape, owner));
}

nb::object attributeValues(wfc::VertexAttribute&& a, size_t n) {
  const size_t k = a.components;
  switch (a.type) {
    case wfc::AttributeType::kFloat32: return attributeToNumpy<float>(std::move(a.data), n, k);
    case wfc::AttributeType::kInt8: return attributeToNumpy<int8_t>(std::move(a.data), n, k);
    case wfc::AttributeType::kUint8: return attributeToNumpy<uint8_t>(std::move(a.data), n, k);
    case wfc::AttributeType::kInt16: return attributeToNumpy<int16_t>(std::move(a.data), n, k);
    case wfc::AttributeType::kUint16: return attributeToNumpy<uint16_t>(std::move(a.data), n, k);
    case wfc::AttributeType::kInt32: return attributeToNumpy<int32_t>(std::move(a.data), n, k);
    case wfc::AttributeType::kUint32: return attributeToNumpy<uint32_t>(std::move(a.data), n, k);
  }
  throw CodecError(wfc::Status::failure(wfc::Error::kCorruptStream, "attribute '" + a.name + "': unknown type"));
}

// (vertices, faces, [(name bytes, kind name, values), ...]).
nb::tuple meshToPython(wfc::Mesh&& mesh) {
  const size_t n = mesh.vertexCount();
  nb::list attributes;
  for (wfc::VertexAttribute& a : mesh.attributes)
    attributes.append(nb::make_tuple(nb::bytes(a.name.data(), a.name.size()), wfc::attributeKindName(a.kind),
                                     attributeValues(std::move(a), n)));
  return nb::make_tuple(toNumpy(std::move(mesh.positions)), toNumpy(std::move(mesh.triangles)), attributes);
}

wfc::Reconstruction reconstructionOf(const std::string& name) {
  if (name == "propagate") return wfc::Reconstruction::kPropagate;
  if (name == "paper") return wfc::Reconstruction::kPaper;
  throw CodecError(wfc::Status::failure(wfc::Error::kInvalidArgument,
                                        "reconstruction must be 'propagate' or 'paper', got '" + name + "'"));
}

const char* reconstructionName(wfc::Reconstruction r) {
  return r == wfc::Reconstruction::kPaper ? "paper" : "propagate";
}

// normal_bits, texcoord_bits, color_bits, generic_bits as the Python side
// resolved them (lossless sets the defaults to 0 there, as --lossless does).
using AttributeBits = std::tuple<int, int, int, int>;

// The EncodeOptions the CLI builds from the same settings (codec/cli/main.cpp,
// parseEncodeOptions): --grid X,Y,Z,STEP stores float(X), float(Y), float(Z)
// and the double STEP.

wfc::EncodeOptions encodeOptions(int quantization_bits, int level, bool keep_order, bool lossless, bool has_grid,
                                 double gx, double gy, double gz, double gstep, const std::string& reconstruction,
                                 const AttributeBits& bits) {
  wfc::EncodeOptions o;
  std::tie(o.normal_bits, o.texcoord_bits, o.color_bits, o.generic_bits) = bits;
  o.quantization_bits = quantization_bits;
  o.level = level;
  o.keep_order = keep_order;
  o.lossless_positions = lossless;
  o.reconstruction = reconstructionOf(reconstruction);
  if (has_grid) {
    o.explicit_grid = true;
    o.grid_origin[0] = float(gx);
    o.grid_origin[1] = float(gy);
    o.grid_origin[2] = float(gz);
    o.grid_step = gstep;
  }
  return o;
}

// weld: merge the copies of each vertex first (wfc::weldVertices), as the
// CLI's --weld does before it encodes.
nb::bytes encode(const AnyArray& vertices, const AnyArray& faces, const std::vector<AttributeIn>& attributes,
                 int quantization_bits, int level, bool keep_order, bool lossless, bool has_grid, double gx, double gy,
                 double gz, double gstep, const std::string& reconstruction, const AttributeBits& bits, bool weld) {
  checkShape(vertices, "vertices");
  checkShape(faces, "faces");
  const wfc::EncodeOptions options = encodeOptions(quantization_bits, level, keep_order, lossless, has_grid, gx, gy,
                                                   gz, gstep, reconstruction, bits);
  std::vector<uint8_t> out;
  wfc::Status st;
  wfc::Mesh mesh;
  mesh.attributes = attributeHeaders(attributes);
  {
    nb::gil_scoped_release release;
    copyAttributeValues(attributes, mesh.attributes);
    st = toMesh(vertices, faces, mesh);
    if (st.ok() && weld) st = wfc::weldVertices(mesh);
    if (st.ok()) st = wfc::encode(mesh, options, out);
  }
  throwIfFailed(st);
  return nb::bytes(reinterpret_cast<const char*>(out.data()), out.size());
}

nb::tuple decode(const Bytes& data, uint64_t max_vertices, uint64_t max_triangles, uint64_t max_edges,
                 uint64_t max_memory_bytes, uint64_t max_candidates, uint64_t max_work) {
  wfc::DecodeLimits limits;
  limits.max_vertices = max_vertices;
  limits.max_triangles = max_triangles;
  limits.max_edges = max_edges;
  limits.max_memory_bytes = max_memory_bytes;
  limits.max_candidates = max_candidates;
  limits.max_work = max_work;
  wfc::Mesh mesh;
  wfc::Status st;
  {
    nb::gil_scoped_release release;
    st = wfc::decode(data.data(), data.shape(0), limits, mesh);
  }
  throwIfFailed(st);
  return meshToPython(std::move(mesh));
}

nb::tuple defaultLimits() {
  wfc::DecodeLimits l;
  return nb::make_tuple(l.max_vertices, l.max_triangles, l.max_edges, l.max_memory_bytes, l.max_candidates,
                        l.max_work);
}

nb::dict readInfo(const Bytes& data) {
  wfc::StreamInfo info;
  throwIfFailed(wfc::readInfo(data.data(), data.shape(0), info));
  nb::dict d;
  d["format_version"] = info.format_version;
  d["keep_order"] = info.keep_order;
  d["lossless"] = info.lossless_positions;
  d["quantization_bits"] = info.quantization_bits;
  d["reconstruction"] = reconstructionName(info.reconstruction);
  d["vertex_count"] = info.vertex_count;
  d["triangle_count"] = info.triangle_count;
  d["edge_count"] = info.edge_count;
  d["correction_count"] = info.correction_count;
  d["grid_origin"] = nb::make_tuple(info.grid_origin[0], info.grid_origin[1], info.grid_origin[2]);
  d["grid_step"] = info.grid_step;
  d["header_bytes"] = info.header_bytes;
  d["total_bytes"] = info.total_bytes;
  nb::list streams;
  for (int s = 0; s < wfc::StreamInfo::kStreamCount; ++s)
    streams.append(nb::make_tuple(info.stream_names[s], info.stored_bytes[s], info.raw_bytes[s]));
  d["streams"] = streams;
  nb::list attributes;
  for (const wfc::StreamInfo::Attribute& a : info.attributes)
    attributes.append(nb::make_tuple(nb::bytes(a.name.data(), a.name.size()), wfc::attributeKindName(a.kind),
                                     wfc::attributeTypeName(a.type), a.components, a.coding, a.bits, a.bytes));
  d["attributes"] = attributes;
  return d;
}

nb::dict analyze(const AnyArray& vertices, const AnyArray& faces, int quantization_bits, bool lossless, bool has_grid,
                 double gx, double gy, double gz, double gstep, const std::string& reconstruction) {
  checkShape(vertices, "vertices");
  checkShape(faces, "faces");
  const wfc::EncodeOptions options =
      encodeOptions(quantization_bits, 7, false, lossless, has_grid, gx, gy, gz, gstep, reconstruction, {8, 10, 8, 8});
  wfc::EncodeReport r;
  wfc::Status st;
  uint64_t nv = 0, nt = 0;
  {
    nb::gil_scoped_release release;
    wfc::Mesh mesh;
    st = toMesh(vertices, faces, mesh);
    nv = mesh.vertexCount();
    nt = mesh.triangleCount();
    if (st.ok()) st = wfc::analyze(mesh, options, r);
  }
  throwIfFailed(st);
  // The keys and counts of `wfc check --json` (codec/cli/main.cpp, runCheck).
  const uint64_t corrections = r.false_accepted + r.added_from_candidates + r.added_explicit;
  nb::dict d;
  d["reconstruction"] = reconstructionName(r.reconstruction);
  d["vertices"] = nv;
  d["triangles"] = nt;
  d["candidates"] = r.candidate_triangles;
  d["accepted_stage1"] = r.accepted_per_stage[0];
  d["accepted_stage2"] = r.accepted_per_stage[1];
  d["accepted_stage3"] = r.accepted_per_stage[2];
  d["rejected_stage4"] = r.accepted_per_stage[3];
  d["left_undecided"] = r.left_undecided;
  d["open_border_vertices"] = r.open_border_vertices;
  d["decisions"] = r.decisions;
  d["listed_edges"] = r.listed_edges;
  d["false_accepted"] = r.false_accepted;
  d["faces_missed"] = r.faces_missed;
  d["duplicate_copies"] = r.duplicate_copies;
  d["removed"] = r.false_accepted;
  d["added"] = r.added_from_candidates;
  d["explicit"] = r.added_explicit;
  d["corrections"] = corrections;
  d["winding_exceptions"] = r.winding_exceptions;
  d["determined"] = corrections == 0 && r.decisions == 0;
  d["seconds"] = r.reconstruction_seconds;
  return d;
}

// Raises InvalidMesh with the first difference; returns the largest position
// error and the grid step (0 when lossless).
std::pair<double, double> verify(const AnyArray& vertices, const AnyArray& faces,
                                 const std::vector<AttributeIn>& attributes, const AnyArray& decoded_vertices,
                                 const AnyArray& decoded_faces, const std::vector<AttributeIn>& decoded_attributes,
                                 int quantization_bits, bool keep_order, bool lossless, bool has_grid, double gx,
                                 double gy, double gz, double gstep, const AttributeBits& bits) {
  for (const auto* a : {&vertices, &faces, &decoded_vertices, &decoded_faces}) checkShape(*a, "mesh arrays");
  const wfc::EncodeOptions options =
      encodeOptions(quantization_bits, 7, keep_order, lossless, has_grid, gx, gy, gz, gstep, "propagate", bits);
  wfc::Status st;
  double max_error = 0, step = 0;
  wfc::Mesh input, decoded;
  input.attributes = attributeHeaders(attributes);
  decoded.attributes = attributeHeaders(decoded_attributes);
  {
    nb::gil_scoped_release release;
    copyAttributeValues(attributes, input.attributes);
    copyAttributeValues(decoded_attributes, decoded.attributes);
    st = toMesh(vertices, faces, input);
    if (st.ok()) st = toMesh(decoded_vertices, decoded_faces, decoded);
    if (st.ok()) st = wfc::verifyDecoded(input, options, decoded);
    if (st.ok()) {
      max_error = wfc::maxPositionError(input, options, decoded);
      step = wfc::gridStep(input, options);
    }
  }
  throwIfFailed(st);
  return {max_error, step};
}

wfc::MeshFileFormat formatOf(const std::string& name) {
  wfc::MeshFileFormat f;
  if (!wfc::meshFileFormatFromPath("x." + name, f))
    throw CodecError(wfc::Status::failure(wfc::Error::kUnsupportedFileFormat, "unknown mesh format '" + name + "'"));
  return f;
}

nb::tuple readMeshFile(const std::string& path) {
  wfc::Mesh mesh;
  wfc::Status st;
  {
    nb::gil_scoped_release release;
    st = wfc::readMeshFile(path, mesh);
  }
  throwIfFailed(st);
  return meshToPython(std::move(mesh));
}

// (bytes, [message per attribute left out]): with drop, an attribute the
// format cannot hold is left out (as `wfc decode` does) instead of refused.
nb::tuple writeMesh(const AnyArray& vertices, const AnyArray& faces, const std::vector<AttributeIn>& attributes,
                    const std::string& format, bool drop) {
  checkShape(vertices, "vertices");
  checkShape(faces, "faces");
  const wfc::MeshFileFormat f = formatOf(format);
  wfc::MeshWriteOptions options;
  options.drop_unrepresentable_attributes = drop;
  std::string bytes;
  std::vector<wfc::MeshNotice> dropped;
  wfc::Status st;
  wfc::Mesh mesh;
  mesh.attributes = attributeHeaders(attributes);
  {
    nb::gil_scoped_release release;
    copyAttributeValues(attributes, mesh.attributes);
    st = toMesh(vertices, faces, mesh);
    if (st.ok()) st = wfc::writeMesh(mesh, f, options, bytes, dropped);
  }
  throwIfFailed(st);
  nb::list messages;
  for (const wfc::MeshNotice& notice : dropped) messages.append(notice.message);
  return nb::make_tuple(nb::bytes(bytes.data(), bytes.size()), messages);
}

// wfc::compressGltf: (bytes, [(mesh, primitive, compressed, vertices,
// triangles, accessor_bytes, stream_bytes, why_not)]). folder: where a
// .gltf's buffer files may be ("" for bytes alone).
nb::tuple compressGltf(const Bytes& data, bool binary, const std::string& name, const std::string& folder,
                       bool has_folder, int quantization_bits, int level, bool lossless, const AttributeBits& bits,
                       bool fallback, bool verify, bool binary_out) {
  wfc::GltfCompressOptions options;
  options.encode = encodeOptions(quantization_bits, level, false, lossless, false, 0, 0, 0, 0, "propagate", bits);
  options.fallback = fallback;
  options.verify = verify;
  options.binary = binary_out;
  std::string out;
  wfc::GltfCompressReport report;
  wfc::Status st;
  {
    nb::gil_scoped_release release;
    const std::string bytes(reinterpret_cast<const char*>(data.data()), data.shape(0));
    st = wfc::compressGltf(bytes, binary, name, has_folder ? &folder : nullptr, options, out, report);
  }
  throwIfFailed(st);
  nb::list primitives;
  for (const wfc::GltfPrimitiveReport& r : report.primitives)
    primitives.append(nb::make_tuple(r.mesh, r.primitive, r.compressed, r.vertices, r.triangles, r.accessor_bytes,
                                     r.stream_bytes, r.why_not));
  return nb::make_tuple(nb::bytes(out.data(), out.size()), primitives);
}

// (code, name) of every wfc::Error but kOk, in code order: the Python side
// checks that it has a class for each.
std::vector<std::pair<int, std::string>> errorNames() {
  std::vector<std::pair<int, std::string>> out;
  for (int code = 1;; ++code) {
    std::string name = wfc::errorName(wfc::Error(code));
    if (name == "unknown_error") break;
    out.emplace_back(code, name);
  }
  return out;
}

}  // namespace

NB_MODULE(_wfc, m) {
  m.doc() = "wfc codec bindings (use the wfc package, not this module)";

  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const CodecError& e) {
      nb::object error = nb::module_::import_("wfc._errors")
                             .attr("from_status")(int(e.status.code), wfc::errorName(e.status.code), e.status.message);
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
    }
  });

  m.def("encode", &encode);
  m.def("decode", &decode);
  m.def("default_limits", &defaultLimits);
  m.def("read_info", &readInfo);
  m.def("analyze", &analyze);
  m.def("verify", &verify);
  m.def("read_mesh_file", &readMeshFile);
  m.def("write_mesh", &writeMesh);
  m.def("compress_gltf", &compressGltf);
  m.def("error_names", &errorNames);
}
