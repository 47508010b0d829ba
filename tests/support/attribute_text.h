// The text form of a mesh's attributes in the golden folder
// (NAME.attributes beside NAME.off): per attribute a line
// "attribute NAME KIND TYPE COMPONENTS", then one line per vertex with each
// component's bytes in hex, little-endian. make_golden writes it,
// golden_test.cpp compares a decoded mesh's with it.
#pragma once

#include <cstdio>
#include <string>

#include "wfc/wfc.h"

namespace wfc_test {

inline std::string attributesText(const wfc::Mesh& m) {
  std::string s;
  char buf[8];
  for (const wfc::VertexAttribute& a : m.attributes) {
    s += "attribute " + a.name + " " + wfc::attributeKindName(a.kind) + " " + wfc::attributeTypeName(a.type) + " " +
         std::to_string(a.components) + "\n";
    const size_t size = wfc::attributeTypeSize(a.type);
    for (size_t v = 0; v < m.vertexCount(); ++v) {
      for (uint32_t c = 0; c < a.components; ++c) {
        if (c) s += ' ';
        for (size_t b = 0; b < size; ++b) {
          std::snprintf(buf, sizeof buf, "%02x", a.data[(v * a.components + c) * size + b]);
          s += buf;
        }
      }
      s += '\n';
    }
  }
  return s;
}

}  // namespace wfc_test
