// Where the propagating reconstruction (format-spec 6.4.4) gets its
// decisions: the encoder answers from the input and records the answers,
// which become the hint stream's decision bits (12); the decoder replays
// them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wfc {

// Answers "is this candidate a face?" when the propagation is stuck. The
// encoder answers from the input and records the answers; the decoder reads
// them back from the hint stream.
class DecisionSource {
 public:
  virtual ~DecisionSource() = default;
  virtual bool isFace(uint32_t candidate) = 0;
};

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

}  // namespace wfc
