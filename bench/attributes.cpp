// wfc_bench_attributes: vertex attributes (normals, texture coordinates,
// colours, generic values) in wfc against Draco, on corpus files that carry
// them and on generated meshes (README.md, "wfc_bench_attributes").
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "attribute_inputs.h"
#include "attribute_report.h"
#include "attribute_runner.h"
#include "progress.h"

namespace wfc_bench {
namespace {

const char kUsage[] =
    "usage: wfc_bench_attributes [--quick] [--corpus DIR] [options]\n"
    "  (always)             generated meshes with normals, texture coordinates, colours and a\n"
    "                       generic scalar (14 meshes, 384 to 61k vertices)\n"
    "  --quick              only the two small generated meshes (seconds; the ctest)\n"
    "  --corpus DIR         add every .obj/.off/.ply/.stl file in DIR whose mesh has attributes\n"
    "  --only A,B           only these corpus files\n"
    "  --runs N             timed decode runs, best reported (default 5, at least 3)\n"
    "  --out DIR            where ATTRIBUTES.md and attributes.csv go (default .)\n"
    "  --note TEXT          added to ATTRIBUTES.md's first line (e.g. the git revision)\n"
    "  --quiet              no progress on stderr\n"
    "Exit status: 0; 1 when a round trip of either codec failed its check; 2 on usage errors.\n";

struct Args {
  bool quick = false;
  std::string corpus;
  std::vector<std::string> only;
  AttributeRunOptions run;
  std::string out = ".";
  std::string note;
  bool progress = true;
};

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
  std::fprintf(stderr, "wfc_bench_attributes: error: %s\n%s", why.c_str(), kUsage);
  return 2;
}

// -1 when parsing succeeded, else the exit status.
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
    else if (arg == "--quiet") a.progress = false;
    else if (arg == "--corpus") { if (!value(a.corpus)) return usageError("--corpus needs a directory"); }
    else if (arg == "--only") { if (!value(v)) return usageError("--only needs names"); a.only = splitNames(v); }
    else if (arg == "--runs") {
      char* end = nullptr;
      const long n = value(v) ? std::strtol(v.c_str(), &end, 10) : 0;
      if (v.empty() || *end || n < 3 || n > 1000) return usageError("--runs needs a count of at least 3");
      a.run.runs = int(n);
    } else if (arg == "--out") { if (!value(a.out)) return usageError("--out needs a directory"); }
    else if (arg == "--note") { if (!value(a.note)) return usageError("--note needs text"); }
    else return usageError("unknown option '" + arg + "'");
  }
  if (!a.only.empty() && a.corpus.empty()) return usageError("--only names corpus files: give --corpus DIR");
  return -1;
}

std::string machineDescription() {
  std::string model = "unknown CPU";
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores, single-threaded measurements";
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  double one = 0, five = 0;
  if (!(in >> one >> five)) return "unknown";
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

int attributesMain(int argc, char** argv) {
  Args args;
  if (int status = parseArgs(argc, argv, args); status >= 0) return status;
  const auto t0 = std::chrono::steady_clock::now();

  AttributeRunMetadata meta;
  meta.command_line = "wfc_bench_attributes";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    meta.command_line += arg.find_first_of(" \t'\"") == std::string::npos ? " " + arg : " '" + arg + "'";
  }
  meta.date = utcNow();
  meta.machine = machineDescription();
  meta.load_at_start = loadAverage();
  meta.note = args.note;
  meta.options = args.run;
  meta.corpus = args.corpus;

  std::vector<AttributeMesh> meshes;
  std::vector<LoadFailure> failures;
  if (!args.corpus.empty()) {
    if (args.progress) std::fprintf(stderr, "loading %s ...\n", args.corpus.c_str());
    loadAttributeCorpus(args.corpus, args.only, meshes, failures, meta.corpus_files_without_attributes);
    if (args.progress)
      std::fprintf(stderr, "%zu corpus meshes with attributes, %d without, %zu files failed to load\n", meshes.size(),
                   meta.corpus_files_without_attributes, failures.size());
  }
  for (AttributeMesh& m : generatedAttributeMeshes(args.quick)) meshes.push_back(std::move(m));

  {
    auto wfc = makeWfcAttributeCodec(meta.settings);
    auto draco = makeDracoAttributeCodec(meta.settings);
    meta.library_versions = {wfc->version(), draco->version()};
  }

  std::vector<AttributeMeshResult> results;
  int failed = 0;
  for (size_t i = 0; i < meshes.size(); ++i) {
    if (args.progress)
      std::fprintf(stderr, "[%zu/%zu] %s (%zu vertices, %zu attributes) ...\n", i + 1, meshes.size(),
                   meshes[i].base.name.c_str(), meshes[i].base.mesh.vertexCount(),
                   meshes[i].base.mesh.attributes.size());
    results.push_back(measureAttributeMesh(meshes[i], meta.settings, args.run));
    for (const std::string& f : results.back().failures) {
      ++failed;
      std::fprintf(stderr, "wfc_bench_attributes: %s: %s\n", meshes[i].base.name.c_str(), f.c_str());
    }
  }
  meta.elapsed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  meta.load_at_end = loadAverage();

  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  const std::string csv = args.out + "/attributes.csv", md = args.out + "/ATTRIBUTES.md";
  if (!writeAttributeCsv(csv, results) || !writeAttributeMarkdown(md, results, failures, meta)) {
    std::fprintf(stderr, "wfc_bench_attributes: error: cannot write %s or %s\n", csv.c_str(), md.c_str());
    return 1;
  }
  if (args.progress)
    std::fprintf(stderr, "wrote %s and %s in %s; failed round trips: %d\n", md.c_str(), csv.c_str(),
                 formatDuration(meta.elapsed_seconds).c_str(), failed);
  return failed ? 1 : 0;
}

}  // namespace wfc_bench

int main(int argc, char** argv) { return wfc_bench::attributesMain(argc, argv); }
