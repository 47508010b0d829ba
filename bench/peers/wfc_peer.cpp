// wfc at one --level and one reconstruction. The decoded mesh must equal the
// input (wfc::verifyDecoded); anything else is a FAIL in the report.
#include <iterator>
#include <string>

#include "codec.h"
#include "wfc/verify.h"

namespace wfc_bench {
namespace {

struct ReconstructionName {
  wfc::Reconstruction reconstruction;
  const char* name;
};

// Every reconstruction the codec offers; a new one is one line here.
const ReconstructionName kReconstructions[] = {
    {wfc::Reconstruction::kPaper, "paper"},
    {wfc::Reconstruction::kPropagate, "propagate"},
};

class WfcCodec : public Codec {
 public:
  // keep_order_bits > 0: EncodeOptions::keep_order, measured at that q only.
  WfcCodec(int level, const ReconstructionName& reconstruction, int keep_order_bits = 0) {
    info_.family = "wfc";
    info_.level = level;
    info_.reconstruction = reconstruction.name;
    info_.name = "wfc-L" + std::to_string(level) + "-" + reconstruction.name;
    info_.must_be_exact = true;
    options_.level = level;
    options_.reconstruction = reconstruction.reconstruction;
    const wfc::EncodeOptions defaults;
    info_.is_default = level == defaults.level && reconstruction.reconstruction == defaults.reconstruction;
    info_.description = "wfc::encode at the named --level and reconstruction; verdict by wfc::verifyDecoded";
    if (keep_order_bits > 0) {
      options_.keep_order = true;
      info_.keep_order = true;
      info_.only_bits = keep_order_bits;
      info_.is_default = false;
      info_.name += "-keep";
      info_.description = "wfc::encode with keep_order (--keep-order) at q " + std::to_string(keep_order_bits) +
                          " only; verdict by wfc::verifyDecoded, which then also requires the input's vertex "
                          "order, face order and first corners";
    }
  }

  const CodecInfo& info() const override { return info_; }
  std::string libraryVersion() const override { return "wfc (this tree)"; }

  wfc::Status setInput(const wfc::Mesh& mesh, int bits) override {
    input_ = &mesh;
    options_.quantization_bits = bits;
    return wfc::Status::success();
  }

  wfc::Status encode(std::vector<uint8_t>& out) override { return wfc::encode(*input_, options_, out); }

  EncodedSizes sizesOf(const std::vector<uint8_t>& bytes) const override {
    EncodedSizes s;
    s.total = bytes.size();
    wfc::StreamInfo info;
    if (!wfc::readInfo(bytes.data(), bytes.size(), info).ok()) return s;
    // By stream name, so that a stream added to the format lands somewhere:
    // positions are geometry; side information that steers or repairs the
    // reconstruction (correction; hint = edge face counts and decision bits,
    // format-spec section 12) is corrections; the rest (edge, winding, order)
    // is connectivity.
    s.split = true;
    for (int k = 0; k < wfc::StreamInfo::kStreamCount; ++k) {
      const std::string name = info.stream_names[k];
      const uint64_t n = info.stored_bytes[k];
      if (name == "vertex") s.geometry += n;
      else if (name == "correction" || name == "hint") s.corrections += n;
      else s.connectivity += n;
      s.streams += (s.streams.empty() ? "" : ";") + name + ":" + std::to_string(n);
    }
    s.other = s.total - s.geometry - s.connectivity - s.corrections;
    s.streams += ";header:" + std::to_string(s.other);
    s.correction_count = int64_t(info.correction_count);
    for (int k = 0; k < wfc::StreamInfo::kStreamCount; ++k)
      if (std::string(info.stream_names[k]) == "order") s.order_bytes = int64_t(info.stored_bytes[k]);
    return s;
  }

  wfc::Status decode(const std::vector<uint8_t>& bytes) override {
    return wfc::decode(bytes.data(), bytes.size(), wfc::DecodeLimits{}, decoded_);
  }

  Verification verify() const override {
    Verification v;
    const wfc::Status st = wfc::verifyDecoded(*input_, options_, decoded_);
    v.ok = st.ok();
    v.message = st.message;
    v.grid_step = wfc::gridStep(*input_, options_);
    v.max_position_error = wfc::maxPositionError(*input_, options_, decoded_);
    v.changes = compareByCells(*input_, decoded_, CellGrid::wfcGrid(*input_, options_.quantization_bits));
    v.unchanged = v.ok && v.changes.unchanged();
    // verifyDecoded checks the order itself when keep_order is set.
    v.order_kept = options_.keep_order && v.ok ? 1 : 0;
    // Both checks must agree; if the benchmark's own comparison sees a change
    // that verifyDecoded accepted, one of the two is wrong and the report says so.
    if (v.ok && !v.changes.unchanged()) v.message = "verifyDecoded passed but cells differ: " + v.changes.summary();
    return v;
  }

  void releaseDecoded() override { decoded_ = wfc::Mesh{}; }
  void releaseInput() override { input_ = nullptr; }

 private:
  CodecInfo info_;
  wfc::EncodeOptions options_;
  const wfc::Mesh* input_ = nullptr;
  wfc::Mesh decoded_;
};

}  // namespace

std::vector<std::unique_ptr<Codec>> makeWfcCodecs(const std::vector<int>& levels) {
  std::vector<std::unique_ptr<Codec>> codecs;
  for (const ReconstructionName& r : kReconstructions)
    for (int level : levels) codecs.push_back(std::make_unique<WfcCodec>(level, r));
  return codecs;
}

std::unique_ptr<Codec> makeWfcKeepOrderCodec(int level, int bits) {
  return std::make_unique<WfcCodec>(level, kReconstructions[1], bits);
}

}  // namespace wfc_bench
