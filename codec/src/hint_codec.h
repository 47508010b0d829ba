// The hint stream (format-spec section 12): side information for the
// propagating reconstruction. Edge face counts, for the edges the encoder
// chose to list, replace the two-faces-per-edge prior; decision bits answer,
// in the order it asks, for each candidate the propagation could not settle.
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

struct EdgeFaceCount {
  uint32_t edge;   // edge id
  uint32_t faces;  // distinct faces on the edge, never 2 (the default)
};

struct Hints {
  std::vector<EdgeFaceCount> edge_face_counts;  // ascending edge ids
  std::vector<uint8_t> decisions;               // one per asked candidate, 0 or 1
};

// Per-edge face counts the reconstruction assumes: 2 unless listed. Empty
// when nothing is listed (every count is 2).
std::vector<uint32_t> edgeFaceNeeds(uint32_t edge_count, const std::vector<EdgeFaceCount>& listed);

void writeHints(const Hints& hints, std::vector<uint8_t>& out);
// At most one decision per candidate; listed edges below edge_count.
Status readHints(const uint8_t* data, size_t size, uint32_t edge_count, uint64_t candidate_count, Hints& hints);

}  // namespace wfc
