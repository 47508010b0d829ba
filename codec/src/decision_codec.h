// The decision stream (format-spec section 12): one bit per candidate that
// the propagating reconstruction could not settle, in the order it asks.
#pragma once

#include <cstdint>
#include <vector>

#include "reconstruction.h"
#include "wfc/wfc.h"

namespace wfc {

// Encoder: answers from the input's faces and records each answer.
class RecordingDecisions : public DecisionSource {
 public:
  explicit RecordingDecisions(const std::vector<uint32_t>& faces_per_candidate) : want_(faces_per_candidate) {}
  bool isFace(uint32_t candidate) override {
    bool face = want_[candidate] > 0;
    bits_.push_back(face);
    return face;
  }
  const std::vector<uint8_t>& bits() const { return bits_; }

 private:
  const std::vector<uint32_t>& want_;
  std::vector<uint8_t> bits_;
};

// Decoder: replays the recorded bits. Asking past the end answers "no" and
// marks the stream short, which the decoder reports after reconstruction.
class ReplayedDecisions : public DecisionSource {
 public:
  explicit ReplayedDecisions(const std::vector<uint8_t>& bits) : bits_(bits) {}
  bool isFace(uint32_t) override {
    if (next_ == bits_.size()) {
      short_ = true;
      return false;
    }
    return bits_[next_++] != 0;
  }
  bool ranShort() const { return short_; }
  bool usedAll() const { return next_ == bits_.size(); }

 private:
  const std::vector<uint8_t>& bits_;
  size_t next_ = 0;
  bool short_ = false;
};

// A decoder without decisions (the paper's reconstruction never asks).
class NoDecisions : public DecisionSource {
 public:
  bool isFace(uint32_t) override {
    asked_ = true;
    return false;
  }
  bool asked() const { return asked_; }

 private:
  bool asked_ = false;
};

void writeDecisions(const std::vector<uint8_t>& bits, std::vector<uint8_t>& out);
// At most max_count decisions (one per candidate).
Status readDecisions(const uint8_t* data, size_t size, uint64_t max_count, std::vector<uint8_t>& bits);

}  // namespace wfc
