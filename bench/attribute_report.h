// The outputs of wfc_bench_attributes: ATTRIBUTES.md (geometric means of
// the wfc / Draco ratios per attribute kind, for the corpus and the
// generated meshes apart, the worst meshes, every mesh) and attributes.csv
// (one row per mesh and attribute, with every number).
#pragma once

#include <string>
#include <vector>

#include "attribute_runner.h"
#include "bench_mesh.h"

namespace wfc_bench {

struct AttributeRunMetadata {
  std::string command_line, date, machine, note;
  std::string load_at_start, load_at_end;
  std::vector<std::string> library_versions;
  AttributeSettings settings;
  AttributeRunOptions options;
  std::string corpus;                 // the --corpus directory, or empty
  int corpus_files_without_attributes = 0;
  double elapsed_seconds = 0;
};

bool writeAttributeCsv(const std::string& path, const std::vector<AttributeMeshResult>& results);
bool writeAttributeMarkdown(const std::string& path, const std::vector<AttributeMeshResult>& results,
                            const std::vector<LoadFailure>& failures, const AttributeRunMetadata& meta);

}  // namespace wfc_bench
