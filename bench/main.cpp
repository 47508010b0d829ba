// wfc_bench: measures wfc against Draco, meshoptimizer + zstd and a naive
// zstd baseline (README.md says how to run it and read the output).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bench_mesh.h"
#include "codec.h"
#include "memory_tracker.h"
#include "progress.h"
#include "report.h"
#include "runner.h"

namespace wfc_bench {
namespace {

struct Args {
  bool quick = false;
  bool generated = false;
  bool families = false;
  bool list_families = false;
  int keep_order_bits = 14;  // the keep-order column's q; 0: none
  std::string corpus;
  std::vector<std::string> only;
  bool large = false;
  std::string large_base = "arm.obj";
  std::vector<int> large_steps = {3, 4};
  std::vector<int> bits = {11, 14};
  std::vector<int> wfc_levels = {0, 7, 10};
  std::vector<int> draco_levels = {0, 7, 10};
  int zstd_level = 19;
  RunOptions run;
  std::string out = ".";
  std::string note;
  bool progress = true;
};

const char kUsage[] =
    "usage: wfc_bench (--quick | --corpus DIR [--large] | --families) [options]\n"
    "  --quick              a few small generated meshes, seconds; for ctest\n"
    "  --corpus DIR         every .obj/.off/.ply/.stl file in DIR\n"
    "  --only A,B           only these corpus files\n"
    "  --generated          add the generated meshes of --quick to a corpus run\n"
    "  --families           add the generated families (CAD, scanned, subdivided, noisy, holes,\n"
    "                       non-manifold, multi-component; 1k to 200k faces; seconds to generate)\n"
    "  --list-families      print the families as a Markdown table and exit\n"
    "  --keep-order-q N     measure wfc --keep-order (level 7) at q N only (default 14; 0: not at all)\n"
    "  --large              add Loop subdivisions of a corpus mesh (needs --corpus)\n"
    "  --large-base NAME    corpus mesh to subdivide (default arm.obj: closed, manifold, 16618 faces)\n"
    "  --large-steps 3,4    subdivision steps (default 3,4: about 1.06M and 4.25M faces)\n"
    "  --bits 11,14         quantization bits (default 11,14)\n"
    "  --wfc-levels 0,7,10  --draco-levels 0,7,10   compression levels (defaults as shown)\n"
    "  --zstd-level N       zstd level of the meshopt and naive peers (default 19)\n"
    "  --runs N             timed runs per mesh (default 5)\n"
    "  --large-runs N       timed runs for meshes of 1M faces or more (default 3)\n"
    "  --out DIR            where RESULTS.md and results.csv go (default .)\n"
    "  --note TEXT          added to RESULTS.md's first line (e.g. the git revision)\n"
    "  --quiet              no progress on stderr\n"
    "Exit status: 0, or 1 when a wfc round trip is not exact, 2 on usage errors.\n";

bool parseInts(const std::string& s, std::vector<int>& out) {
  out.clear();
  size_t i = 0;
  while (i <= s.size()) {
    size_t j = s.find(',', i);
    if (j == std::string::npos) j = s.size();
    const std::string part = s.substr(i, j - i);
    char* end = nullptr;
    const long v = std::strtol(part.c_str(), &end, 10);
    if (part.empty() || *end) return false;
    out.push_back(int(v));
    i = j + 1;
  }
  return !out.empty();
}

std::vector<std::string> splitNames(const std::string& s) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i <= s.size()) {
    size_t j = s.find(',', i);
    if (j == std::string::npos) j = s.size();
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j + 1;
  }
  return out;
}

int usageError(const std::string& why) {
  std::fprintf(stderr, "wfc_bench: error: %s\n%s", why.c_str(), kUsage);
  return 2;
}

bool inRange(const std::vector<int>& v, int lo, int hi) {
  return std::all_of(v.begin(), v.end(), [&](int x) { return x >= lo && x <= hi; });
}

// Returns -1 when parsing succeeded, else the exit status.
int parseArgs(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--quick") a.quick = true;
    else if (arg == "--generated") a.generated = true;
    else if (arg == "--families") a.families = true;
    else if (arg == "--list-families") a.list_families = true;
    else if (arg == "--keep-order-q") { std::vector<int> q; if (!value(v) || !parseInts(v, q) || q.size() != 1 || !inRange(q, 0, 21)) return usageError("--keep-order-q needs 0..21"); a.keep_order_bits = q[0]; }
    else if (arg == "--large") a.large = true;
    else if (arg == "--quiet") a.progress = false;
    else if (arg == "--corpus") { if (!value(a.corpus)) return usageError("--corpus needs a directory"); }
    else if (arg == "--only") { if (!value(v)) return usageError("--only needs names"); a.only = splitNames(v); }
    else if (arg == "--large-base") { if (!value(a.large_base)) return usageError("--large-base needs a name"); }
    else if (arg == "--large-steps") { if (!value(v) || !parseInts(v, a.large_steps) || !inRange(a.large_steps, 1, 6)) return usageError("--large-steps needs numbers 1..6"); }
    else if (arg == "--bits") { if (!value(v) || !parseInts(v, a.bits) || !inRange(a.bits, 1, 21)) return usageError("--bits needs numbers 1..21"); }
    else if (arg == "--wfc-levels") { if (!value(v) || !parseInts(v, a.wfc_levels) || !inRange(a.wfc_levels, 0, 10)) return usageError("--wfc-levels needs numbers 0..10"); }
    else if (arg == "--draco-levels") { if (!value(v) || !parseInts(v, a.draco_levels) || !inRange(a.draco_levels, 0, 10)) return usageError("--draco-levels needs numbers 0..10"); }
    else if (arg == "--zstd-level") { std::vector<int> z; if (!value(v) || !parseInts(v, z) || z.size() != 1 || !inRange(z, 1, 22)) return usageError("--zstd-level needs 1..22"); a.zstd_level = z[0]; }
    else if (arg == "--runs") { std::vector<int> r; if (!value(v) || !parseInts(v, r) || r.size() != 1 || !inRange(r, 1, 1000)) return usageError("--runs needs a count"); a.run.runs = r[0]; }
    else if (arg == "--large-runs") { std::vector<int> r; if (!value(v) || !parseInts(v, r) || r.size() != 1 || !inRange(r, 1, 1000)) return usageError("--large-runs needs a count"); a.run.large_runs = r[0]; }
    else if (arg == "--out") { if (!value(a.out)) return usageError("--out needs a directory"); }
    else if (arg == "--note") { if (!value(a.note)) return usageError("--note needs text"); }
    else return usageError("unknown option '" + arg + "'");
  }
  if (a.list_families) return -1;
  if (!a.quick && a.corpus.empty() && !a.families) return usageError("give --quick, --corpus DIR or --families");
  if (a.large && a.corpus.empty()) return usageError("--large subdivides a corpus mesh: give --corpus DIR");
  std::sort(a.large_steps.begin(), a.large_steps.end());
  return -1;
}

std::string machineDescription() {
  std::string model = "unknown CPU", memory;
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  std::ifstream mem("/proc/meminfo");
  for (std::string line; std::getline(mem, line);)
    if (line.rfind("MemTotal:", 0) == 0) {
      memory = ", " + std::to_string(std::atoll(line.c_str() + 9) / (1024 * 1024)) + " GiB RAM";
      break;
    }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores" + memory +
         ", single-threaded measurements";
}

// The machine's load when the run starts and ends: on a shared 2-core
// machine other jobs make timings noisier, and the report should say so.
std::string loadAverage(bool& above_cores) {
  std::ifstream in("/proc/loadavg");
  double one = 0, five = 0;
  if (!(in >> one >> five)) return "unknown";
  above_cores |= std::max(one, five) > double(std::thread::hardware_concurrency()) + 0.5;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f (1 min), %.2f (5 min)", one, five);
  return buf;
}

std::string utcNow() {
  char buf[64];
  std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

}  // namespace

int benchMain(int argc, char** argv) {
  Args args;
  if (int status = parseArgs(argc, argv, args); status >= 0) return status;

  if (args.list_families) {
    std::printf("| mesh | family | vertices | faces | how it is made |\n| --- | --- | ---: | ---: | --- |\n");
    for (const BenchMesh& m : familyMeshes())
      std::printf("| %s | %s | %zu | %zu | %s |\n", m.name.c_str(), m.group.c_str(), m.mesh.vertexCount(),
                  m.mesh.triangleCount(), m.note.c_str());
    return 0;
  }

  std::vector<BenchMesh> meshes;
  std::vector<LoadFailure> failures;
  std::vector<std::string> large_notes;
  if (args.quick || args.generated) meshes = generatedMeshes();
  if (!args.corpus.empty()) {
    if (args.progress) std::fprintf(stderr, "loading %s ...\n", args.corpus.c_str());
    loadCorpus(args.corpus, args.only, meshes, failures);
    if (args.progress)
      std::fprintf(stderr, "loaded %zu meshes, %zu files failed to load\n", meshes.size(), failures.size());
    for (const LoadFailure& f : failures) std::fprintf(stderr, "  %s: %s\n", f.name.c_str(), f.error.c_str());
  }
  if (args.families) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<BenchMesh> families = familyMeshes();
    if (args.progress)
      std::fprintf(stderr, "generated %zu family meshes in %s\n", families.size(),
                   formatDuration(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()).c_str());
    for (BenchMesh& m : families) meshes.push_back(std::move(m));
  }
  if (args.large) {
    std::vector<BenchMesh> base_list;
    std::vector<LoadFailure> base_failures;
    loadCorpus(args.corpus, {args.large_base}, base_list, base_failures);
    std::string error;
    std::vector<BenchMesh> large;
    const auto t0 = std::chrono::steady_clock::now();
    if (base_list.empty()) {
      error = args.large_base + ": not in the corpus or does not load";
    } else {
      if (args.progress) std::fprintf(stderr, "Loop-subdividing %s ...\n", args.large_base.c_str());
      loopSubdivide(base_list[0], args.large_steps, large, error);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!error.empty()) {
      failures.push_back({args.large_base + " (large meshes)", error});
      std::fprintf(stderr, "wfc_bench: large meshes: %s\n", error.c_str());
    }
    for (BenchMesh& m : large) {
      large_notes.push_back(m.name + ": " + m.note + ", " + std::to_string(m.mesh.vertexCount()) + " vertices, " +
                            std::to_string(m.mesh.triangleCount()) + " faces");
      meshes.push_back(std::move(m));
    }
    if (args.progress && !large.empty())
      std::fprintf(stderr, "subdivided in %s\n", formatDuration(seconds).c_str());
  }

  std::vector<std::unique_ptr<Codec>> codecs = makeWfcCodecs(args.wfc_levels);
  if (args.keep_order_bits > 0 &&
      std::find(args.bits.begin(), args.bits.end(), args.keep_order_bits) != args.bits.end())
    codecs.push_back(makeWfcKeepOrderCodec(wfc::EncodeOptions{}.level, args.keep_order_bits));
  for (int level : args.draco_levels) codecs.push_back(makeDracoCodec(level));
  bool meshopt_available = false;
  if (auto meshopt = makeMeshoptCodec(args.zstd_level)) {
    codecs.push_back(std::move(meshopt));
    meshopt_available = true;
  }
  codecs.push_back(makeNaiveCodec(args.zstd_level));

  RunMetadata meta;
  meta.command_line = "wfc_bench";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    meta.command_line += arg.find_first_of(" \t'\"") == std::string::npos ? " " + arg : " '" + arg + "'";
  }
  meta.date = utcNow();
  meta.machine = machineDescription();
  meta.load_at_start = loadAverage(meta.shared_machine);
  meta.note = args.note;
  meta.bits = args.bits;
  meta.options = args.run;
  meta.memory_tracking = memoryTrackingEnabled();
  meta.meshopt_available = meshopt_available;
  meta.large_notes = large_notes;
  for (const auto& c : codecs) {
    meta.codec_names.push_back(c->info().name);
    const std::string v = c->libraryVersion();
    if (std::find(meta.library_versions.begin(), meta.library_versions.end(), v) == meta.library_versions.end())
      meta.library_versions.push_back(v);
  }

  double total_units = 0;
  for (const BenchMesh& m : meshes)
    total_units += double(args.bits.size()) *
                   workUnits(m.mesh.triangleCount(), 1 + timedRunsFor(args.run, m.mesh.triangleCount()));
  Progress progress(total_units, args.progress);
  if (args.progress)
    std::fprintf(stderr, "measuring %zu meshes x %zu quantizations x %zu codecs\n", meshes.size(), args.bits.size(),
                 codecs.size());

  std::vector<MeshResult> results;
  int wfc_failures = 0;
  for (size_t i = 0; i < meshes.size(); ++i) {
    for (int bits : args.bits) {
      results.push_back(measureMesh(meshes[i], bits, codecs, args.run, progress));
      for (const CodecResult& c : results.back().codecs)
        if (c.info.must_be_exact && c.failed()) {
          ++wfc_failures;
          std::fprintf(stderr, "wfc_bench: %s q%d %s: %s\n", meshes[i].name.c_str(), bits, c.info.name.c_str(),
                       c.verdict().c_str());
        }
    }
    progress.advance(0, "[" + std::to_string(i + 1) + "/" + std::to_string(meshes.size()) + "] " + meshes[i].name +
                            " done", true);
  }
  meta.elapsed_seconds = progress.elapsedSeconds();
  meta.load_at_end = loadAverage(meta.shared_machine);

  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  const std::string csv = args.out + "/results.csv", md = args.out + "/RESULTS.md";
  if (!writeCsv(csv, results) || !writeMarkdown(md, results, failures, meta)) {
    std::fprintf(stderr, "wfc_bench: error: cannot write %s or %s\n", csv.c_str(), md.c_str());
    return 1;
  }
  std::fprintf(stderr, "wrote %s and %s in %s; wfc round trips not exact: %d\n", md.c_str(), csv.c_str(),
               formatDuration(meta.elapsed_seconds).c_str(), wfc_failures);
  return wfc_failures ? 1 : 0;
}

}  // namespace wfc_bench

int main(int argc, char** argv) { return wfc_bench::benchMain(argc, argv); }
