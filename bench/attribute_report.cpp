#include "attribute_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace wfc_bench {
namespace {

const wfc::AttributeKind kKinds[] = {wfc::AttributeKind::kNormal, wfc::AttributeKind::kTexCoord,
                                     wfc::AttributeKind::kColor, wfc::AttributeKind::kGeneric};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string ratioText(double r) { return std::isfinite(r) && r > 0 ? fmt("%.3f", r) : "n/a"; }

struct GeoMean {
  double log_sum = 0;
  int n = 0;
  void add(double r) {
    if (std::isfinite(r) && r > 0) {
      log_sum += std::log(r);
      ++n;
    }
  }
  double value() const { return n ? std::exp(log_sum / n) : NAN; }
  std::string text() const { return n ? ratioText(value()) + " (" + std::to_string(n) + ")" : "n/a"; }
};

double bpv(int64_t bytes, uint64_t vertices) { return vertices ? 8.0 * double(bytes) / double(vertices) : 0; }

// An attribute enters the means per kind when both codecs' streams are
// checked, it varies (a constant attribute costs a few bytes in either
// codec, and the ratio of two tiny numbers says nothing) and it costs
// something in both.
bool inKindMean(const AttributeMeshResult& m, const AttributeResult& a) {
  return !a.constant && !a.wfc_alone.failed() && !a.draco_alone.failed() && !m.wfc_bare.failed() &&
         !m.draco_bare.failed() && a.wfc_bytes > 0 && a.draco_bytes > 0;
}
bool totalsChecked(const AttributeMeshResult& m) {
  return !m.wfc_all.failed() && !m.draco_all.failed() && !m.wfc_bare.failed() && !m.draco_bare.failed();
}
double allAttributesRatio(const AttributeMeshResult& m) {
  const int64_t w = int64_t(m.wfc_all.bytes) - int64_t(m.wfc_bare.bytes);
  const int64_t d = int64_t(m.draco_all.bytes) - int64_t(m.draco_bare.bytes);
  return w > 0 && d > 0 ? double(w) / double(d) : NAN;
}
double totalRatio(const AttributeMeshResult& m) {
  return m.draco_all.bytes ? double(m.wfc_all.bytes) / double(m.draco_all.bytes) : NAN;
}
double decodeRatio(const AttributeMeshResult& m) {
  return m.draco_decode_all > 0 && m.wfc_decode_all > 0 ? m.wfc_decode_all / m.draco_decode_all : NAN;
}
double decodeBareRatio(const AttributeMeshResult& m) {
  return m.draco_decode_bare > 0 && m.wfc_decode_bare > 0 ? m.wfc_decode_bare / m.draco_decode_bare : NAN;
}

std::string kindType(const AttributeResult& a) {
  return std::string(wfc::attributeKindName(a.kind)) + " " + wfc::attributeTypeName(a.type) + " x" +
         std::to_string(a.components);
}

std::string ms(double seconds) { return seconds > 0 ? fmt("%.3f", seconds * 1e3) : "n/a"; }

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string mdCell(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

std::string worstText(double w, const std::string& bound) {
  if (bound == "exact") return w == 0 ? "exact" : fmt("%.3g", w);
  return fmt("%.2f", w);
}

}  // namespace

bool writeAttributeCsv(const std::string& path, const std::vector<AttributeMeshResult>& results) {
  std::ofstream out(path);
  if (!out) return false;
  out << "row,mesh,source,group,vertices,faces,attribute,kind,type,components,constant,wfc_bytes,draco_bytes,"
         "wfc_bpv,draco_bpv,wfc_stream_bytes,wfc_coding,wfc_bits,wfc_bound,draco_bound,wfc_worst_error_over_bound,"
         "draco_worst_error_over_bound,wfc_decode_ms,draco_decode_ms,wfc_verdict,draco_verdict\n";
  for (const AttributeMeshResult& m : results) {
    const std::string head = csvField(m.name) + "," + m.source + "," + m.group + "," + std::to_string(m.vertices) +
                             "," + std::to_string(m.faces) + ",";
    // The bare and the full streams: bytes are the whole stream.
    auto meshRow = [&](const char* label, const StreamResult& w, const StreamResult& d, double tw, double td) {
      out << "stream," << head << label << ",,,,," << w.bytes << "," << d.bytes << ","
          << fmt("%.4f", bpv(int64_t(w.bytes), m.vertices)) << "," << fmt("%.4f", bpv(int64_t(d.bytes), m.vertices))
          << ",,,,,,,," << ms(tw) << "," << ms(td) << "," << csvField(w.verdict()) << "," << csvField(d.verdict())
          << "\n";
    };
    meshRow("(bare)", m.wfc_bare, m.draco_bare, m.wfc_decode_bare, m.draco_decode_bare);
    meshRow("(all)", m.wfc_all, m.draco_all, m.wfc_decode_all, m.draco_decode_all);
    // Each attribute: the bytes it adds (alone minus bare).
    for (const AttributeResult& a : m.attributes)
      out << "attribute," << head << csvField(a.name) << "," << wfc::attributeKindName(a.kind) << ","
          << wfc::attributeTypeName(a.type) << "," << a.components << "," << (a.constant ? 1 : 0) << ","
          << a.wfc_bytes << "," << a.draco_bytes << "," << fmt("%.4f", bpv(a.wfc_bytes, m.vertices)) << ","
          << fmt("%.4f", bpv(a.draco_bytes, m.vertices)) << "," << a.wfc_stream_bytes << "," << a.wfc_coding << ","
          << a.wfc_bits << "," << a.wfc_bound << "," << a.draco_bound << "," << fmt("%.4f", a.wfc_worst) << ","
          << fmt("%.4f", a.draco_worst) << ",,," << csvField(a.wfc_alone.verdict()) << ","
          << csvField(a.draco_alone.verdict()) << "\n";
  }
  return bool(out);
}

bool writeAttributeMarkdown(const std::string& path, const std::vector<AttributeMeshResult>& results,
                            const std::vector<LoadFailure>& failures, const AttributeRunMetadata& meta) {
  std::ofstream out(path);
  if (!out) return false;
  const AttributeSettings& s = meta.settings;
  out << "# Vertex attributes: wfc against Draco\n\n";
  out << meta.date << (meta.note.empty() ? "" : ", " + meta.note) << ".\n\n";
  out << "- Command: `" << meta.command_line << "`";
  if (!meta.corpus.empty()) out << " (corpus: " << meta.corpus << ")";
  out << "\n- Machine: " << meta.machine << "; load average " << meta.load_at_start << " at the start, "
      << meta.load_at_end << " at the end; " << fmt("%.0f", meta.elapsed_seconds) << " s in all.\n";
  out << "- Libraries: ";
  for (size_t i = 0; i < meta.library_versions.size(); ++i) out << (i ? ", " : "") << meta.library_versions[i];
  out << ".\n- wfc: `--level " << s.wfc_level << "`, q " << s.position_bits << ", qn " << s.normal_bits << ", qt "
      << s.texcoord_bits << ", qc " << s.color_bits << ", qg " << s.generic_bits
      << " (the defaults). Draco: cl " << s.draco_level << " (`SetSpeedOptions(" << 10 - s.draco_level << ", "
      << 10 - s.draco_level << ")`), quantization POSITION " << s.position_bits << ", NORMAL " << s.normal_bits
      << ", TEX_COORD " << s.texcoord_bits << ", COLOR " << s.color_bits << " (float colours; uint8 colours are "
      << "`DT_UINT8` normalized, not quantized), GENERIC " << s.generic_bits
      << "; the draco::Mesh has one point per vertex with identity-mapped attributes, nothing deduplicated.\n";
  out << "- Decode time: the best of " << meta.options.runs
      << " timed runs, single thread, both codecs in the same process on the same input; a decode under "
      << fmt("%.0f", meta.options.min_sample_seconds * 1e3)
      << " ms is repeated within a sample and the sample is the mean.\n\n";
  out << "Bytes per attribute are the stream with that attribute alone minus the stream without attributes, "
         "for both codecs; *all attributes* is the stream with every attribute of the mesh minus the bare one; "
         "*total* is the whole stream with every attribute. Ratios are wfc / Draco: below 1, wfc is smaller or "
         "decodes faster. Means are geometric, over the meshes (per kind: over the attributes of that kind, "
         "constant attributes left out), with their count in parentheses.\n\n";

  // Verification.
  int streams = 0, wfc_exact = 0, draco_exact = 0, draco_changed = 0;
  std::vector<std::string> failed, notes, changed;
  for (const AttributeMeshResult& m : results) {
    // Each stream: its label, wfc's result, Draco's.
    struct Pair {
      std::string label;
      const StreamResult *wfc, *draco;
    };
    std::vector<Pair> list = {{"bare", &m.wfc_bare, &m.draco_bare}, {"all", &m.wfc_all, &m.draco_all}};
    if (m.attributes.size() > 1)
      for (const AttributeResult& a : m.attributes) list.push_back({a.name + " alone", &a.wfc_alone, &a.draco_alone});
    for (const Pair& p : list) {
      ++streams;
      if (!p.wfc->failed()) ++wfc_exact;
      if (!p.wfc->check.note.empty()) notes.push_back(m.name + " (" + p.label + "): " + p.wfc->check.note);
      if (!p.draco->error.empty()) continue;
      if (p.draco->check.verdict == RoundTrip::Verdict::kExact) ++draco_exact;
      if (p.draco->check.verdict == RoundTrip::Verdict::kChanged) {
        ++draco_changed;
        if (p.label == "all") changed.push_back(m.name + ": " + p.draco->check.message);
      }
    }
    for (const std::string& f : m.failures) failed.push_back(m.name + ": " + f);
  }
  out << "## Verification\n\n";
  out << "Every stream was decoded and checked before anything was timed: wfc with `wfc::verifyDecoded` "
         "(positions, faces and every attribute within its documented error, format-spec 16.6); Draco by "
         "decoding, comparing point and face counts and checking every decoded point's attributes against the "
         "input vertices in its position cell within Draco's quantization error (normals within 5 / (2^qn - 2) "
         "radians, the bound of wfc's octahedral grid on Draco's coarser one; float values within half a "
         "quantization step; integers exact). The same cell check runs on wfc's output, for the error "
         "columns.\n\n";
  out << "- wfc: " << wfc_exact << " of " << streams << " streams exact.\n";
  out << "- Draco: " << draco_exact << " of " << streams << " exact, " << draco_changed
      << " with the mesh changed (points or faces; attributes within bounds), "
      << streams - draco_exact - draco_changed << " failed.\n";
  if (failed.empty()) out << "- No round trip failed.\n";
  for (const std::string& f : failed) out << "- **FAIL** " << mdCell(f) << "\n";
  for (const std::string& n : notes) out << "- Check disagreement: " << mdCell(n) << "\n";
  out << "\n";

  // Summary.
  const char* sets[] = {"corpus", "generated"};
  out << "## Summary: geometric means of wfc / Draco\n\n";
  out << "| meshes | n | normal | texcoord | color | generic | all attributes | total | decode (with attributes) | "
         "decode (bare) | attribute decode |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const char* set : sets) {
    GeoMean kind[4], attrs, total, decode, decode_bare;
    double attr_decode_wfc = 0, attr_decode_draco = 0;
    int n = 0;
    for (const AttributeMeshResult& m : results) {
      if (m.source != set) continue;
      ++n;
      for (const AttributeResult& a : m.attributes)
        if (inKindMean(m, a)) kind[int(a.kind)].add(double(a.wfc_bytes) / double(a.draco_bytes));
      if (totalsChecked(m)) {
        attrs.add(allAttributesRatio(m));
        total.add(totalRatio(m));
        decode.add(decodeRatio(m));
        decode_bare.add(decodeBareRatio(m));
        if (std::isfinite(decodeRatio(m)) && std::isfinite(decodeBareRatio(m))) {
          attr_decode_wfc += m.wfc_decode_all - m.wfc_decode_bare;
          attr_decode_draco += m.draco_decode_all - m.draco_decode_bare;
        }
      }
    }
    if (!n) continue;
    out << "| " << set << " | " << n;
    for (const GeoMean& g : kind) out << " | " << g.text();
    out << " | " << attrs.text() << " | " << total.text() << " | " << decode.text() << " | " << decode_bare.text()
        << " | " << (attr_decode_draco > 0 ? ratioText(attr_decode_wfc / attr_decode_draco) : "n/a") << " |\n";
  }
  out << "\nSize columns: bytes; decode columns: time (below 1: wfc faster). *decode (bare)* is the same meshes "
         "without attributes, for comparison. *attribute decode* is the decode time the attributes add (with "
         "attributes minus bare), summed over the meshes, wfc's sum over Draco's (a ratio of sums, because "
         "single differences of two best times can be negative on small meshes).\n\n";
  {
    std::vector<std::string> constants;
    for (const AttributeMeshResult& m : results)
      for (const AttributeResult& a : m.attributes)
        if (a.constant)
          constants.push_back(m.name + " " + a.name + " (" + kindType(a) + "): wfc " + std::to_string(a.wfc_bytes) +
                              " bytes, Draco " + std::to_string(a.draco_bytes));
    if (!constants.empty()) {
      out << "Constant attributes (the same value at every vertex), left out of the means per kind and counted in "
             "*all attributes* and *total*: ";
      for (size_t i = 0; i < constants.size(); ++i) out << (i ? "; " : "") << constants[i];
      out << ".\n\n";
    }
  }

  out << "### Generated meshes by how the attribute was made\n\n";
  out << "| kind | made | n | wfc bits/vertex | Draco bits/vertex | wfc / Draco (geometric mean) |\n"
         "| --- | --- | ---: | ---: | ---: | ---: |\n";
  for (wfc::AttributeKind k : kKinds) {
    std::vector<std::string> notes;
    for (const AttributeMeshResult& m : results)
      for (const AttributeResult& a : m.attributes)
        if (m.source == "generated" && a.kind == k && std::find(notes.begin(), notes.end(), a.note) == notes.end())
          notes.push_back(a.note);
    for (const std::string& note : notes) {
      double w = 0, d = 0;
      GeoMean g;
      for (const AttributeMeshResult& m : results)
        for (const AttributeResult& a : m.attributes)
          if (m.source == "generated" && a.kind == k && a.note == note && inKindMean(m, a)) {
            w += bpv(a.wfc_bytes, m.vertices);
            d += bpv(a.draco_bytes, m.vertices);
            g.add(double(a.wfc_bytes) / double(a.draco_bytes));
          }
      if (!g.n) continue;
      out << "| " << wfc::attributeKindName(k) << " | " << mdCell(note) << " | " << g.n << " | "
          << fmt("%.2f", w / g.n) << " | " << fmt("%.2f", d / g.n) << " | " << ratioText(g.value()) << " |\n";
    }
  }
  out << "\n";

  out << "### Bits per vertex per attribute kind\n\n";
  out << "Arithmetic means over the attributes of each kind (constant ones left out).\n\n";
  out << "| meshes | kind | n | wfc bits/vertex | Draco bits/vertex | wfc / Draco (geometric mean) |\n"
         "| --- | --- | ---: | ---: | ---: | ---: |\n";
  for (const char* set : sets)
    for (wfc::AttributeKind k : kKinds) {
      double w = 0, d = 0;
      GeoMean g;
      for (const AttributeMeshResult& m : results) {
        if (m.source != set) continue;
        for (const AttributeResult& a : m.attributes)
          if (a.kind == k && inKindMean(m, a)) {
            w += bpv(a.wfc_bytes, m.vertices);
            d += bpv(a.draco_bytes, m.vertices);
            g.add(double(a.wfc_bytes) / double(a.draco_bytes));
          }
      }
      if (!g.n) continue;
      out << "| " << set << " | " << wfc::attributeKindName(k) << " | " << g.n << " | " << fmt("%.2f", w / g.n)
          << " | " << fmt("%.2f", d / g.n) << " | " << ratioText(g.value()) << " |\n";
    }
  out << "\n";

  // Worst meshes.
  out << "## Where wfc fares worst\n\n";
  out << "The largest wfc / Draco ratios per attribute kind (size) and of decode time.\n\n";
  out << "| kind | mesh | attribute | wfc bytes | Draco bytes | wfc / Draco |\n| --- | --- | --- | ---: | ---: | ---: |\n";
  for (wfc::AttributeKind k : kKinds) {
    std::vector<std::pair<double, std::pair<const AttributeMeshResult*, const AttributeResult*>>> rows;
    for (const AttributeMeshResult& m : results)
      for (const AttributeResult& a : m.attributes)
        if (a.kind == k && inKindMean(m, a)) rows.push_back({double(a.wfc_bytes) / double(a.draco_bytes), {&m, &a}});
    std::sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    for (size_t i = 0; i < rows.size() && i < 3; ++i) {
      const AttributeMeshResult& m = *rows[i].second.first;
      const AttributeResult& a = *rows[i].second.second;
      out << "| " << wfc::attributeKindName(k) << " | " << m.name << " (" << m.source << ") | " << a.name << ": "
          << mdCell(a.note) << " | " << a.wfc_bytes << " | " << a.draco_bytes << " | " << ratioText(rows[i].first)
          << " |\n";
    }
  }
  out << "\n| mesh | vertices | wfc decode ms | Draco decode ms | wfc / Draco |\n| --- | ---: | ---: | ---: | ---: |\n";
  {
    std::vector<std::pair<double, const AttributeMeshResult*>> rows;
    for (const AttributeMeshResult& m : results)
      if (std::isfinite(decodeRatio(m))) rows.push_back({decodeRatio(m), &m});
    std::sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    for (size_t i = 0; i < rows.size() && i < 5; ++i) {
      const AttributeMeshResult& m = *rows[i].second;
      out << "| " << m.name << " (" << m.source << ") | " << m.vertices << " | " << ms(m.wfc_decode_all) << " | "
          << ms(m.draco_decode_all) << " | " << ratioText(rows[i].first) << " |\n";
    }
  }
  out << "\n";

  // Per mesh.
  out << "## Per mesh\n\n";
  out << "Whole streams (bytes) and decode times (ms) without and with the attributes.\n\n";
  out << "| mesh | source | vertices | faces | bare wfc | bare Draco | all wfc | all Draco | total wfc / Draco | "
         "decode wfc | decode Draco | decode wfc / Draco | attribute decode wfc | attribute decode Draco | "
         "Draco verdict |\n| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
         "| ---: | --- |\n";
  for (const AttributeMeshResult& m : results) {
    auto extra = [](double all, double bare) { return all > 0 && bare > 0 ? fmt("%.3f", (all - bare) * 1e3) : "n/a"; };
    out << "| " << m.name << " | " << m.source << " | " << m.vertices << " | " << m.faces << " | " << m.wfc_bare.bytes
        << " | " << m.draco_bare.bytes << " | " << m.wfc_all.bytes << " | " << m.draco_all.bytes << " | "
        << ratioText(totalRatio(m)) << " | " << ms(m.wfc_decode_all) << " | " << ms(m.draco_decode_all) << " | "
        << ratioText(decodeRatio(m)) << " | " << extra(m.wfc_decode_all, m.wfc_decode_bare) << " | "
        << extra(m.draco_decode_all, m.draco_decode_bare) << " | " << verdictName(m.draco_all.check.verdict)
        << (m.draco_all.error.empty() ? "" : " (" + mdCell(m.draco_all.error) + ")") << " |\n";
  }
  out << "\n*attribute decode*: decode with attributes minus decode bare (ms; differences of best times, so "
         "noisy on small meshes).\n\n";

  out << "## Per attribute\n\n";
  out << "Bytes the attribute adds to each codec's stream (alone minus bare), bits per vertex, wfc's own "
         "attribute stream in the full stream (format-spec 16; its coding and bits), and the largest error "
         "found in the full streams over the codec's bound (1 = at the bound; `exact` for bit-exact values).\n\n";
  out << "| mesh | attribute | made | wfc bytes | Draco bytes | wfc bits/v | Draco bits/v | wfc / Draco | wfc "
         "stream | wfc error | Draco error |\n| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | "
         "---: |\n";
  for (const AttributeMeshResult& m : results)
    for (const AttributeResult& a : m.attributes) {
      const double r = a.draco_bytes > 0 && a.wfc_bytes > 0 ? double(a.wfc_bytes) / double(a.draco_bytes) : NAN;
      out << "| " << m.name << " | " << a.name << " (" << kindType(a) << ")" << (a.constant ? ", constant" : "")
          << " | " << mdCell(a.note) << " | " << a.wfc_bytes << " | " << a.draco_bytes << " | "
          << fmt("%.2f", bpv(a.wfc_bytes, m.vertices)) << " | " << fmt("%.2f", bpv(a.draco_bytes, m.vertices))
          << " | " << ratioText(r) << " | " << a.wfc_stream_bytes << " (" << a.wfc_coding
          << (a.wfc_bits ? " " + std::to_string(a.wfc_bits) : "") << ") | " << worstText(a.wfc_worst, a.wfc_bound)
          << " | " << worstText(a.draco_worst, a.draco_bound) << " |\n";
    }
  out << "\n";

  out << "## What Draco changed\n\n";
  if (changed.empty()) out << "Nothing: every Draco stream with all attributes kept the point and face counts.\n";
  for (const std::string& c : changed) out << "- " << mdCell(c) << "\n";
  out << "\n## Inputs\n\n";
  if (!meta.corpus.empty())
    out << "- Corpus " << meta.corpus << ": the files whose loaded mesh has at least one attribute; "
        << meta.corpus_files_without_attributes << " files have none and are left out"
        << (failures.empty() ? "" : ", and these did not load:") << "\n";
  for (const LoadFailure& f : failures) out << "  - " << f.name << ": " << mdCell(f.error) << "\n";
  out << "- Generated: meshes of bench/generated_meshes.cpp and bench/families.cpp with attributes made from their "
         "geometry (bench/attribute_inputs.cpp; the column *made* above).\n";
  return bool(out);
}

}  // namespace wfc_bench
