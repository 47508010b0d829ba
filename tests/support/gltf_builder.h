// A glTF 2.0 file built by hand for tests: JSON text and one binary buffer
// written piece by piece, so that readers are checked against glTF as the
// spec lays it out rather than against wfc's own writers. As a GLB, or as a
// .gltf with its buffer in a data: URI.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace wfc_test {

template <typename T>
std::string bytesOf(std::initializer_list<T> values) {
  std::string out;
  for (T v : values) out.append(reinterpret_cast<const char*>(&v), sizeof v);
  return out;
}
inline std::string floats(std::initializer_list<float> v) { return bytesOf<float>(v); }

// A glTF under construction: one buffer, JSON pieces added in order.
struct Gltf {
  std::string bin;
  std::vector<std::string> views, accessors, meshes, nodes;
  std::string scenes = "";  // "" : one scene of every node without a parent
  std::string extra;        // more top-level members, with a leading comma
  std::vector<int> roots;

  int view(const std::string& data, int stride = 0) {
    while (bin.size() % 4) bin += '\0';
    std::string v = "{\"buffer\":0,\"byteOffset\":" + std::to_string(bin.size()) +
                    ",\"byteLength\":" + std::to_string(data.size());
    if (stride) v += ",\"byteStride\":" + std::to_string(stride);
    views.push_back(v + "}");
    bin += data;
    return int(views.size()) - 1;
  }
  int accessor(int view, int component_type, size_t count, const char* type, const std::string& more = "") {
    accessors.push_back("{" + (view >= 0 ? "\"bufferView\":" + std::to_string(view) + "," : std::string()) +
                        "\"componentType\":" + std::to_string(component_type) + ",\"count\":" +
                        std::to_string(count) + ",\"type\":\"" + type + "\"" + more + "}");
    return int(accessors.size()) - 1;
  }
  // An accessor over data of its own.
  int data(const std::string& bytes, int component_type, size_t count, const char* type, const std::string& more = "") {
    return accessor(view(bytes), component_type, count, type, more);
  }
  int mesh(const std::vector<std::string>& primitives) {
    std::string m = "{\"primitives\":[";
    for (size_t i = 0; i < primitives.size(); ++i) m += (i ? "," : "") + primitives[i];
    meshes.push_back(m + "]}");
    return int(meshes.size()) - 1;
  }
  int node(const std::string& body, bool root = true) {
    nodes.push_back("{" + body + "}");
    if (root) roots.push_back(int(nodes.size()) - 1);
    return int(nodes.size()) - 1;
  }
  std::string json(const std::string& buffer_uri = "") const {
    std::string j = "{\"asset\":{\"version\":\"2.0\"}";
    auto list = [&](const char* key, const std::vector<std::string>& items) {
      if (items.empty()) return;
      j += std::string(",\"") + key + "\":[";
      for (size_t i = 0; i < items.size(); ++i) j += (i ? "," : "") + items[i];
      j += "]";
    };
    list("bufferViews", views);
    list("accessors", accessors);
    list("meshes", meshes);
    list("nodes", nodes);
    if (!nodes.empty()) {
      if (!scenes.empty()) {
        j += ",\"scenes\":" + scenes;
      } else {
        j += ",\"scene\":0,\"scenes\":[{\"nodes\":[";
        for (size_t i = 0; i < roots.size(); ++i) j += (i ? "," : "") + std::to_string(roots[i]);
        j += "]}]";
      }
    }
    if (!bin.empty()) {
      j += ",\"buffers\":[{\"byteLength\":" + std::to_string(bin.size());
      if (!buffer_uri.empty()) j += ",\"uri\":\"" + buffer_uri + "\"";
      j += "}]";
    }
    return j + extra + "}";
  }
  std::string dataUriJson() const { return json("data:application/octet-stream;base64," + base64(bin)); }
  std::string glb() const {
    std::string j = json();
    while (j.size() % 4) j += ' ';
    std::string b = bin;
    while (b.size() % 4) b += '\0';
    std::string out = "glTF" + bytesOf<uint32_t>({2, uint32_t(12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size())),
                                                 uint32_t(j.size()), 0x4E4F534A});
    out += j;
    if (!b.empty()) out += bytesOf<uint32_t>({uint32_t(b.size()), 0x004E4942}) + b;
    return out;
  }
  static std::string base64(const std::string& s) {
    static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < s.size(); i += 3) {
      uint32_t v = uint32_t(uint8_t(s[i])) << 16;
      if (i + 1 < s.size()) v |= uint32_t(uint8_t(s[i + 1])) << 8;
      if (i + 2 < s.size()) v |= uint8_t(s[i + 2]);
      out += a[v >> 18];
      out += a[(v >> 12) & 63];
      out += i + 1 < s.size() ? a[(v >> 6) & 63] : '=';
      out += i + 2 < s.size() ? a[v & 63] : '=';
    }
    return out;
  }
};


}  // namespace wfc_test
