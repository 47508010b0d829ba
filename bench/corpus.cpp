#include <algorithm>
#include <filesystem>

#include "bench_mesh.h"
#include "wfc/mesh_io.h"

namespace wfc_bench {

void loadCorpus(const std::string& dir, const std::vector<std::string>& only, std::vector<BenchMesh>& meshes,
                std::vector<LoadFailure>& failures, bool keep_attributes) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    wfc::MeshFileFormat format;
    if (entry.is_regular_file() && wfc::meshFileFormatFromPath(entry.path().string(), format))
      files.push_back(entry.path());
  }
  if (ec) {
    failures.push_back({dir, "cannot list the corpus directory: " + ec.message()});
    return;
  }
  std::sort(files.begin(), files.end());
  for (const auto& path : files) {
    const std::string name = path.filename().string();
    if (!only.empty() && std::find(only.begin(), only.end(), name) == only.end()) continue;
    BenchMesh m{name, "corpus", "", {}, ""};
    const wfc::Status st = wfc::readMeshFile(path.string(), m.mesh);
    if (!st.ok()) {
      failures.push_back({name, std::string(wfc::errorName(st.code)) + ": " + st.message});
      continue;
    }
    // Positions and faces only: every peer here is given the same bare
    // geometry (Draco, meshoptimizer and the naive peer take no attributes
    // in this benchmark), so sizes compare like with like. Attributes are
    // measured separately (bench/attributes.cpp), which keeps them.
    if (!keep_attributes) m.mesh.attributes.clear();
    meshes.push_back(std::move(m));
  }
}

}  // namespace wfc_bench
