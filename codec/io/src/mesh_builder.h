#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "file_errors.h"
#include "notices.h"
#include "wfc/wfc.h"

namespace wfc::detail {

// MeshBuilder: collects vertices and polygons, fan-triangulates, and keeps the
// first problem. Index range is checked at the end, because PLY may list faces
// before vertices and OBJ faces may refer forward.

class MeshBuilder {
 public:
  // index_base: how the file counts vertices in messages (OBJ from 1, the
  // others from 0); corners are 0-based here either way.
  explicit MeshBuilder(int64_t index_base = 0) : index_base_(index_base) {}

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

  // Attributes with one value per vertex (the reader has sized them), in the
  // order the mesh lists them.
  void addAttribute(VertexAttribute attribute) { mesh_.attributes.push_back(std::move(attribute)); }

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
                    std::to_string(corners[i] + index_base_) + " out of range");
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

  // What the reader skipped, dropped or changed (wfc/mesh_io.h).
  NoticeSet& notices() { return notices_; }

  // Moves the mesh out; kInvalidMesh for the first problem, an index past the
  // last vertex, or a non-finite coordinate.
  Status finish(const std::string& name, Mesh& out) {
    if (!problem_.empty()) return invalidMesh(name, problem_);
    if (max_index_ >= 0 && uint64_t(max_index_) >= mesh_.vertexCount()) {
      return invalidMesh(name, std::string(max_index_unit_) + " " + std::to_string(max_index_number_) +
                                   ": vertex index " + std::to_string(max_index_ + index_base_) + " out of range (" +
                                   std::to_string(mesh_.vertexCount()) + " vertices)");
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
  NoticeSet notices_;
  int64_t index_base_ = 0;
  uint64_t polygon_count_ = 0;
  int64_t max_index_ = -1;
  const char* max_index_unit_ = "face";
  uint64_t max_index_number_ = 0;
  std::string problem_;
};

}  // namespace wfc::detail
