// The benchmark's outputs: results.csv with every number, RESULTS.md with the
// summary (geometric means of wfc/Draco ratios), per-mesh tables, what the
// peers changed and which files did not load.
#pragma once

#include <string>
#include <vector>

#include "bench_mesh.h"
#include "results.h"
#include "runner.h"

namespace wfc_bench {

struct RunMetadata {
  std::string command_line;
  std::string date;
  std::string machine;
  std::string load_at_start, load_at_end;  // /proc/loadavg
  bool shared_machine = false;              // a load average above the core count
  std::string note;  // --note, e.g. the git revision
  std::vector<std::string> library_versions;
  std::vector<std::string> codec_names;
  std::vector<int> bits;
  RunOptions options;
  bool memory_tracking = true;
  bool meshopt_available = true;
  double elapsed_seconds = 0;
  std::vector<std::string> large_notes;
};

// Meshes with at least this many faces enter the summary's geometric means.
constexpr uint64_t kSummaryMinFaces = 1000;

bool writeCsv(const std::string& path, const std::vector<MeshResult>& results);
bool writeMarkdown(const std::string& path, const std::vector<MeshResult>& results,
                   const std::vector<LoadFailure>& failures, const RunMetadata& meta);

}  // namespace wfc_bench
