#include "attribute_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace wfc_bench {
namespace {

template <class T>
void appendAs(const wfc::VertexAttribute& a, std::vector<double>& out) {
  const size_t n = a.data.size() / sizeof(T);
  out.resize(n);
  for (size_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, a.data.data() + i * sizeof(T), sizeof(T));
    out[i] = double(v);
  }
}

bool finiteValues(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// Per component minimum and maximum as float32, as both codecs take them.
void extent(const wfc::VertexAttribute& a, const std::vector<double>& v, double& largest_extent, double& largest_abs) {
  const uint32_t k = a.components;
  largest_extent = 0;
  largest_abs = 0;
  for (uint32_t c = 0; c < k; ++c) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t i = c; i < v.size(); i += k) {
      lo = std::min(lo, v[i]);
      hi = std::max(hi, v[i]);
      largest_abs = std::max(largest_abs, std::fabs(v[i]));
    }
    if (lo <= hi) largest_extent = std::max(largest_extent, hi - lo);
  }
}

bool isInteger(wfc::AttributeType t) { return t != wfc::AttributeType::kFloat32; }

double angleBetween(const double* a, const double* b) {
  const double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

// The error of decoded value d against input value x (both `k` components)
// in units of the bound's limit; infinity when outside the bound.
double errorRatio(const AttributeBound& bound, const double* x, const double* d, uint32_t k) {
  constexpr double kOutside = std::numeric_limits<double>::infinity();
  switch (bound.kind) {
    case AttributeBound::Kind::kExact:
      for (uint32_t c = 0; c < k; ++c)
        if (!(x[c] == d[c] || (std::isnan(x[c]) && std::isnan(d[c])))) return kOutside;
      return 0;
    case AttributeBound::Kind::kAbsolute: {
      double worst = 0;
      for (uint32_t c = 0; c < k; ++c) {
        const double e = std::fabs(x[c] - d[c]);
        if (!(e <= bound.limit + bound.slack)) return kOutside;
        worst = std::max(worst, e);
      }
      return bound.limit > 0 ? worst / bound.limit : 0;
    }
    case AttributeBound::Kind::kAngle: {
      const double length = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      const double dlen = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (!(std::fabs(dlen - 1) < 1e-5)) return kOutside;  // both codecs decode unit vectors
      if (!(length > 0)) return 0;                         // a zero normal decodes as any direction
      const double e = angleBetween(x, d);
      return e <= bound.limit ? e / bound.limit : kOutside;
    }
  }
  return kOutside;
}

}  // namespace

std::string AttributeBound::describe() const {
  char buf[64];
  switch (kind) {
    case Kind::kExact: return "exact";
    case Kind::kAbsolute: std::snprintf(buf, sizeof buf, "abs %.3g", limit); return buf;
    case Kind::kAngle: std::snprintf(buf, sizeof buf, "angle %.3g rad", limit); return buf;
  }
  return "?";
}

std::vector<double> attributeValues(const wfc::VertexAttribute& a) {
  std::vector<double> out;
  switch (a.type) {
    case wfc::AttributeType::kFloat32: appendAs<float>(a, out); break;
    case wfc::AttributeType::kInt8: appendAs<int8_t>(a, out); break;
    case wfc::AttributeType::kUint8: appendAs<uint8_t>(a, out); break;
    case wfc::AttributeType::kInt16: appendAs<int16_t>(a, out); break;
    case wfc::AttributeType::kUint16: appendAs<uint16_t>(a, out); break;
    case wfc::AttributeType::kInt32: appendAs<int32_t>(a, out); break;
    case wfc::AttributeType::kUint32: appendAs<uint32_t>(a, out); break;
  }
  return out;
}

AttributeBound wfcAttributeBound(const wfc::VertexAttribute& a, const wfc::EncodeOptions& options) {
  AttributeBound b;
  int bits = 0;
  switch (a.kind) {
    case wfc::AttributeKind::kNormal: bits = options.normal_bits; break;
    case wfc::AttributeKind::kTexCoord: bits = options.texcoord_bits; break;
    case wfc::AttributeKind::kColor: bits = options.color_bits; break;
    case wfc::AttributeKind::kGeneric: bits = options.generic_bits; break;
  }
  const std::vector<double> v = attributeValues(a);
  if (isInteger(a.type) || bits == 0 || !finiteValues(v)) return b;  // integer or raw coding (16.2)
  if (a.kind == wfc::AttributeKind::kNormal && a.components == 3) {
    b.kind = AttributeBound::Kind::kAngle;
    b.limit = 5.0 / std::ldexp(1.0, bits);
    return b;
  }
  double e, largest_abs;
  extent(a, v, e, largest_abs);
  if (e == 0) e = 1;
  b.kind = AttributeBound::Kind::kAbsolute;
  b.limit = 0.5 * e / (std::ldexp(1.0, bits) - 1);
  b.slack = largest_abs * 0x1.0p-24 + b.limit * 1e-9;  // half an ulp of the float32 output
  return b;
}

AttributeBound dracoAttributeBound(const wfc::VertexAttribute& a, int bits) {
  AttributeBound b;
  const std::vector<double> v = attributeValues(a);
  if (isInteger(a.type) || bits == 0) return b;
  if (a.kind == wfc::AttributeKind::kNormal && a.components == 3) {
    b.kind = AttributeBound::Kind::kAngle;
    b.limit = 5.0 / (std::ldexp(1.0, bits) - 2);
    return b;
  }
  // AttributeQuantizationTransform in float: range, delta = range / max_q,
  // decoded = q * delta + min. The float products add a few ulps.
  double e, largest_abs;
  extent(a, v, e, largest_abs);
  float range = float(e);
  if (range == 0.f) range = 1.f;
  const float delta = range / float((1u << bits) - 1);
  b.kind = AttributeBound::Kind::kAbsolute;
  b.limit = 0.5 * double(delta);
  b.slack = (largest_abs + double(range)) * 0x1.0p-21 + double(delta) * 1e-5;
  return b;
}

AttributeCheck checkAttributes(const wfc::Mesh& input, const wfc::Mesh& decoded,
                               const std::vector<std::vector<double>>& values, const CellGrid& grid,
                               const std::vector<AttributeBound>& bounds) {
  AttributeCheck r;
  const size_t na = input.attributes.size();
  r.worst.assign(na, 0.0);
  r.changes = compareByCells(input, decoded, grid);
  if (values.size() != na || bounds.size() != na) {
    r.message = "decoded " + std::to_string(values.size()) + " attributes, the input has " + std::to_string(na);
    return r;
  }
  std::vector<std::vector<double>> in(na);
  for (size_t a = 0; a < na; ++a) {
    in[a] = attributeValues(input.attributes[a]);
    if (values[a].size() != decoded.vertexCount() * input.attributes[a].components) {
      r.message = "attribute " + input.attributes[a].name + ": " + std::to_string(values[a].size()) +
                  " decoded values for " + std::to_string(decoded.vertexCount()) + " vertices";
      return r;
    }
  }
  // Input vertices by cell: the first of each cell, then a chain.
  const size_t nv = input.vertexCount();
  std::unordered_map<uint64_t, uint32_t> first;
  first.reserve(nv);
  std::vector<uint32_t> next(nv, UINT32_MAX);
  for (size_t i = nv; i-- > 0;) {
    const float* p = &input.positions[3 * i];
    const uint64_t key = grid.key(grid.inputCell(p[0], 0), grid.inputCell(p[1], 1), grid.inputCell(p[2], 2));
    auto [it, inserted] = first.emplace(key, uint32_t(i));
    if (!inserted) {
      next[i] = it->second;
      it->second = uint32_t(i);
    }
  }
  std::vector<double> ratio(na);
  for (size_t v = 0; v < decoded.vertexCount(); ++v) {
    const float* p = &decoded.positions[3 * v];
    const uint64_t key = grid.key(grid.decodedCell(p[0], 0), grid.decodedCell(p[1], 1), grid.decodedCell(p[2], 2));
    const auto it = first.find(key);
    double best = std::numeric_limits<double>::infinity();
    std::vector<double> best_ratio(na, 0.0);
    for (uint32_t c = it == first.end() ? UINT32_MAX : it->second; c != UINT32_MAX; c = next[c]) {
      double worst = 0;
      for (size_t a = 0; a < na; ++a) {
        const uint32_t k = input.attributes[a].components;
        ratio[a] = errorRatio(bounds[a], &in[a][size_t(c) * k], &values[a][v * k], k);
        worst = std::max(worst, ratio[a]);
      }
      if (worst < best) {
        best = worst;
        best_ratio = ratio;
      }
    }
    if (!std::isfinite(best)) {
      if (r.unmatched++ == 0) {
        r.message = "decoded vertex " + std::to_string(v) +
                    (it == first.end() ? ": no input vertex in its cell"
                                       : ": no input vertex of its cell has all its attributes within their bounds");
        // Name the attribute that is off, against the cell's first vertex.
        if (it != first.end())
          for (size_t a = 0; a < na; ++a) {
            const uint32_t k = input.attributes[a].components;
            if (std::isfinite(errorRatio(bounds[a], &in[a][size_t(it->second) * k], &values[a][v * k], k))) continue;
            char buf[160];
            std::snprintf(buf, sizeof buf, " (%s: input vertex %u has %.9g, decoded %.9g, bound %s)",
                          input.attributes[a].name.c_str(), it->second, in[a][size_t(it->second) * k],
                          values[a][v * k], bounds[a].describe().c_str());
            r.message += buf;
            break;
          }
      }
      continue;
    }
    for (size_t a = 0; a < na; ++a) r.worst[a] = std::max(r.worst[a], best_ratio[a]);
  }
  if (r.unmatched) r.message = std::to_string(r.unmatched) + " decoded vertices off their bounds; first: " + r.message;
  r.ok = r.unmatched == 0;
  return r;
}

}  // namespace wfc_bench
