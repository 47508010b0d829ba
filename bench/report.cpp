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
// (no corpus, as in --quick) every mesh with enough faces that is not a
// family mesh (the families have their own means).
std::vector<const MeshResult*> summarySet(const std::vector<MeshResult>& results, int bits, std::string& what) {
  bool have_corpus = false;
  for (const MeshResult& m : results) have_corpus |= m.source == "corpus";
  std::vector<const MeshResult*> set;
  for (const MeshResult& m : results)
    if (m.bits == bits && m.faces >= kSummaryMinFaces &&
        (have_corpus ? m.source == "corpus" : m.source != "family" && m.source != "large"))
      set.push_back(&m);
  what = have_corpus ? "corpus meshes" : "meshes";
  return set;
}

// The family meshes with enough faces at q bits; group empty: every family.
std::vector<const MeshResult*> familySet(const std::vector<MeshResult>& results, int bits,
                                         const std::string& group = "") {
  std::vector<const MeshResult*> set;
  for (const MeshResult& m : results)
    if (m.bits == bits && m.source == "family" && m.faces >= kSummaryMinFaces && (group.empty() || m.group == group))
      set.push_back(&m);
  return set;
}

// Family names in the order the run met them.
std::vector<std::string> familyGroups(const std::vector<MeshResult>& results) {
  std::vector<std::string> groups;
  for (const MeshResult& m : results)
    if (m.source == "family" && std::find(groups.begin(), groups.end(), m.group) == groups.end())
      groups.push_back(m.group);
  return groups;
}

// Geometric means of a wfc codec against a Draco codec over a set.
struct Ratios {
  double size = NAN, decode = NAN, encode = NAN;
  int n = 0;
};

Ratios ratiosOver(const std::vector<const MeshResult*>& set, const std::string& wfc_name,
                  const std::string& draco_name) {
  GeoMean size, decode, encode;
  for (const MeshResult* m : set) {
    const CodecResult *wr = find(*m, wfc_name), *dr = find(*m, draco_name);
    if (!usable(wr) || !usable(dr)) continue;
    size.add(double(wr->sizes.total) / double(dr->sizes.total));
    decode.add(dr->medianDecodeSeconds() / wr->medianDecodeSeconds());
    encode.add(dr->medianEncodeSeconds() / wr->medianEncodeSeconds());
  }
  return Ratios{size.value(), decode.value(), encode.value(), size.n};
}

}  // namespace

bool writeCsv(const std::string& path, const std::vector<MeshResult>& results) {
  std::ofstream out(path);
  if (!out) return false;
  out << "mesh,source,vertices,faces,q,codec,family,level,reconstruction,verdict,exact,bytes,bpv,bpv_connectivity,"
         "bpv_geometry,bpv_corrections,bpv_other,corrections,encode_ms,decode_ms,encode_mtri_s,decode_mtri_s,"
         "encode_peak_bytes,decode_peak_bytes,max_error,grid_step,max_error_over_step,decoded_vertices,decoded_faces,"
         "vertices_added,unreferenced_dropped,faces_dropped,faces_dropped_degenerate,faces_added,faces_reoriented,"
         "vertices_off_grid,runs,encode_batch,decode_batch,encode_ms_samples,decode_ms_samples,streams,mesh_family,"
         "keep_order,bpv_order,order_kept\n";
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
          << samples(c.decode_seconds) << ',' << (ran ? c.sizes.streams : "") << ',' << m.group << ','
          << (c.info.keep_order ? 1 : 0) << ','
          << (ran && c.sizes.order_bytes >= 0 ? general(bitsPerVertex(uint64_t(c.sizes.order_bytes), m.vertices)) : "")
          << ',' << (checked && v.order_kept >= 0 ? std::to_string(v.order_kept) : "") << '\n';
    }
  return bool(out);
}

// Issue 12's targets ("decode faster than Draco"), on the corpus meshes with
// at least 1000 faces and on the families, at every q of the run, for wfc's
// default codec against draco_encoder's default level: target 1, decode
// speed >= 2x Draco cl 7's, at a size <= 0.89x (q 11) and 0.88x (q 14) Draco
// cl 7's on the corpus (on the families the size is reported, not judged);
// target 2, on the large meshes, decode speed and decode heap against Draco
// cl 7 (judged as >= 2x and <= 1x); target 3, level 10 <= 0.85x Draco cl 10's
// size; target 4, encode speed >= Draco cl 7's.
constexpr double kDecodeTarget = 2.0, kEncodeTarget = 1.0, kLevel10SizeTarget = 0.85;
constexpr double kLargeDecodeTarget = 2.0, kLargeHeapTarget = 1.0;
double corpusSizeTarget(int bits) { return bits == 11 ? 0.89 : bits == 14 ? 0.88 : NAN; }

void writeTargets(std::ostringstream& md, const std::vector<MeshResult>& results, const RunMetadata& meta,
                  const std::vector<CodecInfo>& wfc_infos, const std::vector<CodecInfo>& draco_infos) {
  const CodecInfo *cl7 = nullptr, *cl10 = nullptr, *default_wfc = nullptr, *level10 = nullptr;
  for (const CodecInfo& d : draco_infos) {
    if (d.level == 7) cl7 = &d;
    if (d.level == 10) cl10 = &d;
  }
  for (const CodecInfo& w : wfc_infos)
    if (w.is_default) default_wfc = &w;
  if (!cl7 || !default_wfc) return;
  for (const CodecInfo& w : wfc_infos)
    if (w.level == 10 && w.reconstruction == default_wfc->reconstruction) level10 = &w;
  auto verdict = [](bool met) { return met ? std::string("**met**") : std::string("**missed**"); };
  auto judged = [&](double v, double target, bool at_least) {
    if (!std::isfinite(v)) return std::string("- (no meshes)");
    return sig3(v) + "x, " + verdict(at_least ? v >= target : v <= target);
  };
  bool have_families = false, have_large = false;
  for (const MeshResult& m : results) {
    have_families |= m.source == "family";
    have_large |= m.source == "large";
  }
  struct Set {
    std::string label;
    bool families;
  };
  std::vector<Set> sets;
  {
    std::string what;
    summarySet(results, meta.bits.empty() ? 14 : meta.bits[0], what);
    sets.push_back({what + " with at least " + std::to_string(kSummaryMinFaces) + " faces", false});
  }
  if (have_families) sets.push_back({"families", true});

  md << "## Targets (issue 12: decode faster than Draco)\n\n";
  md << "Geometric means, " << default_wfc->name << " (wfc's defaults) against " << cl7->name
     << " (draco_encoder's default) unless named; the families are the generated meshes of `--families` with at "
        "least " << kSummaryMinFaces << " faces (their size is reported, not judged).\n\n";
  md << "| set | q | n | target 1: decode speed / " << cl7->name << " (>= " << sig3(kDecodeTarget)
     << "x) | size / " << cl7->name << " (corpus: <= 0.89x at q 11, 0.88x at q 14) | target 4: encode speed / "
     << cl7->name << " (>= " << sig3(kEncodeTarget) << "x) | target 3: size " << (level10 ? level10->name : "-")
     << " / " << (cl10 ? cl10->name : "-") << " (<= " << fixed(kLevel10SizeTarget, 2) << "x) |\n"
     << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Set& set : sets)
    for (int bits : meta.bits) {
      std::string what;
      const std::vector<const MeshResult*> meshes = set.families ? familySet(results, bits) : summarySet(results, bits, what);
      const Ratios def = ratiosOver(meshes, default_wfc->name, cl7->name);
      const Ratios l10 = level10 && cl10 ? ratiosOver(meshes, level10->name, cl10->name) : Ratios{};
      const double size_target = set.families ? NAN : corpusSizeTarget(bits);
      md << "| " << set.label << " | " << bits << " | " << def.n << " | " << judged(def.decode, kDecodeTarget, true)
         << " | "
         << (std::isfinite(size_target) ? judged(def.size, size_target, false)
                                        : (std::isfinite(def.size) ? fixed(def.size, 3) + "x" : std::string("-")))
         << " | " << judged(def.encode, kEncodeTarget, true) << " | "
         << (level10 && cl10 ? judged(l10.size, kLevel10SizeTarget, false) : std::string("- (level 10 not run)"))
         << " |\n";
    }
  md << "\n";

  if (have_large) {
    md << "Target 2, the large meshes (`--large`), " << default_wfc->name << " against " << cl7->name
       << ": decode speed ratio (judged >= " << sig3(kLargeDecodeTarget) << "x) and decode heap ratio, wfc's peak "
          "over Draco's (judged <= " << sig3(kLargeHeapTarget) << "x).\n\n";
    md << "| mesh | faces | q | decode ms wfc / Draco | decode speed / " << cl7->name << " | decode heap MiB wfc / Draco "
          "| decode heap / " << cl7->name << " |\n| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const MeshResult& m : results) {
      if (m.source != "large") continue;
      const CodecResult *w = find(m, default_wfc->name), *d = find(m, cl7->name);
      md << "| " << m.name << " | " << m.faces << " | " << m.bits << " | ";
      if (!usable(w) || !usable(d)) {
        md << "- | - | - | - |\n";
        continue;
      }
      const double speed = d->medianDecodeSeconds() / w->medianDecodeSeconds();
      md << sig3(w->medianDecodeSeconds() * 1e3) << " / " << sig3(d->medianDecodeSeconds() * 1e3) << " | "
         << judged(speed, kLargeDecodeTarget, true) << " | ";
      if (w->decode_peak_bytes > 0 && d->decode_peak_bytes > 0) {
        const double heap = double(w->decode_peak_bytes) / double(d->decode_peak_bytes);
        md << sig3(mib(w->decode_peak_bytes)) << " / " << sig3(mib(d->decode_peak_bytes)) << " | "
           << judged(heap, kLargeHeapTarget, false) << " |\n";
      } else {
        md << "n/a | n/a |\n";
      }
    }
    md << "\n";
  }

  // Issue 5's question, still asked: for each Draco level, a wfc codec both
  // smaller and faster to decode over the summary's meshes.
  md << "Dominating wfc codec (smaller and faster to decode, geometric means over the summary's meshes) per Draco "
        "level:";
  for (int bits : meta.bits) {
    std::string what;
    const std::vector<const MeshResult*> meshes = summarySet(results, bits, what);
    md << " q " << bits << ":";
    for (const CodecInfo& d : draco_infos) {
      std::string dominating = "none";
      for (const CodecInfo& w : wfc_infos) {
        const Ratios r = ratiosOver(meshes, w.name, d.name);
        if (r.size < 1 && r.decode > 1) {
          dominating = w.name;
          break;
        }
      }
      md << ' ' << d.name << ": " << dominating << ';';
    }
  }
  md << "\n\n";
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
        "streams, header = the header and its stream table (format 5: no zstd frames). Draco: connectivity = the bytes its "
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

// The families of --families, one row per family and q: the same ratios as
// the summary, and the meshes where wfc fares worst against Draco.
void writeFamilies(std::ostringstream& md, const std::vector<MeshResult>& results, const RunMetadata& meta,
                   const std::vector<CodecInfo>& wfc_infos, const std::vector<CodecInfo>& draco_infos) {
  const std::vector<std::string> groups = familyGroups(results);
  const CodecInfo *cl7 = nullptr, *cl10 = nullptr, *default_wfc = nullptr, *level10 = nullptr;
  for (const CodecInfo& d : draco_infos) {
    if (d.level == 7) cl7 = &d;
    if (d.level == 10) cl10 = &d;
  }
  for (const CodecInfo& w : wfc_infos)
    if (w.is_default) default_wfc = &w;
  if (groups.empty() || !cl7 || !default_wfc) return;
  for (const CodecInfo& w : wfc_infos)
    if (w.level == 10 && w.reconstruction == default_wfc->reconstruction) level10 = &w;
  md << "## Families\n\n";
  md << "The generated meshes of `--families` (`families.cpp`; the list with sizes and parameters is in README.md, "
        "\"Inputs\"), each in its natural vertex and face order, with at least " << kSummaryMinFaces
     << " faces. Bits per vertex: arithmetic means; ratios: geometric means, " << default_wfc->name << " against "
     << cl7->name << " unless named.\n\n";
  md << "| family | q | n | faces | " << default_wfc->name << " bits/vertex | " << cl7->name
     << " bits/vertex | size / " << cl7->name << " | decode speed / " << cl7->name << " | encode speed / "
     << cl7->name << " | size " << (level10 ? level10->name : "-") << " / " << (cl10 ? cl10->name : "-")
     << " |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  std::vector<std::string> rows = groups;
  rows.push_back("");  // every family
  for (int bits : meta.bits)
    for (const std::string& g : rows) {
      const std::vector<const MeshResult*> set = familySet(results, bits, g);
      const Ratios r = ratiosOver(set, default_wfc->name, cl7->name);
      const Ratios l10 = level10 && cl10 ? ratiosOver(set, level10->name, cl10->name) : Ratios{};
      double wbpv = 0, dbpv = 0;
      int n = 0;
      uint64_t lo = UINT64_MAX, hi = 0;
      for (const MeshResult* m : set) {
        const CodecResult *w = find(*m, default_wfc->name), *d = find(*m, cl7->name);
        lo = std::min(lo, m->faces);
        hi = std::max(hi, m->faces);
        if (!usable(w) || !usable(d)) continue;
        ++n;
        wbpv += bitsPerVertex(w->sizes.total, m->vertices);
        dbpv += bitsPerVertex(d->sizes.total, m->vertices);
      }
      if (set.empty()) continue;
      md << "| " << (g.empty() ? std::string("**all families**") : g) << " | " << bits << " | " << r.n << " | "
         << lo << "-" << hi << " | " << (n ? fixed(wbpv / n, 2) : "-") << " | " << (n ? fixed(dbpv / n, 2) : "-")
         << " | " << fixed(r.size, 3) << " | " << sig3(r.decode) << " | " << sig3(r.encode) << " | "
         << fixed(l10.size, 3) << " |\n";
    }
  md << "\n";

  // Where wfc loses most, corpus and families alike, at the largest q.
  if (meta.bits.empty()) return;
  const int bits = *std::max_element(meta.bits.begin(), meta.bits.end());
  struct Row {
    const MeshResult* m;
    double size, decode;
  };
  std::vector<Row> all;
  for (const MeshResult& m : results) {
    if (m.bits != bits || m.faces < kSummaryMinFaces || (m.source != "family" && m.source != "corpus")) continue;
    const CodecResult *w = find(m, default_wfc->name), *d = find(m, cl7->name);
    if (!usable(w) || !usable(d)) continue;
    all.push_back({&m, double(w->sizes.total) / double(d->sizes.total),
                   d->medianDecodeSeconds() / w->medianDecodeSeconds()});
  }
  if (all.empty()) return;
  auto list = [&](const char* title, auto better) {
    std::vector<Row> sorted = all;
    std::sort(sorted.begin(), sorted.end(), better);
    md << title;
    for (size_t i = 0; i < std::min<size_t>(8, sorted.size()); ++i)
      md << (i ? "; " : " ") << mdEscape(sorted[i].m->name) << " (" << (sorted[i].m->source == "family" ? sorted[i].m->group : "corpus")
         << ", " << sorted[i].m->faces << " faces): size " << fixed(sorted[i].size, 2) << "x, decode speed "
         << sig3(sorted[i].decode) << "x";
    md << ".\n\n";
  };
  md << "Where " << default_wfc->name << " fares worst against " << cl7->name << " at q " << bits
     << " (corpus and family meshes with at least " << kSummaryMinFaces << " faces):\n\n";
  list("- largest size ratio:", [](const Row& a, const Row& b) { return a.size > b.size; });
  list("- slowest decode ratio:", [](const Row& a, const Row& b) { return a.decode < b.decode; });
}

// Issue 16: wfc with keep_order against Draco's sequential coder (cl 0),
// the only Draco mode that keeps the order, each mesh in its own order.
void writeKeepOrder(std::ostringstream& md, const std::vector<MeshResult>& results,
                    const std::vector<CodecInfo>& infos) {
  const CodecInfo *keep = nullptr, *cl0 = nullptr, *plain = nullptr;
  for (const CodecInfo& i : infos) {
    if (i.keep_order && !keep) keep = &i;
    if (i.family == "draco" && i.level == 0) cl0 = &i;
  }
  if (!keep) return;
  for (const CodecInfo& i : infos)
    if (i.family == "wfc" && !i.keep_order && i.level == keep->level && i.reconstruction == keep->reconstruction)
      plain = &i;
  const int bits = keep->only_bits;
  md << "## Keep order (issue 16)\n\n";
  md << "`" << keep->name << "`: wfc with `keep_order` (`--keep-order`) at level " << keep->level << ", q " << bits
     << ", against " << (cl0 ? "`" + cl0->name + "`, Draco's sequential coder, the only Draco mode that keeps the "
                               "order," : std::string("(Draco cl 0 was not run)"))
     << " on every mesh in its own order: the corpus as its files store it, the families in their natural order "
        "(row-major grids and scans, generation order otherwise). The order stream (stream 4 of `wfc::readInfo`) "
        "maps the canonical mesh back to the input's vertex order, face order and first corners; its bits per "
        "vertex and the totals are vertex-weighted (the sum of bits over the sum of vertices); the ratios are "
        "geometric means over the meshes. Every keep-order round trip is checked by `wfc::verifyDecoded` with "
        "`keep_order` set (the same vertex order, face order and first corners); Draco's order is checked the same "
        "way, on cells.\n\n";
  struct Row {
    std::string label;
    std::vector<const MeshResult*> meshes;
  };
  std::vector<Row> rows;
  auto select = [&](auto pred) {
    std::vector<const MeshResult*> set;
    for (const MeshResult& m : results)
      if (m.bits == bits && pred(m)) set.push_back(&m);
    return set;
  };
  rows.push_back({"corpus, every mesh", select([](const MeshResult& m) { return m.source == "corpus"; })});
  rows.push_back({"corpus, at least " + std::to_string(kSummaryMinFaces) + " faces",
                  select([](const MeshResult& m) { return m.source == "corpus" && m.faces >= kSummaryMinFaces; })});
  for (const std::string& g : familyGroups(results))
    rows.push_back({"family " + g, select([&](const MeshResult& m) { return m.source == "family" && m.group == g; })});
  rows.push_back({"every family", select([](const MeshResult& m) { return m.source == "family"; })});
  if (!std::any_of(rows.begin(), rows.end(), [](const Row& r) { return !r.meshes.empty(); }))
    rows.push_back({"every mesh", select([](const MeshResult& m) { return m.source != "large"; })});

  double corpus_order_bpv = NAN, family_order_bpv = NAN;
  std::ostringstream table;
  table << "| set | n | vertices | order stream bits/vertex | " << keep->name << " bits/vertex | "
        << (plain ? plain->name : "wfc") << " bits/vertex (canonical order) | " << (cl0 ? cl0->name : "draco-cl0")
        << " bits/vertex | size / " << (cl0 ? cl0->name : "-") << " | decode speed / " << (cl0 ? cl0->name : "-")
        << " | decode speed / " << (plain ? plain->name : "-") << " | exact with order | Draco kept the order |\n"
        << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Row& row : rows) {
    if (row.meshes.empty()) continue;
    uint64_t vertices = 0, order_bits = 0, keep_bits = 0, plain_bits = 0, draco_bits = 0;
    uint64_t v_plain = 0, v_draco = 0;
    int n = 0, exact = 0, draco_kept = 0, draco_checked = 0, fails = 0;
    GeoMean size, decode, decode_plain;
    for (const MeshResult* m : row.meshes) {
      const CodecResult* k = find(*m, keep->name);
      if (!k) continue;
      if (k->failed()) {
        ++fails;
        continue;
      }
      ++n;
      ++exact;
      vertices += m->vertices;
      order_bits += 8 * uint64_t(std::max<int64_t>(0, k->sizes.order_bytes));
      keep_bits += 8 * k->sizes.total;
      const CodecResult* p = plain ? find(*m, plain->name) : nullptr;
      if (usable(p)) {
        plain_bits += 8 * p->sizes.total;
        v_plain += m->vertices;
        if (usable(k)) decode_plain.add(p->medianDecodeSeconds() / k->medianDecodeSeconds());
      }
      const CodecResult* d = cl0 ? find(*m, cl0->name) : nullptr;
      if (usable(d)) {
        draco_bits += 8 * d->sizes.total;
        v_draco += m->vertices;
        size.add(double(k->sizes.total) / double(d->sizes.total));
        if (usable(k)) decode.add(d->medianDecodeSeconds() / k->medianDecodeSeconds());
        if (d->verification.order_kept >= 0) {
          ++draco_checked;
          draco_kept += d->verification.order_kept;
        }
      }
    }
    if (!n && !fails) continue;
    const double order_bpv = vertices ? double(order_bits) / double(vertices) : NAN;
    if (row.label == "corpus, every mesh") corpus_order_bpv = order_bpv;
    if (row.label == "every family") family_order_bpv = order_bpv;
    table << "| " << row.label << " | " << n << " | " << vertices << " | " << fixed(order_bpv, 2) << " | "
          << fixed(vertices ? double(keep_bits) / double(vertices) : NAN, 2) << " | "
          << fixed(v_plain ? double(plain_bits) / double(v_plain) : NAN, 2) << " | "
          << fixed(v_draco ? double(draco_bits) / double(v_draco) : NAN, 2) << " | " << fixed(size.value(), 3)
          << " | " << sig3(decode.value()) << " | " << sig3(decode_plain.value()) << " | " << exact << " of "
          << exact + fails << (fails ? " **(" + std::to_string(fails) + " FAIL)**" : std::string()) << " | "
          << draco_kept << " of " << draco_checked << " |\n";
  }
  if (std::isfinite(corpus_order_bpv)) {
    md << "Issue 16's measure: the order stream takes **" << fixed(corpus_order_bpv, 2)
       << " bits per vertex** over the corpus (every mesh in its file's order, vertex-weighted)";
    if (std::isfinite(family_order_bpv)) md << " and " << fixed(family_order_bpv, 2) << " over the families";
    md << ", at q " << bits << ". Before the structured order stream of format 5 (format 4, commit "
       << "1aa5b43, measured on the same corpus files when format 5 was made): 58.95 bits per vertex "
       << "(6,783,298 bytes of order streams); issue 16's target is at most half of that. A 1000 x 1000 "
       << "grid written row-major (faces (a, a+n, a+1), (a+1, a+n, a+n+1) per cell) costs 0.05 to 0.08 "
       << "bits per vertex more with the order than in canonical order (target: at most 2), measured with "
       << "a one-off program at formats 5 and 6 (0.943 -> 0.995 bits per vertex at format 6).\n\n";
  } else if (std::isfinite(family_order_bpv)) {
    md << "The order stream takes **" << fixed(family_order_bpv, 2) << " bits per vertex** over the families "
       << "(vertex-weighted), at q " << bits << ".\n\n";
  }
  md << table.str() << "\n";

  // Per mesh.
  md << "Per mesh, q " << bits << " (order = the order stream's bits per vertex; bits per vertex of the whole "
        "stream otherwise; decode in million triangles per second):\n\n";
  md << "| mesh | set | V | F | order | " << keep->name << " | " << (plain ? plain->name : "-") << " | "
     << (cl0 ? cl0->name : "-") << " | decode " << keep->name << " | decode " << (cl0 ? cl0->name : "-")
     << " | Draco kept the order |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const MeshResult& m : results) {
    if (m.bits != bits || m.source == "large") continue;
    const CodecResult* k = find(m, keep->name);
    if (!k) continue;
    const CodecResult* p = plain ? find(m, plain->name) : nullptr;
    const CodecResult* d = cl0 ? find(m, cl0->name) : nullptr;
    md << "| " << mdEscape(m.name) << " | " << (m.source == "family" ? m.group : m.source) << " | " << m.vertices
       << " | " << m.faces << " | ";
    if (k->failed()) md << "**FAIL** | **FAIL** | ";
    else
      md << fixed(bitsPerVertex(uint64_t(std::max<int64_t>(0, k->sizes.order_bytes)), m.vertices), 2) << " | "
         << fixed(bitsPerVertex(k->sizes.total, m.vertices), 2) << " | ";
    md << (usable(p) ? fixed(bitsPerVertex(p->sizes.total, m.vertices), 2) : "-") << " | "
       << (usable(d) ? fixed(bitsPerVertex(d->sizes.total, m.vertices), 2) : "-") << " | "
       << (usable(k) ? sig3(mtriPerSecond(m.faces, k->medianDecodeSeconds())) : "-") << " | "
       << (usable(d) ? sig3(mtriPerSecond(m.faces, d->medianDecodeSeconds())) : "-") << " | "
       << (d && d->verification.order_kept >= 0 ? (d->verification.order_kept ? "yes" : "**no**") : "-") << " |\n";
  }
  md << "\n";
}

bool writeMarkdown(const std::string& path, const std::vector<MeshResult>& results,
                   const std::vector<LoadFailure>& failures, const RunMetadata& meta) {
  std::ostringstream md;
  const std::vector<CodecInfo> infos = codecInfos(results);
  std::vector<CodecInfo> wfc_infos, draco_infos;
  for (const CodecInfo& i : infos) {
    if (i.family == "wfc" && !i.keep_order) wfc_infos.push_back(i);  // the keep-order column has its own section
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
       << " faces (the large subdivided meshes and the families are in their own sections below). Size ratio = wfc bytes / Draco bytes "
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
  writeFamilies(md, results, meta, wfc_infos, draco_infos);
  writeKeepOrder(md, results, infos);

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
