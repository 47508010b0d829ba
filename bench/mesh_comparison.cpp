#include "mesh_comparison.h"

#include "codec.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

namespace wfc_bench {
namespace {

using Triple = std::array<uint64_t, 3>;

// The smallest of the three rotations: equal faces compare equal whatever
// corner a codec starts them at, and the winding is kept. (With a repeated
// cell both windings are rotations of each other, so such a face can never
// count as reoriented.)
Triple rotated(uint64_t a, uint64_t b, uint64_t c) {
  return std::min({Triple{a, b, c}, Triple{b, c, a}, Triple{c, a, b}});
}

Triple sortedTriple(Triple t) {
  std::sort(t.begin(), t.end());
  return t;
}

bool hasRepeat(const Triple& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

std::vector<uint64_t> inputKeys(const wfc::Mesh& mesh, const CellGrid& grid) {
  std::vector<uint64_t> keys(mesh.vertexCount());
  for (size_t i = 0; i < keys.size(); ++i) {
    const float* p = &mesh.positions[3 * i];
    keys[i] = grid.key(grid.inputCell(p[0], 0), grid.inputCell(p[1], 1), grid.inputCell(p[2], 2));
  }
  return keys;
}

std::vector<uint64_t> decodedKeys(const wfc::Mesh& mesh, const CellGrid& grid) {
  std::vector<uint64_t> keys(mesh.vertexCount());
  for (size_t i = 0; i < keys.size(); ++i) {
    const float* p = &mesh.positions[3 * i];
    keys[i] = grid.key(grid.decodedCell(p[0], 0), grid.decodedCell(p[1], 1), grid.decodedCell(p[2], 2));
  }
  return keys;
}

std::vector<Triple> faceTriples(const wfc::Mesh& mesh, const std::vector<uint64_t>& keys) {
  std::vector<Triple> faces(mesh.triangleCount());
  for (size_t k = 0; k < faces.size(); ++k) {
    const uint32_t* t = &mesh.triangles[3 * k];
    faces[k] = rotated(keys[t[0]], keys[t[1]], keys[t[2]]);
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

int64_t unreferencedCount(const wfc::Mesh& mesh) {
  std::vector<uint8_t> used(mesh.vertexCount(), 0);
  for (uint32_t v : mesh.triangles)
    if (v < used.size()) used[v] = 1;
  return int64_t(std::count(used.begin(), used.end(), uint8_t(0)));
}

}  // namespace

bool MeshChanges::unchanged() const {
  return input_vertices == decoded_vertices && input_faces == decoded_faces && faces_dropped == 0 &&
         faces_added == 0 && faces_reoriented == 0 && vertices_off_grid == 0 && referenced_vertex_delta == 0 &&
         unreferenced_dropped == 0;
}

std::string MeshChanges::summary() const {
  if (unchanged()) return "unchanged";
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
  if (faces_dropped) {
    std::string part = "faces dropped " + std::to_string(faces_dropped);
    if (faces_dropped_degenerate) part += " (" + std::to_string(faces_dropped_degenerate) + " degenerate)";
    add(part);
  }
  if (faces_added) add("faces added " + std::to_string(faces_added));
  if (faces_reoriented) add("faces reoriented " + std::to_string(faces_reoriented));
  if (referenced_vertex_delta > 0) add("vertices added " + std::to_string(referenced_vertex_delta));
  if (referenced_vertex_delta < 0) add("vertices merged " + std::to_string(-referenced_vertex_delta));
  if (unreferenced_dropped > 0) add("unreferenced vertices dropped " + std::to_string(unreferenced_dropped));
  if (unreferenced_dropped < 0) add("unreferenced vertices added " + std::to_string(-unreferenced_dropped));
  if (vertices_off_grid) add("vertices off the input's cells " + std::to_string(vertices_off_grid));
  if (s.empty()) add("faces reordered only");  // cannot happen: counts differ only with a listed change
  return s;
}

MeshChanges compareByCells(const wfc::Mesh& input, const wfc::Mesh& decoded, const CellGrid& grid) {
  MeshChanges c;
  c.input_vertices = int64_t(input.vertexCount());
  c.decoded_vertices = int64_t(decoded.vertexCount());
  c.input_faces = int64_t(input.triangleCount());
  c.decoded_faces = int64_t(decoded.triangleCount());
  const int64_t input_unreferenced = unreferencedCount(input);
  const int64_t decoded_unreferenced = unreferencedCount(decoded);
  c.unreferenced_dropped = input_unreferenced - decoded_unreferenced;
  c.referenced_vertex_delta = (c.decoded_vertices - decoded_unreferenced) - (c.input_vertices - input_unreferenced);

  const std::vector<uint64_t> in_keys = inputKeys(input, grid);
  const std::vector<uint64_t> out_keys = decodedKeys(decoded, grid);
  for (uint32_t v : decoded.triangles)
    if (v >= out_keys.size()) {
      // A peer that returns out-of-range indices has no face multiset.
      c.faces_dropped = c.input_faces;
      c.faces_added = c.decoded_faces;
      return c;
    }

  // Position error: each decoded vertex against the input vertices of its cell.
  std::vector<uint32_t> by_key(in_keys.size());
  for (uint32_t i = 0; i < by_key.size(); ++i) by_key[i] = i;
  std::sort(by_key.begin(), by_key.end(), [&](uint32_t a, uint32_t b) { return in_keys[a] < in_keys[b]; });
  for (size_t i = 0; i < out_keys.size(); ++i) {
    auto lo = std::lower_bound(by_key.begin(), by_key.end(), out_keys[i],
                               [&](uint32_t v, uint64_t k) { return in_keys[v] < k; });
    if (out_keys[i] == CellGrid::kOffGrid || lo == by_key.end() || in_keys[*lo] != out_keys[i]) {
      ++c.vertices_off_grid;
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for (auto it = lo; it != by_key.end() && in_keys[*it] == out_keys[i]; ++it) {
      double worst_axis = 0;
      for (int d = 0; d < 3; ++d)
        worst_axis = std::max(worst_axis, std::fabs(double(decoded.positions[3 * i + d]) -
                                                    double(input.positions[3 * size_t(*it) + d])));
      best = std::min(best, worst_axis);
    }
    c.max_position_error = std::max(c.max_position_error, best);
  }

  // Face multisets: the differences, then which of them are the same face
  // with the other winding.
  const std::vector<Triple> want = faceTriples(input, in_keys);
  const std::vector<Triple> got = faceTriples(decoded, out_keys);
  std::vector<Triple> missing, extra;
  std::set_difference(want.begin(), want.end(), got.begin(), got.end(), std::back_inserter(missing));
  std::set_difference(got.begin(), got.end(), want.begin(), want.end(), std::back_inserter(extra));
  std::vector<Triple> missing_sets, extra_sets, both;
  for (const Triple& t : missing) missing_sets.push_back(sortedTriple(t));
  for (const Triple& t : extra) extra_sets.push_back(sortedTriple(t));
  std::sort(missing_sets.begin(), missing_sets.end());
  std::sort(extra_sets.begin(), extra_sets.end());
  std::set_intersection(missing_sets.begin(), missing_sets.end(), extra_sets.begin(), extra_sets.end(),
                        std::back_inserter(both));
  c.faces_reoriented = int64_t(both.size());
  c.faces_dropped = int64_t(missing.size()) - c.faces_reoriented;
  c.faces_added = int64_t(extra.size()) - c.faces_reoriented;
  c.faces_dropped_degenerate = int64_t(std::count_if(missing.begin(), missing.end(), hasRepeat));
  return c;
}

bool orderKept(const wfc::Mesh& input, const wfc::Mesh& decoded, const CellGrid& grid) {
  if (input.vertexCount() != decoded.vertexCount() || input.triangles != decoded.triangles) return false;
  return inputKeys(input, grid) == decodedKeys(decoded, grid);
}

Verification verifyByCells(const wfc::Mesh& input, const wfc::Mesh& decoded, const CellGrid& grid) {
  Verification v;
  v.ok = true;
  v.grid_step = grid.step();
  v.changes = compareByCells(input, decoded, grid);
  v.max_position_error = v.changes.max_position_error;
  v.unchanged = v.changes.unchanged();
  v.order_kept = orderKept(input, decoded, grid) ? 1 : 0;
  return v;
}

}  // namespace wfc_bench
