// glTF accessors (glTF 2.0 section 3.6) read into packed bytes, every one
// bounds-checked against its bufferView and buffer, sparse substitutions
// applied: what the glTF reader (gltf_reader.cpp) and the glTF compressor
// (gltf_compress.cpp) read primitives with.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "file_errors.h"
#include "gltf_library.h"
#include "wfc/wfc.h"

namespace wfc::detail::gltf {

// ---- Accessors, bounds-checked, into packed bytes. ----

inline size_t componentSize(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
  }
  return 0;  // 5124 (INT) and 5130 (DOUBLE) are not glTF 2.0 accessor types
}

inline int componentsOf(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
  }
  return 0;  // matrices: no vertex attribute of wfc's is one
}

struct Values {
  int component_type = 0;
  int components = 0;
  bool normalized = false;
  size_t count = 0;
  std::vector<uint8_t> bytes;  // count * components * componentSize, packed

  // Component c of element i as the number glTF means (section 3.11:
  // normalized integers as c / max, signed ones clamped at -1).
  double value(size_t i, int c) const {
    const uint8_t* p = bytes.data() + (i * size_t(components) + size_t(c)) * componentSize(component_type);
    switch (component_type) {
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        int8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? std::max(v / 127.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(v / 32767.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? v / 65535.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
      }
      default: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
      }
    }
  }
  uint32_t index(size_t i) const { return uint32_t(value(i, 0)); }
};

class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& model, const std::string& name) : model_(model), name_(name) {
    for (const tinygltf::Buffer& b : model.buffers) total_buffer_bytes_ += b.data.size();
  }

  Status bytesOf(int view_index, size_t offset, size_t element, size_t count, size_t stride, const std::string& what,
                 const uint8_t*& base, size_t& step) {
    if (view_index < 0 || size_t(view_index) >= model_.bufferViews.size())
      return malformed(name_, what + ": bufferView " + std::to_string(view_index) + " does not exist");
    const tinygltf::BufferView& view = model_.bufferViews[size_t(view_index)];
    const std::string vwhat = what + ": bufferViews[" + std::to_string(view_index) + "]";
    if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
      return malformed(name_, vwhat + " names buffer " + std::to_string(view.buffer) + ", which does not exist");
    const tinygltf::Buffer& buffer = model_.buffers[size_t(view.buffer)];
    if (view.byteOffset > buffer.data.size() || buffer.data.size() - view.byteOffset < view.byteLength)
      return malformed(name_, vwhat + " (bytes " + std::to_string(view.byteOffset) + " + " +
                                  std::to_string(view.byteLength) + ") runs past the end of buffer " +
                                  std::to_string(view.buffer) + " (" + std::to_string(buffer.data.size()) + " bytes)");
    step = stride ? stride : (view.byteStride ? view.byteStride : element);
    if (step < element)
      return malformed(name_, vwhat + " byteStride " + std::to_string(step) + " is less than the element's " +
                                  std::to_string(element) + " bytes");
    // offset + (count - 1) * step + element <= byteLength, without overflow.
    if (offset > view.byteLength || view.byteLength - offset < element ||
        (count - 1) > (view.byteLength - offset - element) / step)
      return malformed(name_, what + ": " + std::to_string(count) + " elements of " + std::to_string(element) +
                                  " bytes every " + std::to_string(step) + " from byte " + std::to_string(offset) +
                                  " run past the end of bufferViews[" + std::to_string(view_index) + "] (" +
                                  std::to_string(view.byteLength) + " bytes)");
    base = buffer.data.data() + view.byteOffset + offset;
    return Status::success();
  }

  Status read(int index, const std::string& what, Values& out) {
    if (index < 0 || size_t(index) >= model_.accessors.size())
      return malformed(name_, what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model_.accessors[size_t(index)];
    const std::string awhat = what + " (accessors[" + std::to_string(index) + "])";
    out = Values();
    out.component_type = a.componentType;
    out.components = componentsOf(a.type);
    out.normalized = a.normalized;
    out.count = a.count;
    const size_t size = componentSize(a.componentType);
    if (size == 0) return malformed(name_, awhat + ": componentType " + std::to_string(a.componentType) + " is not glTF's");
    if (out.components == 0) return malformed(name_, awhat + ": a matrix type, which no vertex attribute is");
    const size_t element = size * size_t(out.components);
    if (a.count == 0) return malformed(name_, awhat + ": count 0");
    if (a.bufferView < 0) {
      // Zeros (then sparse values): bytes the file does not hold, so bounded
      // by the bytes it does hold.
      if (a.count > total_buffer_bytes_ / element + 1)
        return malformed(name_, awhat + ": " + std::to_string(a.count) + " zero-initialized elements, more than the " +
                                    std::to_string(total_buffer_bytes_) + " buffer bytes of the file could ever fill");
      out.bytes.assign(a.count * element, 0);
    } else {
      const uint8_t* base = nullptr;
      size_t step = 0;
      Status st = bytesOf(a.bufferView, a.byteOffset, element, a.count, 0, awhat, base, step);
      if (!st.ok()) return st;
      out.bytes.resize(a.count * element);
      for (size_t i = 0; i < a.count; ++i) std::memcpy(out.bytes.data() + i * element, base + i * step, element);
    }
    if (a.sparse.isSparse) {
      const size_t n = size_t(a.sparse.count);
      if (a.sparse.count <= 0 || n > a.count)
        return malformed(name_, awhat + ": sparse count " + std::to_string(a.sparse.count) + " is not 1.." +
                                    std::to_string(a.count));
      const int itype = a.sparse.indices.componentType;
      const size_t isize = componentSize(itype);
      if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
          itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        return malformed(name_, awhat + ": sparse indices are not unsigned integers");
      const uint8_t* ibase = nullptr;
      const uint8_t* vbase = nullptr;
      size_t istep = 0, vstep = 0;
      if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
        return malformed(name_, awhat + ": sparse byteOffset out of range");
      Status st = bytesOf(a.sparse.indices.bufferView, size_t(a.sparse.indices.byteOffset), isize, n, isize,
                          awhat + " sparse indices", ibase, istep);
      if (!st.ok()) return st;
      st = bytesOf(a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset), element, n, element,
                   awhat + " sparse values", vbase, vstep);
      if (!st.ok()) return st;
      uint64_t previous = 0;
      for (size_t k = 0; k < n; ++k) {
        uint32_t target = 0;
        if (isize == 1) target = ibase[k];
        else if (isize == 2) {
          uint16_t v;
          std::memcpy(&v, ibase + 2 * k, 2);
          target = v;
        } else {
          std::memcpy(&target, ibase + 4 * k, 4);
        }
        if (target >= a.count || (k > 0 && target <= previous))
          return malformed(name_, awhat + ": sparse index " + std::to_string(target) + " (entry " + std::to_string(k) +
                                      ") is out of range or not increasing");
        previous = target;
        std::memcpy(out.bytes.data() + size_t(target) * element, vbase + k * element, element);
      }
    }
    return Status::success();
  }

 private:
  const tinygltf::Model& model_;
  const std::string& name_;
  size_t total_buffer_bytes_ = 0;
};

// glTF's componentType of a wfc attribute type; 0 for int32 and uint32,
// which no glTF vertex attribute has (only indices are 32-bit integers).
inline int componentTypeOf(AttributeType type) {
  switch (type) {
    case AttributeType::kFloat32: return TINYGLTF_COMPONENT_TYPE_FLOAT;
    case AttributeType::kInt8: return TINYGLTF_COMPONENT_TYPE_BYTE;
    case AttributeType::kUint8: return TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    case AttributeType::kInt16: return TINYGLTF_COMPONENT_TYPE_SHORT;
    case AttributeType::kUint16: return TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    case AttributeType::kInt32:
    case AttributeType::kUint32: break;
  }
  return 0;
}

// The wfc attribute type of a glTF componentType (UNSIGNED_INT: uint32);
// false for one glTF 2.0 does not have.
inline bool attributeTypeOf(int component_type, AttributeType& out) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: out = AttributeType::kFloat32; return true;
    case TINYGLTF_COMPONENT_TYPE_BYTE: out = AttributeType::kInt8; return true;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out = AttributeType::kUint8; return true;
    case TINYGLTF_COMPONENT_TYPE_SHORT: out = AttributeType::kInt16; return true;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: out = AttributeType::kUint16; return true;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: out = AttributeType::kUint32; return true;
  }
  return false;
}

}  // namespace wfc::detail::gltf
