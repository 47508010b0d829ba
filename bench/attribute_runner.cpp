#include "attribute_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

namespace wfc_bench {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool isConstant(const wfc::VertexAttribute& a) {
  const size_t n = wfc::attributeTypeSize(a.type) * a.components;
  for (size_t i = n; i + n <= a.data.size(); i += n)
    if (std::memcmp(a.data.data(), a.data.data() + i, n) != 0) return false;
  return true;
}

// Encode, decode, verify: the untimed pass every stream goes through before
// anything of it is reported. decode_seconds: that one decode's time, to
// size the timed batches.
StreamResult roundTrip(AttributeCodec& codec, const wfc::Mesh& mesh, std::vector<uint8_t>& stream,
                       double& decode_seconds) {
  StreamResult r;
  stream.clear();
  decode_seconds = 0;
  wfc::Status st = codec.prepare(mesh);
  if (st.ok()) st = codec.encode(stream);
  if (!st.ok()) {
    r.error = std::string("encode: ") + wfc::errorName(st.code) + ": " + st.message;
    return r;
  }
  r.bytes = stream.size();
  const auto t0 = Clock::now();
  st = codec.decode(stream);
  decode_seconds = secondsSince(t0);
  if (!st.ok()) {
    r.error = std::string("decode: ") + wfc::errorName(st.code) + ": " + st.message;
    codec.releaseDecoded();
    return r;
  }
  r.check = codec.verify();
  codec.releaseDecoded();
  return r;
}

int batchFor(double seconds, const AttributeRunOptions& o) {
  if (!(seconds > 0)) return o.max_batch;
  return std::clamp(int(std::ceil(o.min_sample_seconds / seconds)), 1, o.max_batch);
}

}  // namespace

std::string StreamResult::verdict() const {
  if (!error.empty()) return "FAIL: " + error;
  std::string v = verdictName(check.verdict);
  if (!check.message.empty()) v += ": " + check.message;
  return v;
}

AttributeMeshResult measureAttributeMesh(const AttributeMesh& input, const AttributeSettings& settings,
                                         const AttributeRunOptions& options) {
  const wfc::Mesh& all = input.base.mesh;
  AttributeMeshResult r;
  r.name = input.base.name;
  r.source = input.base.source;
  r.group = input.base.group;
  r.note = input.base.note;
  r.vertices = all.vertexCount();
  r.faces = all.triangleCount();
  r.runs = options.runs;

  auto wfc = makeWfcAttributeCodec(settings);
  auto draco = makeDracoAttributeCodec(settings);
  wfc::Mesh bare;
  bare.positions = all.positions;
  bare.triangles = all.triangles;

  auto note = [&](const std::string& codec, const std::string& stream, const StreamResult& s) {
    if (s.failed()) r.failures.push_back(codec + " " + stream + ": " + s.verdict());
  };
  std::vector<uint8_t> wfc_bare, draco_bare, wfc_all, draco_all, scratch;
  double t_wfc_bare, t_draco_bare, t_wfc_all, t_draco_all, unused;
  r.wfc_bare = roundTrip(*wfc, bare, wfc_bare, t_wfc_bare);
  note(wfc->name(), "bare", r.wfc_bare);
  r.draco_bare = roundTrip(*draco, bare, draco_bare, t_draco_bare);
  note(draco->name(), "bare", r.draco_bare);
  r.wfc_all = roundTrip(*wfc, all, wfc_all, t_wfc_all);
  note(wfc->name(), "with all attributes", r.wfc_all);
  r.draco_all = roundTrip(*draco, all, draco_all, t_draco_all);
  note(draco->name(), "with all attributes", r.draco_all);

  wfc::StreamInfo info;
  const bool have_info = !r.wfc_all.failed() && wfc::readInfo(wfc_all.data(), wfc_all.size(), info).ok() &&
                         info.attributes.size() == all.attributes.size();
  const wfc::EncodeOptions wfc_options = wfcAttributeOptions(settings);
  for (size_t a = 0; a < all.attributes.size(); ++a) {
    const wfc::VertexAttribute& v = all.attributes[a];
    AttributeResult ar;
    ar.name = v.name;
    ar.note = a < input.attribute_notes.size() ? input.attribute_notes[a] : "";
    ar.kind = v.kind;
    ar.type = v.type;
    ar.components = v.components;
    ar.constant = isConstant(v);
    ar.wfc_bound = wfcAttributeBound(v, wfc_options).describe();
    ar.draco_bound = dracoAttributeBound(v, settings.bitsFor(v.kind)).describe();
    if (all.attributes.size() == 1) {
      ar.wfc_alone = r.wfc_all;
      ar.draco_alone = r.draco_all;
    } else {
      wfc::Mesh alone = bare;
      alone.attributes.push_back(v);
      const std::string label = "with " + v.name + " alone";
      ar.wfc_alone = roundTrip(*wfc, alone, scratch, unused);
      note(wfc->name(), label, ar.wfc_alone);
      ar.draco_alone = roundTrip(*draco, alone, scratch, unused);
      note(draco->name(), label, ar.draco_alone);
    }
    ar.wfc_bytes = int64_t(ar.wfc_alone.bytes) - int64_t(r.wfc_bare.bytes);
    ar.draco_bytes = int64_t(ar.draco_alone.bytes) - int64_t(r.draco_bare.bytes);
    if (have_info) {
      ar.wfc_stream_bytes = info.attributes[a].bytes;
      ar.wfc_coding = info.attributes[a].coding;
      ar.wfc_bits = info.attributes[a].bits;
    }
    if (a < r.wfc_all.check.worst.size()) ar.wfc_worst = r.wfc_all.check.worst[a];
    if (a < r.draco_all.check.worst.size()) ar.draco_worst = r.draco_all.check.worst[a];
    r.attributes.push_back(std::move(ar));
  }

  // Timed decodes: only of streams that passed their check.
  struct Timed {
    AttributeCodec* codec;
    const std::vector<uint8_t>* stream;
    bool ok;
    int* batch;
    double* best;
    double estimate;
  };
  Timed timed[] = {
      {wfc.get(), &wfc_all, !r.wfc_all.failed(), &r.batch_wfc_all, &r.wfc_decode_all, t_wfc_all},
      {draco.get(), &draco_all, !r.draco_all.failed(), &r.batch_draco_all, &r.draco_decode_all, t_draco_all},
      {wfc.get(), &wfc_bare, !r.wfc_bare.failed(), &r.batch_wfc_bare, &r.wfc_decode_bare, t_wfc_bare},
      {draco.get(), &draco_bare, !r.draco_bare.failed(), &r.batch_draco_bare, &r.draco_decode_bare, t_draco_bare},
  };
  for (Timed& t : timed) {
    *t.batch = batchFor(t.estimate, options);
    *t.best = 0;
  }
  for (int run = 0; run < options.runs; ++run)
    for (Timed& t : timed) {
      if (!t.ok) continue;
      double total = 0;
      for (int b = 0; b < *t.batch; ++b) {
        t.codec->releaseDecoded();  // every timed decode allocates its output afresh
        const auto t0 = Clock::now();
        t.codec->decode(*t.stream);
        total += secondsSince(t0);
      }
      t.codec->releaseDecoded();
      const double sample = total / *t.batch;
      if (*t.best == 0 || sample < *t.best) *t.best = sample;
    }
  return r;
}

}  // namespace wfc_bench
