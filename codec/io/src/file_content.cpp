#include "file_content.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "readers.h"
#include "text_cursor.h"

namespace wfc::detail {
namespace {

bool startsWith(const std::string& bytes, std::string_view prefix) {
  return bytes.size() >= prefix.size() && std::memcmp(bytes.data(), prefix.data(), prefix.size()) == 0;
}

bool isTextByte(unsigned char c) { return c >= 0x20 || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// The first white-space separated word at or after pos, and the line it is on.
std::string_view firstWord(const std::string& bytes, size_t pos) {
  while (pos < bytes.size() && isSpace(bytes[pos])) ++pos;
  size_t end = pos;
  while (end < bytes.size() && !isSpace(bytes[end])) ++end;
  return std::string_view(bytes.data() + pos, end - pos);
}

bool isOffKeyword(std::string_view word) {
  size_t k = 0;
  if (word.substr(0, 2) == "ST") k = 2;
  if (k < word.size() && word[k] == 'C') ++k;
  if (k < word.size() && word[k] == 'N') ++k;
  if (k < word.size() && word[k] == '4') ++k;
  if (k < word.size() && word[k] == 'n') ++k;
  return word.substr(k) == "OFF";
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

// The first OBJ statement's keyword, skipping blank and comment lines.
std::string_view firstObjKeyword(const std::string& bytes, size_t pos) {
  while (pos < bytes.size()) {
    while (pos < bytes.size() && isSpace(bytes[pos])) ++pos;
    if (pos < bytes.size() && bytes[pos] == '#') {
      while (pos < bytes.size() && !isLineBreak(bytes[pos])) ++pos;
      continue;
    }
    return firstWord(bytes, pos);
  }
  return {};
}

FileContent mesh(const char* description, MeshFileFormat format, size_t first_binary_byte) {
  FileContent content;
  content.description = description;
  content.is_mesh_format = true;
  content.format = format;
  content.first_binary_byte = first_binary_byte;
  return content;
}

}  // namespace

FileContent identifyFileContent(const std::string& bytes) {
  FileContent content;
  const size_t probe = std::min(bytes.size(), kTextProbeBytes);
  for (size_t i = 0; i < probe; ++i) {
    if (!isTextByte(static_cast<unsigned char>(bytes[i]))) {
      content.first_binary_byte = i;
      break;
    }
  }
  auto other = [&](const char* description) {
    content.description = description;
    return content;
  };
  // Magic numbers first: they are exact.
  if (startsWith(bytes, "WFC\x1a")) return other("a wfc stream");
  if (startsWith(bytes, "DRACO")) return other("a Draco stream");
  if (startsWith(bytes, "glTF")) return mesh("a binary glTF file", MeshFileFormat::kGlb, content.first_binary_byte);
  if (startsWith(bytes, "\x1f\x8b")) return other("gzip-compressed data");
  if (startsWith(bytes, "\x28\xb5\x2f\xfd")) return other("zstd-compressed data");
  if (startsWith(bytes, "PK\x03\x04")) return other("a zip archive");
  if (startsWith(bytes, "Kaydara FBX Binary")) return other("a binary FBX file");
  // Text signatures, after a UTF-8 byte order mark and white space.
  size_t start = startsWith(bytes, "\xEF\xBB\xBF") ? 3 : 0;
  std::string_view word = firstWord(bytes, start);
  if (word == "ply") return mesh("a PLY file", MeshFileFormat::kPly, content.first_binary_byte);
  if (isOffKeyword(word)) return mesh("an OFF file", MeshFileFormat::kOff, content.first_binary_byte);
  if (equalsIgnoringCase(word, "solid") && content.first_binary_byte == std::string::npos)
    return mesh("an ASCII STL file", MeshFileFormat::kStl, content.first_binary_byte);
  if (!word.empty() && word[0] == '{') {
    if (bytes.find("\"asset\"") != std::string::npos)
      return mesh("a glTF file (JSON)", MeshFileFormat::kGltf, content.first_binary_byte);
    return other("JSON data");
  }
  // A binary STL is known by its size only (its 80-byte header is free).
  if (bytes.size() >= kStlHeaderBytes) {
    uint32_t facets = 0;
    std::memcpy(&facets, bytes.data() + 80, 4);
    if (kStlHeaderBytes + uint64_t(facets) * kStlFacetBytes == bytes.size())
      return mesh("a binary STL file", MeshFileFormat::kStl, content.first_binary_byte);
  }
  if (content.first_binary_byte != std::string::npos) return other("binary data");
  static const char* const kObjKeywords[] = {"v", "vt", "vn", "f", "o", "g", "mtllib", "usemtl", "s"};
  std::string_view keyword = firstObjKeyword(bytes, start);
  for (const char* obj : kObjKeywords)
    if (keyword == obj) return mesh("an OBJ file", MeshFileFormat::kObj, content.first_binary_byte);
  return content;
}

}  // namespace wfc::detail

namespace wfc {

std::string describeFileContent(const std::string& bytes) { return detail::identifyFileContent(bytes).description; }

std::string unsupportedExtensionMessage(const std::string& path) {
  static const struct {
    const char* extension;
    const char* what;
  } kKnown[] = {{"drc", "a Draco stream, which wfc does not read"},
                {"wfc", "a wfc stream: wfc decode makes a mesh file of it"},
                {"fbx", "FBX, which wfc does not read"},
                {"3mf", "3MF, which wfc does not read"},
                {"dae", "COLLADA, which wfc does not read"}};
  size_t slash = path.find_last_of("/\\");
  size_t dot = path.find_last_of('.');
  std::string why;
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    why = "no file extension to tell the mesh format";
  } else {
    std::string extension = path.substr(dot + 1);
    for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
    why = "unknown mesh file extension '." + path.substr(dot + 1) + "'";
    for (const auto& known : kKnown)
      if (extension == known.extension) why = "'." + path.substr(dot + 1) + "' is " + known.what;
  }
  return path + ": " + why + " (supported: .ply .obj .off .stl .gltf .glb)";
}

}  // namespace wfc
