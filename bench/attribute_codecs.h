// wfc and Draco with vertex attributes, set up alike (README.md,
// "wfc_bench_attributes"): wfc at its defaults, Draco 1.5.5 at -cl 7 with the
// same quantization bits per attribute kind, on the same wfc::Mesh.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "attribute_check.h"
#include "wfc/wfc.h"

namespace wfc_bench {

struct AttributeSettings {
  int wfc_level = 7;
  int draco_level = 7;  // SetSpeedOptions(10 - cl, 10 - cl), as draco_peer.cpp
  int position_bits = 14;
  int normal_bits = 8;
  int texcoord_bits = 10;
  int color_bits = 8;    // float colours; integer colours are exact in both codecs
  int generic_bits = 8;  // float generic values; integer ones are exact
  int bitsFor(wfc::AttributeKind kind) const;
};

struct RoundTrip {
  enum class Verdict { kExact, kChanged, kFailed };
  Verdict verdict = Verdict::kFailed;
  std::string message;        // kFailed: what failed; kChanged: what the codec changed
  std::vector<double> worst;  // per attribute: the largest error / its bound
  std::string note;           // wfc: the cell check disagreeing with verifyDecoded
};
const char* verdictName(RoundTrip::Verdict v);

// One codec on one mesh (with whatever attributes it carries). prepare,
// sizes and verify are untimed; encode and decode are what is timed.
class AttributeCodec {
 public:
  virtual ~AttributeCodec() = default;
  virtual std::string name() const = 0;
  virtual std::string version() const = 0;
  virtual wfc::Status prepare(const wfc::Mesh& mesh) = 0;  // the mesh outlives the codec's use of it
  virtual wfc::Status encode(std::vector<uint8_t>& out) = 0;
  virtual wfc::Status decode(const std::vector<uint8_t>& bytes) = 0;
  virtual RoundTrip verify() const = 0;  // the last decode against the prepared mesh
  virtual void releaseDecoded() = 0;
};

std::unique_ptr<AttributeCodec> makeWfcAttributeCodec(const AttributeSettings& settings);
std::unique_ptr<AttributeCodec> makeDracoAttributeCodec(const AttributeSettings& settings);

// wfc::EncodeOptions of the settings.
wfc::EncodeOptions wfcAttributeOptions(const AttributeSettings& settings);

}  // namespace wfc_bench
