#include "wfc/verify.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "attributes/attribute_coding.h"
#include "prepare/canonical_order.h"
#include "prepare/quantization.h"

namespace wfc {
namespace {

// Input vertex index for each decoded vertex.
bool correspondence(const Mesh& input, const EncodeOptions& options, std::vector<uint32_t>& input_of_decoded) {
  const size_t n = input.vertexCount();
  if (options.keep_order) {
    input_of_decoded.resize(n);
    for (size_t i = 0; i < n; ++i) input_of_decoded[i] = uint32_t(i);
    return true;
  }
  std::vector<uint32_t> keys(input.positions.size());
  if (options.lossless_positions) {
    for (size_t i = 0; i < keys.size(); ++i) keys[i] = orderKeyOfFloat(input.positions[i]);
  } else {
    Grid grid;
    std::vector<int32_t> cells;
    if (!chooseGrid(input, options, grid).ok() || !quantizePositions(input.positions, grid, cells).ok()) return false;
    for (size_t i = 0; i < keys.size(); ++i) keys[i] = orderKeyOfCell(cells[i]);
  }
  input_of_decoded = canonicalVertexOrder(input, keys);
  return true;
}

using Triple = std::array<uint32_t, 3>;

Triple smallestRotationOf(const uint32_t* t) {
  int r = smallestRotation(t);
  return {t[r], t[(r + 1) % 3], t[(r + 2) % 3]};
}

// Attribute a of decoded against the input's, vertex i against input
// vertex input_of_decoded[i], within the error of the coding the encoder
// chooses for it (format-spec 16).
Status verifyAttribute(const VertexAttribute& want, const VertexAttribute& got, const EncodeOptions& options,
                       const std::vector<uint32_t>& input_of_decoded, size_t index) {
  const std::string which = "attribute " + std::to_string(index) + " ('" + want.name + "')";
  auto differ = [&](const std::string& why) {
    return Status::failure(Error::kInvalidMesh, "decoded mesh differs: " + which + " " + why);
  };
  if (got.name != want.name || got.kind != want.kind || got.type != want.type || got.components != want.components)
    return differ("has another name, kind, type or component count");
  if (got.data.size() != want.data.size()) return differ("has another size");
  AttributeHeader coding;
  Status st = chooseAttributeCoding(want, options, coding);
  if (!st.ok()) return st;
  const uint32_t k = want.components;
  const size_t value_bytes = attributeTypeSize(want.type) * k;
  for (size_t i = 0; i < input_of_decoded.size(); ++i) {
    const uint8_t* w = want.data.data() + size_t(input_of_decoded[i]) * value_bytes;
    const uint8_t* g = got.data.data() + i * value_bytes;
    if (coding.coding == kCodingRaw || coding.coding == kCodingInteger) {
      if (std::memcmp(w, g, value_bytes) != 0) return differ("vertex " + std::to_string(i) + " changed");
      continue;
    }
    float wf[4], gf[4];
    std::memcpy(wf, w, 4 * k);
    std::memcpy(gf, g, 4 * k);
    if (coding.coding == kCodingGrid) {
      for (uint32_t c = 0; c < k; ++c) {
        const float ulp = std::nextafter(std::fabs(gf[c]), INFINITY) - std::fabs(gf[c]);
        if (!(std::fabs(double(gf[c]) - double(wf[c])) <= coding.step / 2 * (1 + 1e-12) + 0.5 * double(ulp)))
          return differ("vertex " + std::to_string(i) + " component " + std::to_string(c) + " is " +
                        std::to_string(gf[c]) + ", input " + std::to_string(wf[c]));
      }
      continue;
    }
    // Octahedral: a unit vector within the angle bound of the input's direction.
    const double cx = double(wf[1]) * gf[2] - double(wf[2]) * gf[1], cy = double(wf[2]) * gf[0] - double(wf[0]) * gf[2],
                 cz = double(wf[0]) * gf[1] - double(wf[1]) * gf[0];
    const double dot = double(wf[0]) * gf[0] + double(wf[1]) * gf[1] + double(wf[2]) * gf[2];
    const double angle = std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot);
    const double length = std::sqrt(double(gf[0]) * gf[0] + double(gf[1]) * gf[1] + double(gf[2]) * gf[2]);
    // A zero input normal has no direction: any unit vector is right.
    const bool zero = wf[0] == 0 && wf[1] == 0 && wf[2] == 0;
    if (!(zero || angle <= attributeErrorBound(coding)) || !(std::fabs(length - 1) <= 1e-6))
      return differ("vertex " + std::to_string(i) + " normal is " + std::to_string(angle) + " rad from the input's");
  }
  return Status::success();
}

}  // namespace

double gridStep(const Mesh& input, const EncodeOptions& options) {
  if (options.lossless_positions) return 0;
  Grid grid;
  if (!chooseGrid(input, options, grid).ok()) return 0;
  return grid.step;
}

double maxPositionError(const Mesh& input, const EncodeOptions& options, const Mesh& decoded) {
  std::vector<uint32_t> map;
  if (input.positions.size() != decoded.positions.size() || !correspondence(input, options, map)) return 0;
  double worst = 0;
  for (size_t i = 0; i < map.size(); ++i)
    for (int d = 0; d < 3; ++d)
      worst = std::max(worst, std::fabs(double(decoded.positions[3 * i + d]) - double(input.positions[3 * size_t(map[i]) + d])));
  return worst;
}

Status verifyDecoded(const Mesh& input, const EncodeOptions& options, const Mesh& decoded) {
  auto differ = [](const std::string& why) { return Status::failure(Error::kInvalidMesh, "decoded mesh differs: " + why); };
  if (decoded.vertexCount() != input.vertexCount())
    return differ(std::to_string(decoded.vertexCount()) + " vertices, input has " + std::to_string(input.vertexCount()));
  if (decoded.triangleCount() != input.triangleCount())
    return differ(std::to_string(decoded.triangleCount()) + " triangles, input has " +
                  std::to_string(input.triangleCount()));
  std::vector<uint32_t> input_of_decoded;
  if (!correspondence(input, options, input_of_decoded)) return differ("no grid for the input");
  const double half_step = gridStep(input, options) / 2;
  for (size_t i = 0; i < input_of_decoded.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      float want = input.positions[3 * size_t(input_of_decoded[i]) + d], got = decoded.positions[3 * i + d];
      // The grid point is within half a step of the input; storing it as a
      // float32 moves it by at most half an ulp of the decoded value.
      float ulp = std::nextafter(std::fabs(got), INFINITY) - std::fabs(got);
      bool same = options.lossless_positions
                      ? std::memcmp(&want, &got, 4) == 0
                      : std::fabs(double(got) - double(want)) <= half_step * (1 + 1e-12) + 0.5 * double(ulp);
      if (!same)
        return differ("vertex " + std::to_string(i) + " coordinate " + std::to_string(d) + " is " +
                      std::to_string(got) + ", input " + std::to_string(want));
    }
  if (decoded.attributes.size() != input.attributes.size())
    return differ(std::to_string(decoded.attributes.size()) + " attributes, input has " +
                  std::to_string(input.attributes.size()));
  for (size_t a = 0; a < input.attributes.size(); ++a) {
    Status st = verifyAttribute(input.attributes[a], decoded.attributes[a], options, input_of_decoded, a);
    if (!st.ok()) return st;
  }
  std::vector<uint32_t> decoded_of_input(input_of_decoded.size());
  for (size_t i = 0; i < input_of_decoded.size(); ++i) decoded_of_input[input_of_decoded[i]] = uint32_t(i);
  const size_t f = input.triangleCount();
  std::vector<Triple> want(f), got(f);
  for (size_t k = 0; k < f; ++k) {
    uint32_t t[3];
    for (int j = 0; j < 3; ++j) t[j] = decoded_of_input[input.triangles[3 * k + j]];
    if (options.keep_order) {
      for (int j = 0; j < 3; ++j)
        if (decoded.triangles[3 * k + j] != t[j]) return differ("triangle " + std::to_string(k) + " changed");
    }
    want[k] = smallestRotationOf(t);
    got[k] = smallestRotationOf(&decoded.triangles[3 * k]);
  }
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  if (want != got) {
    size_t k = size_t(std::mismatch(want.begin(), want.end(), got.begin()).first - want.begin());
    return differ("face multisets differ (first at sorted face " + std::to_string(k) + ")");
  }
  return Status::success();
}

}  // namespace wfc
