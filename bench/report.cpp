#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace wfc_bench {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Three significant digits, for speeds and ratios spanning decades.
std::string sig3(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  const double a = std::fabs(v);
  if (a >= 100 || a == 0) std::snprintf(buf, sizeof buf, "%.0f", v);
  else if (a >= 10) std::snprintf(buf, sizeof buf, "%.1f", v);
  else if (a >= 1) std::snprintf(buf, sizeof buf, "%.2f", v);
  else std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string general(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

double bitsPerVertex(uint64_t bytes, uint64_t vertices) { return vertices ? 8.0 * double(bytes) / double(vertices) : 0; }
double mtriPerSecond(uint64_t faces, double seconds) { return seconds > 0 ? double(faces) / seconds / 1e6 : 0; }
double mib(int64_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

std::string csvQuoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string samples(const std::vector<double>& seconds) {
  std::string s;
  for (double t : seconds) s += (s.empty() ? "" : ";") + general(t * 1e3);
  return s;
}

std::string mdEscape(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

const CodecResult* find(const MeshResult& m, const std::string& name) {
  for (const CodecResult& c : m.codecs)
    if (c.info.name == name) return &c;
  return nullptr;
}

bool usable(const CodecResult* c) { return c && !c->failed() && !c->decode_seconds.empty(); }

struct GeoMean {
  double log_sum = 0;
  int n = 0;
  void add(double v) {
    if (v > 0 && std::isfinite(v)) {
      log_sum += std::log(v);
      ++n;
    }
  }
  double value() const { return n ? std::exp(log_sum / n) : NAN; }
};

// Codec names in measuring order, and the wfc ones.
std::vector<CodecInfo> codecInfos(const std::vector<MeshResult>& results) {
  std::vector<CodecInfo> infos;
  std::set<std::string> seen;
  for (const MeshResult& m : results)
    for (const CodecResult& c : m.codecs)
      if (seen.insert(c.info.name).second) infos.push_back(c.info);
  return infos;
}

// The meshes the summary averages over: corpus meshes with enough faces, or
// (no corpus, as in --quick) every mesh with enough faces.
std::vector<const MeshResult*> summarySet(const std::vector<MeshResult>& results, int bits, std::string& what) {
  bool have_corpus = false;
  for (const MeshResult& m : results) have_corpus |= m.source == "corpus";
  std::vector<const MeshResult*> set;
  for (const MeshResult& m : results)
    if (m.bits == bits && m.faces >= kSummaryMinFaces && (!have_corpus || m.source == "corpus")) set.push_back(&m);
  what = have_corpus ? "corpus meshes" : "meshes";
  return set;
}

}  // namespace

bool writeCsv(const std::string& path, const std::vector<MeshResult>& results) {
  std::ofstream out(path);
  if (!out) return false;
  out << "mesh,source,vertices,faces,q,codec,family,level,reconstruction,verdict,exact,bytes,bpv,bpv_connectivity,"
         "bpv_geometry,bpv_corrections,bpv_other,corrections,encode_ms,decode_ms,encode_mtri_s,decode_mtri_s,"
         "encode_peak_bytes,decode_peak_bytes,max_error,grid_step,max_error_over_step,decoded_vertices,decoded_faces,"
         "vertices_added,unreferenced_dropped,faces_dropped,faces_dropped_degenerate,faces_added,faces_reoriented,"
         "vertices_off_grid,runs,encode_batch,decode_batch,encode_ms_samples,decode_ms_samples,streams\n";
  for (const MeshResult& m : results)
    for (const CodecResult& c : m.codecs) {
      const bool ran = c.error.empty();
      const bool timed = !c.decode_seconds.empty();
      const Verification& v = c.verification;
      const MeshChanges& ch = v.changes;
      auto split = [&](uint64_t bytes) { return ran && c.sizes.split ? general(bitsPerVertex(bytes, m.vertices)) : ""; };
      auto peak = [&](int64_t b) { return ran && b >= 0 ? std::to_string(b) : std::string(); };
      const bool checked = ran && v.ok;
      out << csvQuoted(m.name) << ',' << m.source << ',' << m.vertices << ',' << m.faces << ',' << m.bits << ','
          << c.info.name << ',' << c.info.family << ',' << c.info.level << ',' << c.info.reconstruction << ','
          << csvQuoted(c.verdict()) << ',' << (ran && v.ok && v.unchanged ? 1 : 0) << ','
          << (ran ? std::to_string(c.sizes.total) : "") << ','
          << (ran ? general(bitsPerVertex(c.sizes.total, m.vertices)) : "") << ',' << split(c.sizes.connectivity) << ','
          << split(c.sizes.geometry) << ',' << split(c.sizes.corrections) << ',' << split(c.sizes.other) << ','
          << (ran && c.sizes.correction_count >= 0 ? std::to_string(c.sizes.correction_count) : "") << ','
          << (timed ? general(c.medianEncodeSeconds() * 1e3) : "") << ','
          << (timed ? general(c.medianDecodeSeconds() * 1e3) : "") << ','
          << (timed ? general(mtriPerSecond(m.faces, c.medianEncodeSeconds())) : "") << ','
          << (timed ? general(mtriPerSecond(m.faces, c.medianDecodeSeconds())) : "") << ','
          << peak(c.encode_peak_bytes) << ',' << peak(c.decode_peak_bytes) << ','
          << (checked ? general(v.max_position_error) : "") << ',' << (checked ? general(v.grid_step) : "") << ','
          << (checked && v.grid_step > 0 ? general(v.max_position_error / v.grid_step) : "") << ','
          << (checked ? std::to_string(ch.decoded_vertices) : "") << ','
          << (checked ? std::to_string(ch.decoded_faces) : "") << ','
          << (checked ? std::to_string(ch.referenced_vertex_delta) : "") << ','
          << (checked ? std::to_string(ch.unreferenced_dropped) : "") << ','
          << (checked ? std::to_string(ch.faces_dropped) : "") << ','
          << (checked ? std::to_string(ch.faces_dropped_degenerate) : "") << ','
          << (checked ? std::to_string(ch.faces_added) : "") << ','
          << (checked ? std::to_string(ch.faces_reoriented) : "") << ','
          << (checked ? std::to_string(ch.vertices_off_grid) : "") << ',' << (timed ? m.runs : 0) << ','
          << c.encode_batch << ',' << c.decode_batch << ',' << samples(c.encode_seconds) << ','
          << samples(c.decode_seconds) << ',' << (ran ? c.sizes.streams : "") << '\n';
    }
  return bool(out);
}

// The targets of the compression issue, read off the summary's geometric
// means: size of wfc's best level <= 0.85 x Draco cl 10; decode speed of
// wfc's default >= 4 x Draco cl 7, its encode speed >= Draco cl 7's; and for
// each Draco level one wfc codec both smaller and faster to decode.
void writeTargets(std::ostringstream& md, const std::vector<MeshResult>& results, const RunMetadata& meta,
                  const std::vector<CodecInfo>& wfc_infos, const std::vector<CodecInfo>& draco_infos) {
  struct Ratios {
    double size = NAN, decode = NAN, encode = NAN;
  };
  auto ratios = [&](const CodecInfo& w, const CodecInfo& d, int bits) {
    std::string what;
    GeoMean size, decode, encode;
    for (const MeshResult* m : summarySet(results, bits, what)) {
      const CodecResult *wr = find(*m, w.name), *dr = find(*m, d.name);
      if (!usable(wr) || !usable(dr)) continue;
      size.add(double(wr->sizes.total) / double(dr->sizes.total));
      decode.add(dr->medianDecodeSeconds() / wr->medianDecodeSeconds());
      encode.add(dr->medianEncodeSeconds() / wr->medianEncodeSeconds());
    }
    return Ratios{size.value(), decode.value(), encode.value()};
  };
  auto verdict = [](bool met) { return met ? "**met**" : "**missed**"; };
  const CodecInfo *cl7 = nullptr, *cl10 = nullptr, *default_wfc = nullptr;
  for (const CodecInfo& d : draco_infos) {
    if (d.level == 7) cl7 = &d;
    if (d.level == 10) cl10 = &d;
  }
  for (const CodecInfo& w : wfc_infos)
    if (w.is_default) default_wfc = &w;
  if (!cl7 || !cl10 || !default_wfc) return;
  md << "Targets (issue 5), from the geometric means above:\n\n";
  for (int bits : meta.bits) {
    const CodecInfo* best = nullptr;
    double best_size = INFINITY;
    for (const CodecInfo& w : wfc_infos) {
      const double r = ratios(w, *cl10, bits).size;
      if (r < best_size) best_size = r, best = &w;
    }
    const Ratios def = ratios(*default_wfc, *cl7, bits);
    md << "- q " << bits << ": size of the best wfc (" << (best ? best->name : "-") << ") / " << cl10->name << " "
       << fixed(best_size, 3) << ", target <= 0.85: " << verdict(best_size <= 0.85) << "; decode speed "
       << default_wfc->name << " / " << cl7->name << " " << sig3(def.decode) << "x, target >= 4: "
       << verdict(def.decode >= 4) << "; encode speed " << sig3(def.encode) << "x, target >= 1: "
       << verdict(def.encode >= 1) << "; dominating wfc codec (smaller and faster to decode) per Draco level:";
    for (const CodecInfo& d : draco_infos) {
      std::string dominating = "none";
      for (const CodecInfo& w : wfc_infos) {
        const Ratios r = ratios(w, d, bits);
        if (r.size < 1 && r.decode > 1) {
          dominating = w.name;
          break;
        }
      }
      md << ' ' << d.name << ": " << dominating << ';';
    }
    md << "\n";
  }
  md << "\n";
}

// Issue 5's fallback when a target is missed: where the bits go, wfc's
// streams against Draco's, on the summary's meshes. Draco's split is its
// connectivity step's byte range (bench/peers/draco_peer.cpp); a mean is
// shown only where every mesh of the set was split.
void writeBitBudget(std::ostringstream& md, const std::vector<MeshResult>& results, const RunMetadata& meta,
                    const std::vector<CodecInfo>& wfc_infos, const std::vector<CodecInfo>& draco_infos) {
  std::vector<const CodecInfo*> rows;
  for (const CodecInfo& w : wfc_infos)
    if (w.is_default) rows.push_back(&w);
  for (const CodecInfo& d : draco_infos)
    if (d.level == 7 || d.level == 10) rows.push_back(&d);
  if (rows.size() < 2) return;
  md << "### Bit budget against Draco\n\n";
  md << "Bits per vertex, arithmetic means over the summary's meshes (the parts add up to the total). wfc: "
        "connectivity = edge + winding + order streams, geometry = vertex stream, corrections = correction + hint "
        "streams, header = the 120-byte header and the zstd frames. Draco: connectivity = the bytes its "
        "EncodeConnectivity step writes (edgebreaker symbols and their entropy coding), geometry = everything after "
        "it (the position attribute with its prediction scheme), header = everything before it; the split is taken "
        "from a second, untimed encoding through Draco's own encoder classes and used only when that encoding is "
        "byte for byte the measured stream.\n\n";
  md << "| q | codec | n | header | connectivity | geometry | corrections | total |\n"
        "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (int bits : meta.bits) {
    std::string what;
    const std::vector<const MeshResult*> set = summarySet(results, bits, what);
    for (const CodecInfo* info : rows) {
      double parts[5] = {0, 0, 0, 0, 0};
      int n = 0, n_split = 0;
      for (const MeshResult* m : set) {
        const CodecResult* c = find(*m, info->name);
        if (!usable(c)) continue;
        ++n;
        parts[4] += bitsPerVertex(c->sizes.total, m->vertices);
        if (!c->sizes.split) continue;
        ++n_split;
        parts[0] += bitsPerVertex(c->sizes.other, m->vertices);
        parts[1] += bitsPerVertex(c->sizes.connectivity, m->vertices);
        parts[2] += bitsPerVertex(c->sizes.geometry, m->vertices);
        parts[3] += bitsPerVertex(c->sizes.corrections, m->vertices);
      }
      if (!n) continue;
      md << "| " << bits << " | " << info->name << " | " << n;
      for (int k = 0; k < 4; ++k) md << " | " << (n_split == n ? fixed(parts[k] / n, 2) : std::string("-"));
      md << " | " << fixed(parts[4] / n, 2) << " |\n";
    }
  }
  md << "\nWhat was tried on each stream, with its measured effect, and the remaining gap: "
        "[COMPRESSION.md](COMPRESSION.md).\n\n";
}

bool writeMarkdown(const std::string& path, const std::vector<MeshResult>& results,
                   const std::vector<LoadFailure>& failures, const RunMetadata& meta) {
  std::ostringstream md;
  const std::vector<CodecInfo> infos = codecInfos(results);
  std::vector<CodecInfo> wfc_infos, draco_infos;
  for (const CodecInfo& i : infos) {
    if (i.family == "wfc") wfc_infos.push_back(i);
    if (i.family == "draco") draco_infos.push_back(i);
  }

  md << "# wfc benchmark results\n\n";
  md << "Generated by `" << meta.command_line << "` on " << meta.date << " (" << formatDuration(meta.elapsed_seconds)
     << ")";
  if (!meta.note.empty()) md << ", " << meta.note;
  md << ".\n\n";
  md << "Machine: " << meta.machine << "; load average at the start " << meta.load_at_start << ", at the end "
     << meta.load_at_end
     << (meta.shared_machine ? " (above the core count: other jobs shared the machine, times are noisier)" : "")
     << ". Libraries: ";
  for (size_t i = 0; i < meta.library_versions.size(); ++i) md << (i ? ", " : "") << meta.library_versions[i];
  md << ".\n\n";
  md << "Every codec runs in this process on the same input mesh at the same quantization (q bits, Draco's grid: "
        "the largest bounding-box extent in 2^q - 1 steps). Each mesh is first encoded, decoded and checked once per "
        "codec; then " << meta.options.runs << " timed runs (" << meta.options.large_runs << " for meshes of "
     << meta.options.large_faces << " faces or more), each run timing every codec in turn. Times are medians; calls "
        "shorter than " << fixed(meta.options.min_sample_seconds * 1e3, 0) << " ms are repeated and averaged within "
        "one sample. Bits per vertex are stored bytes * 8 / input vertices. Peak memory is the heap a call needs "
        "beyond what was live when it started, counting every malloc in the process (operator new, zstd's contexts); "
     << (meta.memory_tracking ? "" : "**not measured in this build (sanitizers)**; ")
     << "see README.md for the method and how to read the tables.\n\n";
  if (!meta.meshopt_available)
    md << "**meshoptimizer was not found when this benchmark was built; its columns are missing.**\n\n";
  md << "Codecs:\n\n";
  for (size_t i = 0; i < infos.size(); ++i) {
    if (i && infos[i].description == infos[i - 1].description) continue;
    std::string names;
    for (size_t j = i; j < infos.size() && infos[j].description == infos[i].description; ++j)
      names += (names.empty() ? "`" : ", `") + infos[j].name + "`";
    md << "- " << names << ": " << infos[i].description << ".\n";
  }
  md << '\n';
  for (const std::string& n : meta.large_notes) md << "Large mesh: " << n << ".\n\n";
  md << "![size against decode speed](pareto.png)\n\n";

  // Verification.
  md << "## Verification\n\n";
  int wfc_total = 0, wfc_exact = 0;
  std::vector<std::string> fails;
  for (const MeshResult& m : results)
    for (const CodecResult& c : m.codecs) {
      if (!c.info.must_be_exact) continue;
      ++wfc_total;
      if (!c.failed()) ++wfc_exact;
      else fails.push_back("| " + mdEscape(m.name) + " | " + std::to_string(m.bits) + " | " + c.info.name + " | " +
                           mdEscape(c.verdict()) + " |");
    }
  md << "wfc: " << wfc_exact << " of " << wfc_total
     << " round trips (mesh x q x level x reconstruction) give back exactly the input (wfc::verifyDecoded).";
  if (fails.empty()) md << " No failures.\n\n";
  else {
    md << " **" << fails.size() << " FAILED:**\n\n| mesh | q | codec | verdict |\n| --- | --- | --- | --- |\n";
    for (const std::string& f : fails) md << f << '\n';
    md << '\n';
  }
  md << "Peers are not required to be exact; the decoded mesh is compared with the input as cells (vertex count, "
        "face multiset as triples of quantized positions, winding) and what changed is listed below.\n\n";
  md << "| codec | exact | changed | error |\n| --- | --- | --- | --- |\n";
  for (const CodecInfo& info : infos) {
    if (info.must_be_exact) continue;
    int exact = 0, changed = 0, error = 0;
    for (const MeshResult& m : results)
      if (const CodecResult* c = find(m, info.name)) {
        if (!c->error.empty() || !c->verification.ok) ++error;
        else if (c->verification.unchanged) ++exact;
        else ++changed;
      }
    md << "| " << info.name << " | " << exact << " | " << changed << " | " << error << " |\n";
  }
  md << '\n';

  // Summary against Draco.
  md << "## Summary: wfc against Draco\n\n";
  {
    std::string what;
    summarySet(results, meta.bits.empty() ? 14 : meta.bits[0], what);
    md << "Geometric means over the " << what << " with at least " << kSummaryMinFaces
       << " faces (large generated meshes are in their own table below). Size ratio = wfc bytes / Draco bytes "
          "(below 1: wfc is smaller). Decode speed ratio = wfc decoded triangles per second / Draco's (above 1: wfc "
          "decodes faster). Encode speed ratio likewise. n = meshes in the mean (both codecs ran; a wfc FAIL is "
          "left out and listed above).\n\n";
  }
  // The headline: wfc's defaults against draco_encoder's default level, 7.
  for (const CodecInfo& w : wfc_infos) {
    if (!w.is_default) continue;
    for (const CodecInfo& d : draco_infos) {
      if (d.level != 7) continue;
      md << "**Headline** (" << w.name << ", wfc's default level and reconstruction, against " << d.name
         << ", draco_encoder's default):";
      for (int bits : meta.bits) {
        std::string what;
        GeoMean size, decode;
        for (const MeshResult* m : summarySet(results, bits, what)) {
          const CodecResult *wr = find(*m, w.name), *dr = find(*m, d.name);
          if (!usable(wr) || !usable(dr)) continue;
          size.add(double(wr->sizes.total) / double(dr->sizes.total));
          decode.add(dr->medianDecodeSeconds() / wr->medianDecodeSeconds());
        }
        md << " at q " << bits << " wfc is " << fixed(size.value(), 2) << "x Draco's size and decodes at "
           << sig3(decode.value()) << "x its speed (" << size.n << " meshes);";
      }
      md << " geometric means.\n\n";
    }
  }
  md << "| wfc | q | n |";
  for (const auto& d : draco_infos) md << " size / " << d.name << " |";
  for (const auto& d : draco_infos) md << " decode speed / " << d.name << " |";
  for (const auto& d : draco_infos) md << " encode speed / " << d.name << " |";
  md << "\n| --- | --- | --- |";
  for (size_t i = 0; i < 3 * draco_infos.size(); ++i) md << " --- |";
  md << '\n';
  for (int bits : meta.bits) {
    std::string what;
    const std::vector<const MeshResult*> set = summarySet(results, bits, what);
    for (const CodecInfo& w : wfc_infos) {
      std::vector<GeoMean> size(draco_infos.size()), decode(draco_infos.size()), encode(draco_infos.size());
      int n = 0;
      for (const MeshResult* m : set) {
        const CodecResult* wr = find(*m, w.name);
        if (!usable(wr)) continue;
        bool counted = false;
        for (size_t d = 0; d < draco_infos.size(); ++d) {
          const CodecResult* dr = find(*m, draco_infos[d].name);
          if (!usable(dr)) continue;
          size[d].add(double(wr->sizes.total) / double(dr->sizes.total));
          decode[d].add(dr->medianDecodeSeconds() / wr->medianDecodeSeconds());
          encode[d].add(dr->medianEncodeSeconds() / wr->medianEncodeSeconds());
          counted = true;
        }
        n += counted;
      }
      md << "| " << w.name << " | " << bits << " | " << n << " |";
      for (const auto& g : size) md << ' ' << fixed(g.value(), 3) << " |";
      for (const auto& g : decode) md << ' ' << sig3(g.value()) << " |";
      for (const auto& g : encode) md << ' ' << sig3(g.value()) << " |";
      md << '\n';
    }
  }
  md << '\n';
  writeTargets(md, results, meta, wfc_infos, draco_infos);
  writeBitBudget(md, results, meta, wfc_infos, draco_infos);

  // Every codec over the same meshes.
  md << "## All codecs\n\n";
  md << "Over the same meshes as the summary. Bits per vertex are arithmetic means over the meshes (so that the "
        "parts add up to the total; connectivity, geometry and corrections only where the codec's stream can be "
        "split honestly: wfc's vertex stream = geometry, edge + winding + order = connectivity, correction + "
        "hint = corrections; meshopt index vs vertex buffer; naive index vs position array; Draco its "
        "connectivity step vs the attribute data after it, as in the bit budget above; headers make up the rest). Speeds and memory per face are geometric means. Worst error / step: the largest "
        "|decoded - input| coordinate over all these meshes in grid steps (0.5 is exact rounding to the grid; a "
        "little more is float32 rounding of the decoded value, which verifyDecoded allows).\n\n";
  md << "| codec | q | n | bits/vertex | connectivity | geometry | corrections | decode Mtri/s | encode Mtri/s | "
        "decode heap bytes/face | encode heap bytes/face | worst error / step |\n| --- | --- | --- | --- | --- | --- | --- "
        "| --- | --- | --- | --- | --- |\n";
  for (int bits : meta.bits) {
    std::string what;
    const std::vector<const MeshResult*> set = summarySet(results, bits, what);
    for (const CodecInfo& info : infos) {
      double total = 0, conn = 0, geom = 0, corr = 0;
      int n = 0, n_split = 0;
      GeoMean dec, enc, dec_mem, enc_mem;
      double worst_error = 0;
      for (const MeshResult* m : set) {
        const CodecResult* c = find(*m, info.name);
        if (!usable(c)) continue;
        ++n;
        if (c->verification.grid_step > 0)
          worst_error = std::max(worst_error, c->verification.max_position_error / c->verification.grid_step);
        total += bitsPerVertex(c->sizes.total, m->vertices);
        if (c->sizes.split) {
          ++n_split;
          conn += bitsPerVertex(c->sizes.connectivity, m->vertices);
          geom += bitsPerVertex(c->sizes.geometry, m->vertices);
          corr += bitsPerVertex(c->sizes.corrections, m->vertices);
        }
        dec.add(mtriPerSecond(m->faces, c->medianDecodeSeconds()));
        enc.add(mtriPerSecond(m->faces, c->medianEncodeSeconds()));
        if (c->decode_peak_bytes > 0) dec_mem.add(double(c->decode_peak_bytes) / double(m->faces));
        if (c->encode_peak_bytes > 0) enc_mem.add(double(c->encode_peak_bytes) / double(m->faces));
      }
      if (!n) continue;
      auto part = [&](double v) { return n_split == n ? fixed(v / n, 2) : std::string("-"); };
      md << "| " << info.name << " | " << bits << " | " << n << " | " << fixed(total / n, 2) << " | " << part(conn)
         << " | " << part(geom) << " | " << part(corr) << " | " << sig3(dec.value()) << " | " << sig3(enc.value())
         << " | " << sig3(dec_mem.value()) << " | " << sig3(enc_mem.value()) << " | " << fixed(worst_error, 3)
         << " |\n";
    }
  }
  md << '\n';

  // Large meshes.
  bool any_large = false;
  for (const MeshResult& m : results) any_large |= m.source == "large";
  if (any_large) {
    md << "## Large meshes\n\n![time and memory against mesh size](scaling.png)\n\n";
    md << "| mesh | faces | q | codec | bits/vertex | encode ms | decode ms | decode Mtri/s | encode heap MiB | "
          "decode heap MiB | verdict |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const MeshResult& m : results) {
      if (m.source != "large") continue;
      for (const CodecResult& c : m.codecs) {
        md << "| " << m.name << " | " << m.faces << " | " << m.bits << " | " << c.info.name << " | ";
        if (!usable(&c)) {
          md << "- | - | - | - | - | - | " << mdEscape(c.verdict()) << " |\n";
          continue;
        }
        md << fixed(bitsPerVertex(c.sizes.total, m.vertices), 2) << " | " << sig3(c.medianEncodeSeconds() * 1e3)
           << " | " << sig3(c.medianDecodeSeconds() * 1e3) << " | "
           << sig3(mtriPerSecond(m.faces, c.medianDecodeSeconds())) << " | "
           << (c.encode_peak_bytes >= 0 ? sig3(mib(c.encode_peak_bytes)) : "n/a") << " | "
           << (c.decode_peak_bytes >= 0 ? sig3(mib(c.decode_peak_bytes)) : "n/a") << " | " << mdEscape(c.verdict())
           << " |\n";
      }
    }
    md << '\n';
  } else {
    md << "![time and memory against mesh size](scaling.png)\n\n";
  }

  // Per-mesh tables.
  auto perMesh = [&](const std::string& title, const std::string& intro, auto value) {
    md << "## Per mesh: " << title << "\n\n" << intro << "\n\n| mesh | V | F | q |";
    for (const CodecInfo& i : infos) md << ' ' << i.name << " |";
    md << "\n| --- | --- | --- | --- |";
    for (size_t i = 0; i < infos.size(); ++i) md << " --- |";
    md << '\n';
    for (const MeshResult& m : results) {
      md << "| " << mdEscape(m.name) << " | " << m.vertices << " | " << m.faces << " | " << m.bits << " |";
      for (const CodecInfo& i : infos) {
        const CodecResult* c = find(m, i.name);
        if (!c) md << " |";
        else if (c->failed()) md << (c->info.must_be_exact ? " **FAIL** |" : " error |");
        else md << ' ' << value(m, *c) << (c->verification.unchanged ? "" : "*") << " |";
      }
      md << '\n';
    }
    md << '\n';
  };
  perMesh("bits per vertex", "![bits per vertex per mesh](bpv_per_mesh.png)\n\n* = the peer changed the mesh (see "
          "below). FAIL = wfc did not give back its input.",
          [&](const MeshResult& m, const CodecResult& c) { return fixed(bitsPerVertex(c.sizes.total, m.vertices), 2); });
  perMesh("decode speed", "Million decoded triangles per second (median).",
          [&](const MeshResult& m, const CodecResult& c) {
            return c.decode_seconds.empty() ? std::string("-") : sig3(mtriPerSecond(m.faces, c.medianDecodeSeconds()));
          });
  perMesh("encode speed", "Million input triangles encoded per second (median).",
          [&](const MeshResult& m, const CodecResult& c) {
            return c.encode_seconds.empty() ? std::string("-") : sig3(mtriPerSecond(m.faces, c.medianEncodeSeconds()));
          });

  // What the peers changed, one row per mesh, codec and change (q merged).
  md << "## What the peers changed\n\n";
  md << "Counted on cells: \"faces dropped\" are input faces (as cell triples) missing from the decoded mesh "
        "(\"degenerate\": with a repeated vertex), \"faces added\" the reverse, \"reoriented\" faces decoded with "
        "the other winding, \"vertices added\" referenced vertices the codec created (Draco splits non-manifold "
        "vertices), \"merged\" the reverse, \"unreferenced vertices dropped\" vertices no face uses that did not "
        "survive. The Draco mesh is built from the arrays without deduplication, so equal positions stay separate "
        "vertices as they are in wfc's input.\n\n";
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<int>> changes;
  std::vector<std::tuple<std::string, std::string, std::string>> order;
  for (const MeshResult& m : results)
    for (const CodecResult& c : m.codecs) {
      if (c.info.must_be_exact || c.failed() || !c.verification.ok || c.verification.unchanged) continue;
      auto key = std::make_tuple(m.name, c.info.name, c.verification.changes.summary());
      if (!changes.count(key)) order.push_back(key);
      changes[key].push_back(m.bits);
    }
  if (order.empty()) md << "Nothing: every peer gave back every mesh unchanged.\n\n";
  else {
    md << "| mesh | codec | q | change |\n| --- | --- | --- | --- |\n";
    for (const auto& key : order) {
      std::string qs;
      for (int b : changes[key]) qs += (qs.empty() ? "" : ", ") + std::to_string(b);
      md << "| " << mdEscape(std::get<0>(key)) << " | " << std::get<1>(key) << " | " << qs << " | "
         << mdEscape(std::get<2>(key)) << " |\n";
    }
    md << '\n';
  }
  bool any_error = false;
  for (const MeshResult& m : results)
    for (const CodecResult& c : m.codecs)
      if (!c.info.must_be_exact && (!c.error.empty() || !c.verification.ok)) {
        if (!any_error) md << "Peer errors:\n\n| mesh | q | codec | error |\n| --- | --- | --- | --- |\n";
        any_error = true;
        md << "| " << mdEscape(m.name) << " | " << m.bits << " | " << c.info.name << " | " << mdEscape(c.verdict())
           << " |\n";
      }
  if (any_error) md << '\n';

  md << "## Files that did not load\n\n";
  if (failures.empty()) md << "None.\n";
  else {
    md << "| file | error |\n| --- | --- |\n";
    for (const LoadFailure& f : failures) md << "| " << mdEscape(f.name) << " | " << mdEscape(f.error) << " |\n";
  }

  std::ofstream out(path);
  out << md.str();
  return bool(out);
}

}  // namespace wfc_bench
