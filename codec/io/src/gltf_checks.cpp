// gltf_checks.h: what tinygltf would trust, checked before it runs, and
// the loader's file and image callbacks.
#include "gltf_checks.h"

#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <sys/stat.h>

#include "file_errors.h"
#include "gltf_container.h"

namespace wfc::detail::gltf {
namespace {

// Deeper JSON is refused before tinygltf copies it recursively. glTF itself
// nests 6 deep (meshes/primitives/targets/attributes); extras rarely more.
constexpr int kMaxJsonDepth = 64;

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"

uint32_t readU32(const std::string& bytes, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);  // glTF is little-endian, as are wfc's targets
  return v;
}

}  // namespace

// ---- The GLB container (glTF 2.0 section 4.4), strictly. ----

Status checkGlb(const std::string& bytes, const std::string& name, std::string& json, std::string* bin) {
  if (bytes.size() < 12) return malformed(name, "GLB header is 12 bytes, the file has " + std::to_string(bytes.size()));
  if (readU32(bytes, 0) != kGlbMagic) return malformed(name, "not a GLB file (no 'glTF' magic)");
  const uint32_t version = readU32(bytes, 4);
  if (version != 2) return malformed(name, "GLB version " + std::to_string(version) + " (only glTF 2.0 is read)");
  const uint32_t length = readU32(bytes, 8);
  if (length != bytes.size())
    return malformed(name, "GLB header says " + std::to_string(length) + " bytes, the file has " +
                               std::to_string(bytes.size()) + (length > bytes.size() ? " (truncated)" : ""));
  if (bytes.size() > std::numeric_limits<uint32_t>::max()) return malformed(name, "GLB larger than 4 GiB");
  size_t at = 12;
  int chunk = 0;
  while (at < bytes.size()) {
    if (bytes.size() - at < 8)
      return malformed(name, "GLB chunk " + std::to_string(chunk) + " header runs past the end at byte " +
                                 std::to_string(at));
    const uint32_t chunk_length = readU32(bytes, at);
    const uint32_t type = readU32(bytes, at + 4);
    if (bytes.size() - at - 8 < chunk_length)
      return malformed(name, "GLB chunk " + std::to_string(chunk) + " says " + std::to_string(chunk_length) +
                                 " bytes at byte " + std::to_string(at) + ", " + std::to_string(bytes.size() - at - 8) +
                                 " remain");
    if (chunk_length % 4 != 0)
      return malformed(name, "GLB chunk " + std::to_string(chunk) + " length " + std::to_string(chunk_length) +
                                 " is not a multiple of 4");
    if (chunk == 0) {
      if (type != kGlbChunkJson) return malformed(name, "GLB's first chunk is not JSON");
      json.assign(bytes, at + 8, chunk_length);
    } else if (chunk == 1 && type == kGlbChunkBin) {
      // tinygltf takes the BIN chunk from here (this check makes its own safe)
      if (bin) bin->assign(bytes, at + 8, chunk_length);
    } else if (type == kGlbChunkJson || type == kGlbChunkBin) {
      return malformed(name, "GLB chunk " + std::to_string(chunk) + " is a second JSON or BIN chunk");
    }  // other chunk types are to be ignored (section 4.4.3.1)
    at += 8 + size_t(chunk_length);
    ++chunk;
  }
  if (chunk == 0) return malformed(name, "GLB has no JSON chunk");
  return Status::success();
}

namespace {

// ---- The JSON, before tinygltf: depth and the types this reader relies on. ----

struct JsonCheck {
  const std::string& name;
  std::string error;

  bool fail(const std::string& where, const std::string& why) {
    if (error.empty()) error = where + " " + why;
    return false;
  }
  // An optional member of the given type; required members must be there.
  enum Want { kIndex, kUnsigned, kPositive, kBool, kString, kObject, kArray, kNumber };
  bool member(const Json& o, const char* key, Want want, const std::string& where, bool required = false) {
    auto it = o.find(key);
    if (it == o.end()) return required ? fail(where, std::string("has no '") + key + "'") : true;
    const Json& v = *it;
    const std::string at = where + "." + key;
    switch (want) {
      case kIndex:
        if (!v.is_number_unsigned() || v.get<uint64_t>() > uint64_t(std::numeric_limits<int>::max()))
          return fail(at, "is not an index (an integer 0 .. 2^31-1)");
        return true;
      case kUnsigned:
      case kPositive:
        if (!v.is_number_unsigned() || v.get<uint64_t>() > (uint64_t(1) << 53))
          return fail(at, "is not a non-negative integer");
        if (want == kPositive && v.get<uint64_t>() == 0) return fail(at, "is 0");
        return true;
      case kBool: return v.is_boolean() || fail(at, "is not true or false");
      case kString: return v.is_string() || fail(at, "is not a string");
      case kObject: return v.is_object() || fail(at, "is not an object");
      case kArray: return v.is_array() || fail(at, "is not an array");
      case kNumber: return v.is_number() || fail(at, "is not a number");
    }
    return true;
  }
  // An optional array of objects (each checked by f) or of one type.
  template <typename F>
  bool objects(const Json& o, const char* key, const std::string& where, F f) {
    if (!member(o, key, kArray, where)) return false;
    auto it = o.find(key);
    if (it == o.end()) return true;
    for (size_t i = 0; i < it->size(); ++i) {
      const std::string at = where + (where.empty() ? "" : ".") + key + "[" + std::to_string(i) + "]";
      if (!(*it)[i].is_object()) return fail(at, "is not an object");
      if (!f((*it)[i], at)) return false;
    }
    return true;
  }
  bool numbers(const Json& o, const char* key, size_t n, const std::string& where) {
    if (!member(o, key, kArray, where)) return false;
    auto it = o.find(key);
    if (it == o.end()) return true;
    if (it->size() != n) return fail(where + "." + key, "does not have " + std::to_string(n) + " numbers");
    for (const Json& v : *it)
      if (!v.is_number()) return fail(where + "." + key, "holds a value that is not a number");
    return true;
  }
  bool indices(const Json& o, const char* key, const std::string& where) {
    if (!member(o, key, kArray, where)) return false;
    auto it = o.find(key);
    if (it == o.end()) return true;
    for (const Json& v : *it)
      if (!v.is_number_unsigned() || v.get<uint64_t>() > uint64_t(std::numeric_limits<int>::max()))
        return fail(where + "." + key, "holds a value that is not an index");
    return true;
  }
  bool attributeMap(const Json& o, const std::string& where) {
    if (!o.is_object()) return fail(where, "is not an object");
    for (auto it = o.begin(); it != o.end(); ++it)
      if (!it->is_number_unsigned() || it->get<uint64_t>() > uint64_t(std::numeric_limits<int>::max()))
        return fail(where + "." + it.key(), "is not an accessor index");
    return true;
  }

  bool run(const Json& root) {
    if (!root.is_object()) return fail("the JSON", "is not an object");
    if (!member(root, "asset", kObject, "the glTF", true)) return false;
    const Json& asset = root["asset"];
    if (!member(asset, "version", kString, "asset", true)) return false;
    const std::string version = asset["version"].get<std::string>();
    if (version.size() < 2 || version.compare(0, 2, "2.") != 0)
      return fail("asset.version", "is '" + version + "' (only glTF 2.x is read)");
    if (!member(root, "scene", kIndex, "the glTF") || !member(root, "extensionsRequired", kArray, "the glTF") ||
        !member(root, "extensionsUsed", kArray, "the glTF"))
      return false;
    if (root.contains("extensionsRequired"))
      for (const Json& v : root["extensionsRequired"])
        if (!v.is_string()) return fail("extensionsRequired", "holds a value that is not a string");
    bool ok = objects(root, "buffers", "", [&](const Json& b, const std::string& at) {
      return member(b, "byteLength", kUnsigned, at, true) && member(b, "uri", kString, at);
    });
    ok = ok && objects(root, "bufferViews", "", [&](const Json& v, const std::string& at) {
      return member(v, "buffer", kIndex, at, true) && member(v, "byteOffset", kUnsigned, at) &&
             member(v, "byteLength", kPositive, at, true) && member(v, "byteStride", kUnsigned, at);
    });
    ok = ok && objects(root, "accessors", "", [&](const Json& a, const std::string& at) {
      if (!(member(a, "bufferView", kIndex, at) && member(a, "byteOffset", kUnsigned, at) &&
            member(a, "componentType", kUnsigned, at, true) && member(a, "normalized", kBool, at) &&
            member(a, "count", kPositive, at, true) && member(a, "type", kString, at, true) &&
            member(a, "sparse", kObject, at)))
        return false;
      if (!a.contains("sparse")) return true;
      const Json& s = a["sparse"];
      const std::string sat = at + ".sparse";
      if (!(member(s, "count", kPositive, sat, true) && member(s, "indices", kObject, sat, true) &&
            member(s, "values", kObject, sat, true)))
        return false;
      return member(s["indices"], "bufferView", kIndex, sat + ".indices", true) &&
             member(s["indices"], "byteOffset", kUnsigned, sat + ".indices") &&
             member(s["indices"], "componentType", kUnsigned, sat + ".indices", true) &&
             member(s["values"], "bufferView", kIndex, sat + ".values", true) &&
             member(s["values"], "byteOffset", kUnsigned, sat + ".values");
    });
    ok = ok && objects(root, "meshes", "", [&](const Json& m, const std::string& at) {
      if (!member(m, "primitives", kArray, at, true)) return false;
      return objects(m, "primitives", at, [&](const Json& p, const std::string& pat) {
        if (!(member(p, "attributes", kObject, pat, true) && attributeMap(p["attributes"], pat + ".attributes") &&
              member(p, "indices", kIndex, pat) && member(p, "mode", kUnsigned, pat) &&
              member(p, "material", kIndex, pat) && member(p, "extensions", kObject, pat) &&
              member(p, "targets", kArray, pat)))
          return false;
        if (p.contains("targets"))
          for (size_t t = 0; t < p["targets"].size(); ++t)
            if (!attributeMap(p["targets"][t], pat + ".targets[" + std::to_string(t) + "]")) return false;
        return true;
      });
    });
    ok = ok && objects(root, "nodes", "", [&](const Json& n, const std::string& at) {
      return member(n, "mesh", kIndex, at) && indices(n, "children", at) && numbers(n, "matrix", 16, at) &&
             numbers(n, "translation", 3, at) && numbers(n, "rotation", 4, at) && numbers(n, "scale", 3, at);
    });
    ok = ok && objects(root, "scenes", "", [&](const Json& s, const std::string& at) { return indices(s, "nodes", at); });
    return ok;
  }
};

}  // namespace

// Parses with a depth limit (nlohmann's parser is iterative, but tinygltf's
// copy of extras is not), then checks the types.
Status checkJson(const std::string& json, const std::string& name, Json& root, AttributeOrder& order) {
  struct TooDeep {};
  try {
    root = Json::parse(json, [](int depth, Json::parse_event_t, Json&) {
      if (depth > kMaxJsonDepth) throw TooDeep{};
      return true;
    });
  } catch (const TooDeep&) {
    return malformed(name, "glTF JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  } catch (const std::exception& e) {
    return malformed(name, std::string("glTF JSON does not parse: ") + e.what());
  }
  JsonCheck check{name, {}};
  if (!check.run(root)) return malformed(name, "glTF: " + check.error);
  if (root.contains("meshes"))
    for (const Json& m : root["meshes"]) {
      order.emplace_back();
      for (const Json& p : m["primitives"]) {
        order.back().emplace_back();
        for (auto it = p["attributes"].begin(); it != p["attributes"].end(); ++it) order.back().back().push_back(it.key());
      }
    }
  return Status::success();
}

namespace {

// ---- Files beside the .gltf, and nothing else. ----


// A buffer URI (percent-decoded, as tinygltf passes it on) that names a file
// inside the folder: relative, no ".." and no empty segment, no scheme.
bool isInsideFolder(const std::string& relative) {
  if (relative.empty() || relative[0] == '/' || relative[0] == '\\') return false;
  if (relative.find(':') != std::string::npos) return false;  // "C:", "file:", other schemes
  if (relative.find('\\') != std::string::npos) return false;
  if (relative.find('\0') != std::string::npos) return false;
  size_t start = 0;
  while (start <= relative.size()) {
    size_t end = relative.find('/', start);
    if (end == std::string::npos) end = relative.size();
    const std::string segment = relative.substr(start, end - start);
    if (segment == ".." || segment.empty()) return false;
    start = end + 1;
  }
  return true;
}

// checkBufferUris has refused every URI outside the folder already; this
// also refuses tinygltf's second guess, the URI in the current directory.
bool fileAllowed(const std::string& path, FileAccess* access) {
  return access->allowed && path.compare(0, access->folder.size(), access->folder) == 0 &&
         isInsideFolder(path.substr(access->folder.size()));
}

bool fileExists(const std::string& path, void* user) {
  FileAccess* access = static_cast<FileAccess*>(user);
  if (!fileAllowed(path, access)) return false;
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

std::string expandFilePath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  FileAccess* access = static_cast<FileAccess*>(user);
  if (!fileAllowed(path, access)) {
    *err = "outside the glTF's folder";
    return false;
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) {
    *err = std::strerror(errno);
    return false;
  }
  out->clear();
  unsigned char buffer[1 << 16];
  size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0) out->insert(out->end(), buffer, buffer + got);
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) *err = "read error";
  return !failed;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "wfc never writes through tinygltf";
  return false;
}

bool noImageDecoding(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                     void*) {
  return true;
}

std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

}  // namespace

// Buffer URIs are judged before tinygltf opens anything, so that the
// message says why (tinygltf would say "File not found").
Status checkBufferUris(const Json& root, bool binary, const std::string& name, const FileAccess& access) {
  if (!root.contains("buffers")) return Status::success();
  for (size_t i = 0; i < root["buffers"].size(); ++i) {
    const Json& b = root["buffers"][i];
    // Only a GLB's first buffer may be its BIN chunk (tinygltf would give
    // the BIN chunk to every buffer without a uri).
    if (!b.contains("uri")) {
      if (binary && i == 0) continue;
      return malformed(name, "buffers[" + std::to_string(i) + "] has no uri" +
                                 (binary ? " (only the first buffer of a GLB is its BIN chunk)" : ""));
    }
    const std::string uri = b["uri"].get<std::string>();
    if (uri.compare(0, 5, "data:") == 0) continue;
    const std::string which = "buffers[" + std::to_string(i) + "] uri '" + uri + "'";
    if (!access.allowed)
      return malformed(name, which + " names an external file, which a glTF read from bytes has no folder for "
                                     "(read the file itself, or embed the buffer in a .glb or a data: URI)");
    if (!isInsideFolder(percentDecoded(uri)))
      return malformed(name, which + " is not a file in the glTF's own folder (absolute paths, '..' and other "
                                     "schemes are refused)");
  }
  return Status::success();
}

namespace {

// ---- A .gltf's first buffer as a data: URI, decoded here. ----

// tinygltf would parse the JSON a second time with the base64 text in it
// and decode it with a search per character: for the 37 MB .gltf that wfc
// writes of a million triangles that is 10 times the GLB's reading time.
// So the .gltf's buffer 0, when it is a data: URI, is decoded here and the
// file handed to tinygltf as the GLB it is equivalent to (buffer 0 without
// a uri is the BIN chunk, section 4.4.3.3). Other buffers are left to it.
bool base64Decode(const std::string& text, size_t from, std::string& out, size_t& bad) {
  static const auto kValue = [] {
    std::array<int8_t, 256> v{};
    v.fill(-1);
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i) v[uint8_t(alphabet[i])] = int8_t(i);
    return v;
  }();
  size_t end = text.size();
  // Padding: at most two '=' at the very end.
  for (int k = 0; k < 2 && end > from && text[end - 1] == '='; ++k) --end;
  out.clear();
  out.reserve((end - from) / 4 * 3 + 3);
  uint32_t acc = 0;
  int bits = 0;
  for (size_t i = from; i < end; ++i) {
    const int v = kValue[uint8_t(text[i])];
    if (v < 0) {
      bad = i - from;
      return false;
    }
    acc = (acc << 6) | uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += char((acc >> bits) & 0xFF);
    }
  }
  return true;
}

}  // namespace

// True (bytes replaced by a GLB) when buffer 0 was a data: URI decoded here.
Status embedFirstDataUri(Json& root, const std::string& name, std::string& glb, bool& done) {
  done = false;
  if (!root.contains("buffers") || root["buffers"].empty()) return Status::success();
  Json& b = root["buffers"][0];
  if (!b.contains("uri")) return Status::success();
  const std::string& uri = b["uri"].get_ref<const std::string&>();
  size_t from = 0;
  for (const char* prefix : {"data:application/octet-stream;base64,", "data:application/gltf-buffer;base64,"})
    if (uri.compare(0, std::strlen(prefix), prefix) == 0) from = std::strlen(prefix);
  if (from == 0) return Status::success();
  std::string data;
  size_t bad = 0;
  if (!base64Decode(uri, from, data, bad))
    return malformed(name, "buffers[0] data: URI is not base64 (character " + std::to_string(bad) + ")");
  const uint64_t length = b["byteLength"].get<uint64_t>();
  if (data.size() != length)
    return malformed(name, "buffers[0] data: URI holds " + std::to_string(data.size()) + " bytes, byteLength says " +
                               std::to_string(length));
  b.erase("uri");
  std::string json = root.dump();
  if (12 + 8 + uint64_t(json.size()) + 8 + uint64_t(data.size()) + 6 > std::numeric_limits<uint32_t>::max())
    return malformed(name, "glTF larger than 4 GiB");
  glb = glbContainer(std::move(json), std::move(data));
  done = true;
  return Status::success();
}

void restrictLoader(tinygltf::TinyGLTF& loader, FileAccess& access) {
  loader.SetFsCallbacks(tinygltf::FsCallbacks{&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &access});
  loader.SetImageLoader(&noImageDecoding, nullptr);
}

}  // namespace wfc::detail::gltf
