// The public names and sizes of attribute kinds and types (wfc.h).
#include "wfc/wfc.h"

namespace wfc {

size_t attributeTypeSize(AttributeType type) {
  switch (type) {
    case AttributeType::kInt8:
    case AttributeType::kUint8: return 1;
    case AttributeType::kInt16:
    case AttributeType::kUint16: return 2;
    case AttributeType::kFloat32:
    case AttributeType::kInt32:
    case AttributeType::kUint32: return 4;
  }
  return 4;
}

const char* attributeKindName(AttributeKind kind) {
  switch (kind) {
    case AttributeKind::kNormal: return "normal";
    case AttributeKind::kTexCoord: return "texcoord";
    case AttributeKind::kColor: return "color";
    case AttributeKind::kGeneric: return "generic";
  }
  return "unknown";
}

const char* attributeTypeName(AttributeType type) {
  switch (type) {
    case AttributeType::kFloat32: return "float32";
    case AttributeType::kInt8: return "int8";
    case AttributeType::kUint8: return "uint8";
    case AttributeType::kInt16: return "int16";
    case AttributeType::kUint16: return "uint16";
    case AttributeType::kInt32: return "int32";
    case AttributeType::kUint32: return "uint32";
  }
  return "unknown";
}

}  // namespace wfc
