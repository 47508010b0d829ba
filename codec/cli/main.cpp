// The wfc command-line tool. The interface is kept stable (scripts rely on
// it): encode, decode, info, check, demo. Errors go to stderr as
// "wfc: error: ..."; exit codes are 0 (success), 2 (usage), and 10 + the
// wfc::Error value for library errors (README "Exit codes").
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "file_io.h"
#include "wfc/default_mesh.h"
#include "wfc/gltf_compression.h"
#include "wfc/mesh_io.h"
#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace {

using namespace wfc;

constexpr int kExitUsage = 2;
int exitCodeOf(Error e) { return 10 + int(e); }

#ifndef WFC_VERSION
#error "WFC_VERSION (the project version) comes from codec/CMakeLists.txt"
#endif

// The command lines, as README.md's "The command line" block lists them
// (tests/cli_usage.sh compares the two, and each with its command's help).
const char* kCommands =
    "commands:\n"
    "  encode  -i IN -o OUT.wfc [-q BITS] [-qn BITS] [-qt BITS] [-qc BITS] [-qg BITS] [--level N]\n"
    "          [--keep-order] [--lossless] [--grid X,Y,Z,STEP] [--reconstruct=propagate|paper]\n"
    "          [--no-attributes] [--weld] [--format EXT] [--strict] [--quiet]\n"
    "  decode  -i IN.wfc -o OUT [--format EXT] [--ascii] [--max-memory SIZE] [--quiet]\n"
    "  info    -i IN.wfc [--json]\n"
    "  check   -i IN [-q BITS | --lossless | --grid X,Y,Z,STEP] [--reconstruct=propagate|paper]\n"
    "          [--format EXT] [--strict] [--json]\n"
    "  compare -i ORIGINAL -d DECODED [-q BITS | --lossless | --grid X,Y,Z,STEP] [-qn BITS]\n"
    "          [-qt BITS] [-qc BITS] [-qg BITS] [--keep-order] [--format EXT]\n"
    "  gltf    -i IN.glb|IN.gltf -o OUT.glb|OUT.gltf [-q BITS] [-qn BITS] [-qt BITS] [-qc BITS]\n"
    "          [-qg BITS] [--level N] [--lossless] [--fallback] [--verify] [--quiet]\n"
    "  demo    [-q BITS] [--level N]\n";

// The exit codes, the library's from wfc::Error itself so that a new error
// code cannot be missing here.
std::string exitCodesHelp() {
  std::string text =
      "exit codes:\n"
      "  0   success (check: also when corrections are needed; compare: equal)\n"
      "  2   usage error: unknown option, missing option or value (a mesh on stdin or\n"
      "      stdout without --format)\n"
      "  10 + N  library error N:";
  std::string line;
  for (int e = 1; std::strcmp(errorName(Error(e)), "unknown_error") != 0; ++e) {
    std::string entry = std::to_string(10 + e) + " " + errorName(Error(e));
    if (line.size() + entry.size() + 2 > 72) {
      text += "\n      " + line + ",";
      line.clear();
    }
    line += (line.empty() ? "" : ", ") + entry;
  }
  return text + "\n      " + line + "\n";
}

std::string topHelp() {
  return std::string("usage: wfc COMMAND [options]\n"
                     "       wfc --version | --help\n"
                     "\n") +
         kCommands +
         "\n"
         "'wfc COMMAND --help' describes each command. '-' as IN or OUT is stdin or\n"
         "stdout; a mesh on stdin or stdout needs --format ply|obj|off|stl|gltf|glb.\n"
         "\n" +
         exitCodesHelp();
}

// Per command: the usage lines, what it does, then one line per option
// starting at two spaces (continuations deeper).
const std::map<std::string, std::string> kCommandHelp = {
    {"encode",
     "usage: wfc encode -i IN -o OUT.wfc [-q BITS] [-qn BITS] [-qt BITS] [-qc BITS] [-qg BITS] [--level N]\n"
     "                  [--keep-order] [--lossless] [--grid X,Y,Z,STEP] [--reconstruct=propagate|paper]\n"
     "                  [--no-attributes] [--weld] [--format EXT] [--strict] [--quiet]\n"
     "Encode a mesh file (.ply .obj .off .stl .gltf .glb) into a .wfc stream: vertices\n"
     "and edges, plus the corrections that make the decoded faces exactly the input's.\n"
     "A glTF is read as one mesh: every triangle primitive its scene draws, with the\n"
     "node transforms applied.\n"
     "  -i IN               mesh file, or - for stdin (then --format is required)\n"
     "  -o OUT              output stream, or - for stdout; written atomically\n"
     "  -q BITS             position quantization, 1..30 (default 14), Draco's grid\n"
     "  -qn BITS            normals: octahedral, 2..16 (default 8: within 1.1 degrees)\n"
     "  -qt BITS            texture coordinates, 1..30 (default 10)\n"
     "  -qc BITS            float colours, 1..30 (default 8); 8- and 16-bit colours\n"
     "                      and every integer attribute are kept exactly\n"
     "  -qg BITS            other float attributes, 1..30 (default 8)\n"
     "                      (-qn/-qt/-qc/-qg 0: those values bit for bit)\n"
     "  --lossless          keep float32 positions and attributes bit for bit (no\n"
     "                      quantization; -qn/-qt/-qc/-qg still quantize theirs)\n"
     "  --no-attributes     encode positions and faces only: drop the normals,\n"
     "                      texture coordinates, colours and other values the\n"
     "                      file has\n"
     "  --weld              merge the copies of each vertex first (equal float32\n"
     "                      position and equal attribute values, bit for bit), as\n"
     "                      Draco does: gives up vertex identity (fewer vertices,\n"
     "                      other indices; compare then fails against the input)\n"
     "  --grid X,Y,Z,STEP   quantize on this grid (origin and step) instead, e.g. so\n"
     "                      that chunks of one model share a grid\n"
     "  --level N           compression effort 0..10 (default 7), like Draco's cl;\n"
     "                      8 and up: smaller vertex stream, slower decode\n"
     "  --keep-order        keep vertex order, face order and first corners\n"
     "  --reconstruct=M     face reconstruction: propagate (default) or paper (Skala's\n"
     "                      stages 1-4, as in the seed paper)\n"
     "  --format EXT        the input's format (ply, obj, off, stl, gltf, glb) instead\n"
     "                      of its extension; required with -i -\n"
     "  --strict            refuse (exit 26, strict_violation) an input that a warning\n"
     "                      says loses or changes data: lines not understood, normals,\n"
     "                      colours and other data dropped, coordinates float32 changes\n"
     "  --quiet             no summary and no progress (shown on a terminal for a\n"
     "                      million faces); warnings still print\n"
     "The summary and the warnings go to stderr, so that -o - can be piped.\n"},
    {"decode",
     "usage: wfc decode -i IN.wfc -o OUT [--format EXT] [--ascii] [--max-memory SIZE] [--quiet]\n"
     "Decode a .wfc stream into a mesh file. STL stores no indices: unreferenced\n"
     "vertices and vertex identity are lost there.\n"
     "  -i IN.wfc           stream, or - for stdin\n"
     "  -o OUT              mesh file, or - for stdout; written atomically; its\n"
     "                      extension gives the format: .ply (binary), .obj, .off,\n"
     "                      .stl (binary), .glb, .gltf (its buffer in a data: URI)\n"
     "  --format EXT        the output's format (ply, obj, off, stl, gltf, glb)\n"
     "                      instead of its extension; required with -o -\n"
     "  --ascii             PLY and STL as text (shortest decimals that read back\n"
     "                      exactly), not binary; OBJ and OFF are text anyway\n"
     "  --max-memory SIZE   the decoder's working-memory budget, bytes or with a\n"
     "                      K, M, G or T suffix (powers of 1024); default 2G, about\n"
     "                      9 million triangles; a stream that needs more fails\n"
     "                      with limit_exceeded before it is decoded\n"
     "  --quiet             no progress (shown on a terminal for a million faces)\n"
     "An attribute the output format cannot hold (generic values in OBJ or OFF,\n"
     "anything in STL; in glTF 32-bit integers, NaN values, non-unit normals) is\n"
     "left out with a warning naming it; PLY holds all.\n"},
    {"info",
     "usage: wfc info -i IN.wfc [--json]\n"
     "Print a stream's header: version, flags, counts, grid, bytes and bits per\n"
     "vertex per stream, the attributes (name, kind, type, coding, bits, bytes) and\n"
     "the number of correction triangles. Reads the header only.\n"
     "  -i IN.wfc           stream, or - for stdin\n"
     "  --json              one JSON object (correction triangles: key \"corrections\")\n"},
    {"check",
     "usage: wfc check -i IN [-q BITS | --lossless | --grid X,Y,Z,STEP] [--reconstruct=propagate|paper]\n"
     "                 [--format EXT] [--strict] [--json]\n"
     "Does this mesh's wire-frame determine its faces? Runs the decoder's\n"
     "reconstruction on the mesh's edge graph and reports candidates (3-cycles),\n"
     "the triangles each stage accepted, the corrections an encoder needs and the\n"
     "decision bits the default reconstruction asks for. The default\n"
     "reconstruction's counts depend on the vertex order, hence on the grid.\n"
     "Exit code 0 whether the faces are determined or not.\n"
     "  -i IN               mesh file, or - for stdin (then --format is required)\n"
     "  -q BITS             position quantization as for encode (default 14)\n"
     "  --lossless          float32 positions, as for encode\n"
     "  --grid X,Y,Z,STEP   an explicit grid, as for encode\n"
     "  --reconstruct=M     propagate (default) or paper\n"
     "  --format EXT        the input's format (ply, obj, off, stl, gltf, glb) instead\n"
     "                      of its extension; required with -i -\n"
     "  --strict            refuse an input a warning names (exit 26), as for encode\n"
     "  --json              one JSON object (corrections: key \"corrections\")\n"},
    {"compare",
     "usage: wfc compare -i ORIGINAL -d DECODED [-q BITS | --lossless | --grid X,Y,Z,STEP] [-qn BITS]\n"
     "                   [-qt BITS] [-qc BITS] [-qg BITS] [--keep-order] [--format EXT]\n"
     "Is DECODED (a mesh file written by wfc decode) exactly ORIGINAL as encoded with\n"
     "these options? Same vertex count, positions within half a grid step (bit for\n"
     "bit with --lossless), every attribute within its error, the same faces with\n"
     "the same winding; with --keep-order\n"
     "also the same vertex order, face order and first corners. Exit code 0 when\n"
     "equal, 12 (invalid_mesh) with the first difference otherwise.\n"
     "  -i ORIGINAL         the mesh file that was encoded, or - for stdin\n"
     "  -d DECODED          the mesh file decode wrote, or - for stdin\n"
     "  -q BITS             the quantization it was encoded with (default 14)\n"
     "  --lossless          it was encoded with --lossless\n"
     "  --grid X,Y,Z,STEP   it was encoded on this grid\n"
     "  -qn -qt -qc -qg     the attribute quantization it was encoded with\n"
     "  --keep-order        it was encoded with --keep-order\n"
     "  --format EXT        the format (ply, obj, off, stl, gltf, glb) of the input\n"
     "                      read from stdin; required there\n"},
    {"gltf",
     "usage: wfc gltf -i IN.glb|IN.gltf -o OUT.glb|OUT.gltf [-q BITS] [-qn BITS] [-qt BITS] [-qc BITS]\n"
     "                [-qg BITS] [--level N] [--lossless] [--fallback] [--verify] [--quiet]\n"
     "Rewrite a glTF with its triangle primitives compressed as wfc streams (the\n"
     "WFC_mesh_compression extension, format-spec/gltf-extension.md), as\n"
     "draco_transcoder does with Draco: nodes, materials, textures, skins,\n"
     "animations and other primitives are kept as they are. A primitive that is not\n"
     "triangles, uses sparse accessors or shares an accessor is left as it is, and\n"
     "the summary says why; one with morph targets keeps its vertex order.\n"
     "  -i IN               .glb, or .gltf (buffers in data: URIs or beside it)\n"
     "  -o OUT              .glb, or .gltf (its one buffer in a data: URI); written\n"
     "                      atomically; external images keep their URIs\n"
     "  -q -qn -qt -qc -qg  quantization as for encode (defaults 14, 8, 10, 8, 8)\n"
     "  --level N           compression effort 0..10 (default 7), as for encode\n"
     "  --lossless          float32 positions and attributes bit for bit\n"
     "  --fallback          keep the uncompressed data too, so that readers without\n"
     "                      the extension still read the file (no bytes saved)\n"
     "  --verify            decode every stream and check it against its primitive\n"
     "  --quiet             no summary\n"
     "Readers: web/src/GLTFWfcExtension.js (three.js GLTFLoader).\n"},
    {"demo",
     "usage: wfc demo [-q BITS] [--level N]\n"
     "Encode the built-in default mesh (a trefoil knot tube), decode it, verify the\n"
     "result equals the input, and print sizes, bits per vertex and times.\n"
     "  -q BITS             position quantization, 1..30 (default 14)\n"
     "  --level N           compression effort 0..10 (default 7)\n"},
};

// Progress of long work (a mesh of about a million faces, or a file of
// kProgressBytes to load) on stderr when it is a terminal and not --quiet:
// one line, "\r"-updated, with the percentage of the phases done (load,
// encode or decode, write), cleared before anything else is printed.
// Never in a pipe or a file.
constexpr uint64_t kProgressTriangles = 1000000;
constexpr uint64_t kProgressBytes = uint64_t(24) << 20;

class Progress {
 public:
  void enable(bool quiet) { allowed_ = !quiet && isatty(STDERR_FILENO); }
  // Shows from now on when allowed and the work is long; once shown, shown
  // to the end.
  void start(bool long_work) { shown_ = shown_ || (allowed_ && long_work); }
  void phase(int percent, const std::string& what) {
    if (!shown_) return;
    std::string line = "wfc: " + std::to_string(percent) + "% " + what;
    std::fprintf(stderr, "\r%-*s", int(std::max(width_, line.size())), line.c_str());
    std::fflush(stderr);
    width_ = std::max(width_, line.size());
  }
  void clear() {
    if (!shown_ || width_ == 0) return;
    std::fprintf(stderr, "\r%*s\r", int(width_), "");
    std::fflush(stderr);
    width_ = 0;
  }

 private:
  bool allowed_ = false;
  bool shown_ = false;
  size_t width_ = 0;
};

Progress progress;

int fail(const Status& st) {
  progress.clear();
  std::fprintf(stderr, "wfc: error: %s (%s)\n", st.message.c_str(), errorName(st.code));
  return exitCodeOf(st.code);
}

// The size of a file to read, 0 for stdin or when unknown.
uint64_t fileBytes(const std::string& path) {
  struct stat info;
  if (path == "-" || stat(path.c_str(), &info) != 0) return 0;
  return uint64_t(info.st_size);
}

// Library errors about a stream or a mesh name the file they came from
// (mesh-file and I/O errors already do).
Status about(const std::string& path, Status st) {
  if (!st.ok()) st.message = (path == "-" ? std::string("stdin") : path) + ": " + st.message;
  return st;
}

int usageError(const std::string& command, const std::string& why) {
  std::fprintf(stderr, "wfc: error: %s\n", why.c_str());
  std::fprintf(stderr, "%s", command.empty() ? topHelp().c_str() : kCommandHelp.at(command).c_str());
  return kExitUsage;
}

// Options as given: "--name value", "--name=value", "-x value", and flags.
struct Args {
  std::map<std::string, std::string> values;
  std::map<std::string, bool> flags;
  std::string error;

  bool has(const std::string& k) const { return values.count(k) != 0; }
  std::string get(const std::string& k, const std::string& fallback = "") const {
    auto it = values.find(k);
    return it == values.end() ? fallback : it->second;
  }
  bool flag(const std::string& k) const { return flags.count(k) != 0; }
};

Args parseArgs(int argc, char** argv, int first, const std::vector<std::string>& valued,
               const std::vector<std::string>& flag_names) {
  Args a;
  auto isIn = [](const std::vector<std::string>& list, const std::string& s) {
    for (const auto& x : list)
      if (x == s) return true;
    return false;
  };
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i], value;
    bool inline_value = false;
    size_t eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      inline_value = true;
    }
    if (isIn(valued, arg)) {
      if (!inline_value) {
        if (i + 1 >= argc) {
          a.error = "option " + arg + " needs a value";
          return a;
        }
        value = argv[++i];
      }
      a.values[arg] = value;
    } else if (isIn(flag_names, arg) && !inline_value) {
      a.flags[arg] = true;
    } else {
      a.error = "unknown option '" + std::string(argv[i]) + "'";
      return a;
    }
  }
  return a;
}

bool parseInt(const std::string& s, int lo, int hi, int& out) {
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < lo || v > hi) return false;
  out = int(v);
  return true;
}

// "1048576", "512M", "2G": bytes, or a count of KiB, MiB, GiB or TiB; at least 1.
bool parseByteSize(const std::string& s, uint64_t& out) {
  if (s.empty() || s[0] < '0' || s[0] > '9') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (errno == ERANGE) return false;
  int shift = 0;
  const std::string suffix(end);
  if (suffix == "K" || suffix == "k") shift = 10;
  else if (suffix == "M" || suffix == "m") shift = 20;
  else if (suffix == "G" || suffix == "g") shift = 30;
  else if (suffix == "T" || suffix == "t") shift = 40;
  else if (!suffix.empty()) return false;
  if (v == 0 || v > (UINT64_MAX >> shift)) return false;
  out = uint64_t(v) << shift;
  return true;
}

bool parseReconstruction(const std::string& s, Reconstruction& r) {
  if (s == "paper") r = Reconstruction::kPaper;
  else if (s == "propagate") r = Reconstruction::kPropagate;
  else return false;
  return true;
}

const char* reconstructionName(Reconstruction r) {
  switch (r) {
    case Reconstruction::kPaper: return "paper";
    case Reconstruction::kPropagate: return "propagate";
  }
  return "unknown";
}

bool formatFromName(const std::string& name, MeshFileFormat& f) { return meshFileFormatFromPath("x." + name, f); }

// The format of a mesh to read or write: --format, else the path's
// extension. A mesh on stdin or stdout without --format is a usage error
// (exit 2, like any other missing option): false with usage set.
Status meshFormatOf(const std::string& path, const Args& args, bool& usage, MeshFileFormat& format) {
  usage = false;
  if (args.has("--format")) {
    if (!formatFromName(args.get("--format"), format))
      return Status::failure(Error::kUnsupportedFileFormat,
                             "unknown format '" + args.get("--format") + "' (expected ply, obj, off, stl, gltf or glb)");
    return Status::success();
  }
  if (path == "-") {
    usage = true;
    return Status::failure(Error::kInvalidArgument, "a mesh on stdin or stdout needs --format ply|obj|off|stl|gltf|glb");
  }
  if (!meshFileFormatFromPath(path, format))
    return Status::failure(Error::kUnsupportedFileFormat, unsupportedExtensionMessage(path));
  return Status::success();
}

// An output that is the input would replace it before it is read whole
// (or, for encode, replace a mesh with a stream): refused.
Status checkOutputIsNotInput(const std::string& in, const std::string& out) {
  if (!sameFile(in, out)) return Status::success();
  return Status::failure(Error::kInvalidArgument,
                         out + ": the output would replace the input " + in + " (give another -o)");
}

// A stream that is not one says what it is instead, where its bytes tell.
Status aboutStream(const std::string& path, const std::string& bytes, Status st) {
  if (st.code == Error::kBadMagic) {
    std::string what = describeFileContent(bytes);
    if (!what.empty() && what != "a wfc stream") {
      bool mesh = what.find(" PLY ") != std::string::npos || what.find(" OBJ ") != std::string::npos ||
                  what.find(" OFF ") != std::string::npos || what.find(" STL ") != std::string::npos ||
                  what.find(" glTF ") != std::string::npos;
      st.message = "is " + what + ", not a wfc stream" + (mesh ? " (wfc encode makes one of it)" : "");
    }
  }
  return about(path, st);
}

Status loadMesh(const std::string& path, MeshFileFormat format, Mesh& mesh, std::vector<MeshNotice>& notices) {
  // A file is read by the library, which knows its folder (a .gltf's
  // buffers may be files beside it); stdin has none.
  if (path != "-") return readMeshFile(path, format, mesh, notices);
  std::string bytes;
  Status st = readAll(path, bytes);
  if (!st.ok()) return st;
  return readMesh(bytes, format, "stdin", mesh, notices);
}

// What the loader skipped, dropped or changed, one warning per kind:
//   wfc: warning: <file>: <count> <what> (<first where>) (<notice name>)
// on stderr, --quiet or not (they are about the data, not the run). Under
// --strict any warning is an error: strict_violation (exit 26), no output.
// A coordinate narrowed to float32 is worth a word when positions are kept
// as floats (--lossless), or when it moved by half a grid step or more (the
// grid is finer than float32 there, far from the origin); otherwise the
// quantization dwarfs it.
Status reportNotices(const std::string& path, const Mesh& mesh, const EncodeOptions* options, bool strict,
                     const std::vector<MeshNotice>& notices) {
  const std::string name = path == "-" ? "stdin" : path;
  std::string kinds;
  size_t shown = 0;
  for (const MeshNotice& notice : notices) {
    if (notice.kind == MeshNoticeKind::kPrecisionNarrowed && options && !options->lossless_positions &&
        notice.largest_change < 0.5 * gridStep(mesh, *options))
      continue;
    // Attribute values rounded to float32 matter only where an attribute is
    // kept bit for bit (bits 0); quantization moves them far more.
    if (notice.kind == MeshNoticeKind::kAttributePrecisionNarrowed && options && options->normal_bits != 0 &&
        options->texcoord_bits != 0 && options->color_bits != 0 && options->generic_bits != 0)
      continue;
    progress.clear();
    std::fprintf(stderr, "wfc: warning: %s: %s (%s)\n", name.c_str(), notice.message.c_str(),
                 meshNoticeName(notice.kind));
    kinds += std::string(shown++ ? ", " : "") + meshNoticeName(notice.kind);
  }
  if (!strict || shown == 0) return Status::success();
  return Status::failure(Error::kStrictViolation, name + ": --strict: the input would lose or change data (" +
                                                      std::to_string(shown) + (shown == 1 ? " warning: " : " warnings: ") +
                                                      kinds + ")");
}

// Normals are stored as directions (format-spec 16.2): a normal whose
// length is not 1 (within 1%) decodes at length 1. Said in a warning
// (normals_rescaled), an error with --strict; -qn 0 keeps them bit for bit.
Status reportRescaledNormals(const std::string& path, const Mesh& mesh, const EncodeOptions& options, bool strict) {
  if (options.normal_bits == 0) return Status::success();
  for (const VertexAttribute& a : mesh.attributes) {
    if (a.kind != AttributeKind::kNormal || a.type != AttributeType::kFloat32 || a.components != 3) continue;
    const float* n = a.values<float>();
    uint64_t count = 0, first = 0;
    double first_length = 0;
    for (size_t v = 0; v < a.valueCount(); ++v) {
      const double length = std::sqrt(double(n[3 * v]) * n[3 * v] + double(n[3 * v + 1]) * n[3 * v + 1] +
                                      double(n[3 * v + 2]) * n[3 * v + 2]);
      if (std::fabs(length - 1) <= 0.01) continue;
      if (count++ == 0) first = v, first_length = length;
    }
    if (count == 0) continue;
    const std::string name = path == "-" ? "stdin" : path;
    char detail[160];
    std::snprintf(detail, sizeof detail, "first: vertex %llu, length %.6g", (unsigned long long)first, first_length);
    const std::string message = std::to_string(count) + " normal" + (count == 1 ? "" : "s") + " of attribute '" +
                                a.name + (count == 1 ? "' is not a unit vector (" : "' are not unit vectors (") + detail +
                                "): stored as directions, decoded at length 1; -qn 0 keeps them bit for bit";
    progress.clear();
    std::fprintf(stderr, "wfc: warning: %s: %s (normals_rescaled)\n", name.c_str(), message.c_str());
    if (strict)
      return Status::failure(Error::kStrictViolation,
                             name + ": --strict: the input would lose or change data (1 warning: normals_rescaled)");
  }
  return Status::success();
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double bitsPerVertex(uint64_t bytes, uint64_t vertices) { return vertices ? 8.0 * double(bytes) / double(vertices) : 0; }

void printStreamTable(FILE* out, const StreamInfo& info) {
  std::fprintf(out, "  %-10s %10s %10s %8s\n", "stream", "bytes", "raw", "bits/v");
  std::fprintf(out, "  %-10s %10llu %10s %8.3f\n", "header", (unsigned long long)info.header_bytes, "-",
               bitsPerVertex(info.header_bytes, info.vertex_count));
  for (int s = 0; s < StreamInfo::kStreamCount; ++s)
    std::fprintf(out, "  %-10s %10llu %10llu %8.3f\n", info.stream_names[s], (unsigned long long)info.stored_bytes[s],
                 (unsigned long long)info.raw_bytes[s], bitsPerVertex(info.stored_bytes[s], info.vertex_count));
  for (const StreamInfo::Attribute& a : info.attributes)
    std::fprintf(out, "  %-10s %10llu %10llu %8.3f  %s %s x%u, %s%s\n", a.name.substr(0, 10).c_str(),
                 (unsigned long long)a.bytes, (unsigned long long)a.bytes, bitsPerVertex(a.bytes, info.vertex_count),
                 attributeKindName(a.kind), attributeTypeName(a.type), a.components, a.coding,
                 a.bits ? (" " + std::to_string(a.bits) + " bits").c_str() : "");
  std::fprintf(out, "  %-10s %10llu %10s %8.3f\n", "total", (unsigned long long)info.total_bytes, "",
               bitsPerVertex(info.total_bytes, info.vertex_count));
}

// A JSON string literal of arbitrary bytes: quotes, backslashes and control
// characters escaped, other bytes as they are (names are meant as UTF-8).
std::string jsonString(const std::string& text) {
  std::string out = "\"";
  char buf[8];
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += char(c);
    } else if (c < 0x20) {
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += char(c);
    }
  }
  return out + "\"";
}

std::string infoJson(const StreamInfo& info) {
  char buf[512];
  std::string j = "{";
  std::snprintf(buf, sizeof buf,
                "\"format_version\": %u, \"keep_order\": %s, \"lossless_positions\": %s, \"copies\": %s, \"quantization_bits\": %d, "
                "\"reconstruction\": \"%s\", \"vertices\": %llu, \"triangles\": %llu, \"edges\": %llu, "
                "\"corrections\": %llu, \"grid_origin\": [%.9g, %.9g, %.9g], \"grid_step\": %.17g, "
                "\"header_bytes\": %llu, \"total_bytes\": %llu, \"bits_per_vertex\": %.4f, \"streams\": {",
                info.format_version, info.keep_order ? "true" : "false", info.lossless_positions ? "true" : "false",
                info.copies ? "true" : "false", info.quantization_bits, reconstructionName(info.reconstruction),
                (unsigned long long)info.vertex_count, (unsigned long long)info.triangle_count,
                (unsigned long long)info.edge_count, (unsigned long long)info.correction_count, info.grid_origin[0],
                info.grid_origin[1], info.grid_origin[2], info.grid_step, (unsigned long long)info.header_bytes,
                (unsigned long long)info.total_bytes, bitsPerVertex(info.total_bytes, info.vertex_count));
  j += buf;
  for (int s = 0; s < StreamInfo::kStreamCount; ++s) {
    std::snprintf(buf, sizeof buf, "%s\"%s\": {\"bytes\": %llu, \"raw_bytes\": %llu, \"bits_per_vertex\": %.4f}",
                  s ? ", " : "", info.stream_names[s], (unsigned long long)info.stored_bytes[s],
                  (unsigned long long)info.raw_bytes[s], bitsPerVertex(info.stored_bytes[s], info.vertex_count));
    j += buf;
  }
  j += "}, \"attributes\": [";
  for (size_t i = 0; i < info.attributes.size(); ++i) {
    const StreamInfo::Attribute& a = info.attributes[i];
    j += std::string(i ? ", " : "") + "{\"name\": " + jsonString(a.name);
    std::snprintf(buf, sizeof buf,
                  ", \"kind\": \"%s\", \"type\": \"%s\", \"components\": %u, \"coding\": \"%s\", "
                  "\"bits\": %d, \"bytes\": %llu, \"bits_per_vertex\": %.4f}",
                  attributeKindName(a.kind), attributeTypeName(a.type), a.components, a.coding, a.bits,
                  (unsigned long long)a.bytes, bitsPerVertex(a.bytes, info.vertex_count));
    j += buf;
  }
  return j + "]}";
}

bool parseEncodeOptions(const Args& args, EncodeOptions& options, std::string& why) {
  if (args.has("-q") && !parseInt(args.get("-q"), 1, 30, options.quantization_bits)) {
    why = "-q takes 1..30";
    return false;
  }
  if (args.has("--level") && !parseInt(args.get("--level"), 0, 10, options.level)) {
    why = "--level takes 0..10";
    return false;
  }
  if (args.has("--reconstruct") && !parseReconstruction(args.get("--reconstruct"), options.reconstruction)) {
    why = "--reconstruct takes: propagate, paper";
    return false;
  }
  options.keep_order = args.flag("--keep-order");
  options.lossless_positions = args.flag("--lossless");
  // --lossless: attributes bit for bit too, unless their own flag says otherwise.
  if (options.lossless_positions)
    options.normal_bits = options.texcoord_bits = options.color_bits = options.generic_bits = 0;
  struct AttributeFlag {
    const char* flag;
    int* bits;
    int lo;
  };
  for (const AttributeFlag& a : {AttributeFlag{"-qn", &options.normal_bits, 2}, AttributeFlag{"-qt", &options.texcoord_bits, 1},
                                 AttributeFlag{"-qc", &options.color_bits, 1}, AttributeFlag{"-qg", &options.generic_bits, 1}}) {
    if (!args.has(a.flag)) continue;
    const int hi = a.lo == 2 ? 16 : 30;
    if (!parseInt(args.get(a.flag), 0, hi, *a.bits) || (*a.bits != 0 && *a.bits < a.lo)) {
      why = std::string(a.flag) + " takes 0 or " + std::to_string(a.lo) + ".." + std::to_string(hi);
      return false;
    }
  }
  if (options.lossless_positions && (args.has("-q") || args.has("--grid"))) {
    why = "--lossless does not take -q or --grid";
    return false;
  }
  if (args.has("--grid")) {
    double v[4];
    std::string s = args.get("--grid");
    if (std::sscanf(s.c_str(), "%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3]) != 4) {
      why = "--grid takes X,Y,Z,STEP";
      return false;
    }
    options.explicit_grid = true;
    for (int d = 0; d < 3; ++d) options.grid_origin[d] = float(v[d]);
    options.grid_step = v[3];
  }
  return true;
}

int runEncode(int argc, char** argv) {
  Args args = parseArgs(argc, argv, 2,
                        {"-i", "-o", "-q", "-qn", "-qt", "-qc", "-qg", "--level", "--reconstruct", "--grid", "--format"},
                        {"--keep-order", "--lossless", "--no-attributes", "--weld", "--quiet", "--strict"});
  if (!args.error.empty()) return usageError("encode", args.error);
  if (!args.has("-i") || !args.has("-o")) return usageError("encode", "encode needs -i and -o");
  EncodeOptions options;
  std::string why;
  if (!parseEncodeOptions(args, options, why)) return usageError("encode", why);
  bool usage = false;
  MeshFileFormat format;
  Status st = meshFormatOf(args.get("-i"), args, usage, format);
  if (usage) return usageError("encode", st.message);
  if (st.ok()) st = checkOutputIsNotInput(args.get("-i"), args.get("-o"));
  if (!st.ok()) return fail(st);
  progress.enable(args.flag("--quiet"));
  progress.start(fileBytes(args.get("-i")) >= kProgressBytes);
  progress.phase(0, "loading " + args.get("-i"));
  Mesh mesh;
  std::vector<MeshNotice> notices;
  st = loadMesh(args.get("-i"), format, mesh, notices);
  if (st.ok()) st = reportNotices(args.get("-i"), mesh, &options, args.flag("--strict"), notices);
  if (!st.ok()) return fail(st);
  if (args.flag("--no-attributes")) mesh.attributes.clear();  // asked for: no warning
  st = reportRescaledNormals(args.get("-i"), mesh, options, args.flag("--strict"));
  if (!st.ok()) return fail(st);
  // Asked for, so no warning: the summary says how many were merged.
  size_t welded = 0;
  const bool weld = args.flag("--weld");
  if (weld && !(st = weldVertices(mesh, &welded)).ok()) return fail(about(args.get("-i"), st));
  progress.start(mesh.triangleCount() >= kProgressTriangles);
  progress.phase(20, "encoding " + std::to_string(mesh.triangleCount()) + " triangles");
  auto start = std::chrono::steady_clock::now();
  std::vector<uint8_t> stream;
  EncodeReport report;
  st = encode(mesh, options, stream, &report);
  double seconds = secondsSince(start);
  if (!st.ok()) return fail(about(args.get("-i"), st));
  progress.phase(95, "writing " + args.get("-o"));
  st = writeAtomically(args.get("-o"), std::string(stream.begin(), stream.end()));
  if (!st.ok()) return fail(st);
  progress.phase(100, "done");
  progress.clear();
  if (!args.flag("--quiet")) {
    std::fprintf(stderr, "wfc: encoded %llu vertices, %llu triangles, %llu edges into %llu bytes (%.3f bits/vertex) in %.3f s\n",
                 (unsigned long long)report.info.vertex_count, (unsigned long long)report.info.triangle_count,
                 (unsigned long long)report.info.edge_count, (unsigned long long)report.info.total_bytes,
                 bitsPerVertex(report.info.total_bytes, report.info.vertex_count), seconds);
    std::fprintf(stderr, "wfc: corrections: %llu (removed %llu, added %llu, explicit %llu), winding exceptions %llu\n",
                 (unsigned long long)report.info.correction_count, (unsigned long long)report.false_accepted,
                 (unsigned long long)report.added_from_candidates, (unsigned long long)report.added_explicit,
                 (unsigned long long)report.winding_exceptions);
    if (weld)
      std::fprintf(stderr, "wfc: welded: %zu vertices merged into their copies (equal position and attributes), %llu left\n",
                   welded, (unsigned long long)report.info.vertex_count);
  }
  return 0;
}

// A glTF path's kind by its extension: true for .glb, false for .gltf.
bool gltfPathIsBinary(const std::string& path, bool& binary) {
  MeshFileFormat format;
  if (!meshFileFormatFromPath(path, format)) return false;
  if (format != MeshFileFormat::kGltf && format != MeshFileFormat::kGlb) return false;
  binary = format == MeshFileFormat::kGlb;
  return true;
}

int runGltf(int argc, char** argv) {
  Args args = parseArgs(argc, argv, 2, {"-i", "-o", "-q", "-qn", "-qt", "-qc", "-qg", "--level"},
                        {"--lossless", "--fallback", "--verify", "--quiet"});
  if (!args.error.empty()) return usageError("gltf", args.error);
  if (!args.has("-i") || !args.has("-o")) return usageError("gltf", "gltf needs -i and -o");
  GltfCompressOptions options;
  std::string why;
  if (!parseEncodeOptions(args, options.encode, why)) return usageError("gltf", why);
  options.fallback = args.flag("--fallback");
  options.verify = args.flag("--verify");
  const std::string in = args.get("-i"), out = args.get("-o");
  bool binary_in = false;
  if (!gltfPathIsBinary(in, binary_in))
    return usageError("gltf", "-i takes a .glb or .gltf file (a mesh file of another kind: wfc encode)");
  if (!gltfPathIsBinary(out, options.binary)) return usageError("gltf", "-o takes a .glb or .gltf file");
  Status st = checkOutputIsNotInput(in, out);
  if (!st.ok()) return fail(st);
  std::string bytes;
  st = readAll(in, bytes);
  if (!st.ok()) return fail(st);
  const size_t slash = in.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : in.substr(0, slash + 1);
  std::string file;
  GltfCompressReport report;
  st = compressGltf(bytes, binary_in, in, &folder, options, file, report);
  if (!st.ok()) return fail(st);
  st = writeAtomically(out, file);
  if (!st.ok()) return fail(st);
  if (!args.flag("--quiet")) {
    size_t compressed = 0;
    for (const GltfPrimitiveReport& r : report.primitives) {
      if (r.compressed) {
        ++compressed;
        std::fprintf(stderr, "wfc: mesh %u primitive %u: %llu vertices, %llu triangles, accessors %llu -> stream %llu bytes\n",
                     r.mesh, r.primitive, (unsigned long long)r.vertices, (unsigned long long)r.triangles,
                     (unsigned long long)r.accessor_bytes, (unsigned long long)r.stream_bytes);
      } else {
        std::fprintf(stderr, "wfc: mesh %u primitive %u: left as it is: %s\n", r.mesh, r.primitive, r.why_not.c_str());
      }
    }
    std::fprintf(stderr, "wfc: %s %llu bytes -> %s %llu bytes (%.3fx), %zu of %zu primitives compressed\n", in.c_str(),
                 (unsigned long long)report.input_bytes, out.c_str(), (unsigned long long)report.output_bytes,
                 report.input_bytes ? double(report.output_bytes) / double(report.input_bytes) : 0.0, compressed,
                 report.primitives.size());
  }
  return 0;
}

int runDecode(int argc, char** argv) {
  Args args = parseArgs(argc, argv, 2, {"-i", "-o", "--format", "--max-memory"}, {"--ascii", "--quiet"});
  if (!args.error.empty()) return usageError("decode", args.error);
  if (!args.has("-i") || !args.has("-o")) return usageError("decode", "decode needs -i and -o");
  DecodeLimits limits;
  if (args.has("--max-memory") && !parseByteSize(args.get("--max-memory"), limits.max_memory_bytes))
    return usageError("decode", "--max-memory takes a size in bytes, or with a K, M, G or T suffix (512M, 4G), got '" +
                                    args.get("--max-memory") + "'");
  const std::string out_path = args.get("-o");
  bool usage = false;
  MeshFileFormat format;
  Status st = meshFormatOf(out_path, args, usage, format);
  if (usage) return usageError("decode", st.message);
  if (st.ok()) st = checkOutputIsNotInput(args.get("-i"), out_path);
  if (!st.ok()) return fail(st);
  std::string bytes;
  st = readAll(args.get("-i"), bytes);
  if (!st.ok()) return fail(st);
  // The header says how long the work is.
  StreamInfo info;
  progress.enable(args.flag("--quiet"));
  progress.start(readInfo(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), info).ok() &&
                 info.triangle_count >= kProgressTriangles);
  progress.phase(5, "decoding " + std::to_string(info.triangle_count) + " triangles");
  Mesh mesh;
  st = decode(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), limits, mesh);
  if (st.code == Error::kLimitExceeded && st.message.find("max_memory_bytes") != std::string::npos)
    st.message += "; raise it with --max-memory";
  if (!st.ok()) return fail(aboutStream(args.get("-i"), bytes, st));
  progress.phase(80, "writing " + out_path);
  std::string file;
  MeshWriteOptions write_options;
  write_options.ascii = args.flag("--ascii");
  // An attribute the output format cannot hold (a generic value in OBJ,
  // normals in STL) is left out with a warning naming it, so that scripts
  // decoding to OBJ or STL keep working; PLY holds every attribute.
  write_options.drop_unrepresentable_attributes = true;
  std::vector<MeshNotice> dropped;
  st = writeMesh(mesh, format, write_options, file, dropped);
  if (st.ok()) {
    const std::string shown = out_path == "-" ? "stdout" : out_path;
    for (const MeshNotice& notice : dropped) {
      progress.clear();
      std::fprintf(stderr, "wfc: warning: %s: %s (%s)\n", shown.c_str(), notice.message.c_str(),
                   meshNoticeName(notice.kind));
    }
  }
  if (!st.ok()) return fail(about(out_path, st));
  st = writeAtomically(out_path, file);
  if (!st.ok()) return fail(st);
  progress.phase(100, "done");
  progress.clear();
  return 0;
}

int runInfo(int argc, char** argv) {
  Args args = parseArgs(argc, argv, 2, {"-i"}, {"--json"});
  if (!args.error.empty()) return usageError("info", args.error);
  if (!args.has("-i")) return usageError("info", "info needs -i");
  std::string bytes;
  Status st = readAll(args.get("-i"), bytes);
  if (!st.ok()) return fail(st);
  StreamInfo info;
  st = readInfo(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), info);
  if (!st.ok()) return fail(aboutStream(args.get("-i"), bytes, st));
  if (args.flag("--json")) {
    std::printf("%s\n", infoJson(info).c_str());
    return 0;
  }
  std::printf("wfc stream, format version %u\n", info.format_version);
  if (info.lossless_positions) std::printf("positions: float32, lossless\n");
  else
    std::printf("positions: %d bits, grid origin (%.9g, %.9g, %.9g), step %.9g%s\n", info.quantization_bits,
                info.grid_origin[0], info.grid_origin[1], info.grid_origin[2], info.grid_step,
                info.copies ? "; copies coded (format-spec 9.1.8)" : "");
  std::printf("order: %s; reconstruction: %s\n", info.keep_order ? "kept" : "canonical",
              reconstructionName(info.reconstruction));
  std::printf("vertices %llu, triangles %llu, edges %llu, corrections %llu\n", (unsigned long long)info.vertex_count,
              (unsigned long long)info.triangle_count, (unsigned long long)info.edge_count,
              (unsigned long long)info.correction_count);
  printStreamTable(stdout, info);
  return 0;
}

int runCheck(int argc, char** argv) {
  Args args = parseArgs(argc, argv, 2, {"-i", "-q", "--grid", "--reconstruct", "--format"},
                        {"--json", "--lossless", "--strict"});
  if (!args.error.empty()) return usageError("check", args.error);
  if (!args.has("-i")) return usageError("check", "check needs -i");
  EncodeOptions options;
  std::string why;
  if (!parseEncodeOptions(args, options, why)) return usageError("check", why);
  bool usage = false;
  MeshFileFormat format;
  Status st = meshFormatOf(args.get("-i"), args, usage, format);
  if (usage) return usageError("check", st.message);
  if (!st.ok()) return fail(st);
  Mesh mesh;
  std::vector<MeshNotice> notices;
  st = loadMesh(args.get("-i"), format, mesh, notices);
  if (st.ok()) st = reportNotices(args.get("-i"), mesh, &options, args.flag("--strict"), notices);
  if (!st.ok()) return fail(st);
  EncodeReport r;
  st = analyze(mesh, options, r);
  if (!st.ok()) return fail(about(args.get("-i"), st));
  const Reconstruction method = r.reconstruction;  // the fallback, where the encoder would take it
  uint64_t corrections = r.false_accepted + r.added_from_candidates + r.added_explicit;
  // Determined: the edge graph alone (no decision bit, no correction) gives the faces.
  bool determined = corrections == 0 && r.decisions == 0;
  if (args.flag("--json")) {
    std::printf("{\"file\": \"%s\", \"reconstruction\": \"%s\", \"vertices\": %zu, \"triangles\": %zu, "
                "\"candidates\": %llu, \"accepted_stage1\": %llu, \"accepted_stage2\": %llu, \"accepted_stage3\": %llu, "
                "\"rejected_stage4\": %llu, \"left_undecided\": %llu, \"open_border_vertices\": %llu, "
                "\"decisions\": %llu, \"listed_edges\": %llu, \"false_accepted\": %llu, \"faces_missed\": %llu, "
                "\"duplicate_copies\": %llu, "
                "\"removed\": %llu, \"added\": %llu, \"explicit\": %llu, \"corrections\": %llu, "
                "\"winding_exceptions\": %llu, \"determined\": %s, \"seconds\": %.6f}\n",
                args.get("-i").c_str(), reconstructionName(method), mesh.vertexCount(), mesh.triangleCount(),
                (unsigned long long)r.candidate_triangles, (unsigned long long)r.accepted_per_stage[0],
                (unsigned long long)r.accepted_per_stage[1], (unsigned long long)r.accepted_per_stage[2],
                (unsigned long long)r.accepted_per_stage[3], (unsigned long long)r.left_undecided,
                (unsigned long long)r.open_border_vertices, (unsigned long long)r.decisions,
                (unsigned long long)r.listed_edges,
                (unsigned long long)r.false_accepted, (unsigned long long)r.faces_missed,
                (unsigned long long)r.duplicate_copies,
                (unsigned long long)r.false_accepted, (unsigned long long)r.added_from_candidates,
                (unsigned long long)r.added_explicit, (unsigned long long)corrections,
                (unsigned long long)r.winding_exceptions, determined ? "true" : "false", r.reconstruction_seconds);
    return 0;
  }
  std::printf("%s: %zu vertices, %zu triangles; reconstruction: %s\n", args.get("-i").c_str(), mesh.vertexCount(),
              mesh.triangleCount(), reconstructionName(method));
  if (method == Reconstruction::kPaper)
    std::printf("candidates (3-cycles): %llu; accepted by stage 1/2/3: %llu/%llu/%llu; rejected by stage 4: %llu; "
                "undecided: %llu\n",
                (unsigned long long)r.candidate_triangles, (unsigned long long)r.accepted_per_stage[0],
                (unsigned long long)r.accepted_per_stage[1], (unsigned long long)r.accepted_per_stage[2],
                (unsigned long long)r.accepted_per_stage[3], (unsigned long long)r.left_undecided);
  else
    std::printf("candidates (3-cycles): %llu; decision bits: %llu; edges with listed face counts: %llu\n",
                (unsigned long long)r.candidate_triangles, (unsigned long long)r.decisions,
                (unsigned long long)r.listed_edges);
  std::printf("false triangles accepted: %llu; faces missed: %llu; extra copies of duplicate faces: %llu\n",
              (unsigned long long)r.false_accepted, (unsigned long long)r.faces_missed,
              (unsigned long long)r.duplicate_copies);
  std::printf("corrections: %llu (remove %llu, add %llu, explicit %llu); winding exceptions: %llu\n",
              (unsigned long long)corrections, (unsigned long long)r.false_accepted,
              (unsigned long long)r.added_from_candidates, (unsigned long long)r.added_explicit,
              (unsigned long long)r.winding_exceptions);
  std::printf(determined ? "the wire-frame determines the faces\n"
                         : "the wire-frame does not determine the faces under this reconstruction\n");
  return 0;
}

int runCompare(int argc, char** argv) {
  Args args = parseArgs(argc, argv, 2, {"-i", "-d", "-q", "-qn", "-qt", "-qc", "-qg", "--grid", "--format"},
                        {"--keep-order", "--lossless"});
  if (!args.error.empty()) return usageError("compare", args.error);
  if (!args.has("-i") || !args.has("-d")) return usageError("compare", "compare needs -i and -d");
  EncodeOptions options;
  std::string why;
  if (!parseEncodeOptions(args, options, why)) return usageError("compare", why);
  const std::string paths[2] = {args.get("-i"), args.get("-d")};
  if (paths[0] == "-" && paths[1] == "-") return usageError("compare", "only one of -i and -d can be stdin");
  // --format is the format of the input on stdin; a file's comes from its extension.
  if (args.has("--format") && paths[0] != "-" && paths[1] != "-")
    return usageError("compare", "--format names the format of the input read from stdin (-i - or -d -)");
  Mesh meshes[2];
  for (int k = 0; k < 2; ++k) {
    bool usage = false;
    MeshFileFormat format;
    Status st = meshFormatOf(paths[k], paths[k] == "-" ? args : Args{}, usage, format);
    if (usage) return usageError("compare", st.message);
    // (compare reads what decode wrote against its source: no warnings.)
    std::vector<MeshNotice> notices;
    if (st.ok()) st = loadMesh(paths[k], format, meshes[k], notices);
    if (!st.ok()) return fail(st);
  }
  const Mesh& original = meshes[0];
  const Mesh& decoded = meshes[1];
  Status st = verifyDecoded(original, options, decoded);
  if (!st.ok()) return fail(st);
  std::printf("equal: %zu vertices, %zu faces with their winding, max position error %.3g (step %.3g)\n",
              original.vertexCount(), original.triangleCount(), maxPositionError(original, options, decoded),
              gridStep(original, options));
  return 0;
}

int runDemo(int argc, char** argv) {
  Args args = parseArgs(argc, argv, 2, {"-q", "--level"}, {});
  if (!args.error.empty()) return usageError("demo", args.error);
  EncodeOptions options;
  std::string why;
  if (!parseEncodeOptions(args, options, why)) return usageError("demo", why);
  Mesh mesh = defaultMesh();
  std::printf("wfc demo: built-in default mesh (trefoil knot tube): %zu vertices, %zu triangles\n", mesh.vertexCount(),
              mesh.triangleCount());
  std::vector<uint8_t> stream;
  EncodeReport report;
  auto t0 = std::chrono::steady_clock::now();
  Status st = encode(mesh, options, stream, &report);
  double encode_seconds = secondsSince(t0);
  if (!st.ok()) return fail(st);
  Mesh decoded;
  auto t1 = std::chrono::steady_clock::now();
  st = decode(stream.data(), stream.size(), DecodeLimits{}, decoded);
  double decode_seconds = secondsSince(t1);
  if (!st.ok()) return fail(st);
  uint64_t raw_bytes = mesh.positions.size() * 4 + mesh.triangles.size() * 4;
  std::printf("encoded at q=%d, level %d: %zu bytes (%.3f bits/vertex; float arrays take %llu bytes)\n",
              options.quantization_bits, options.level, stream.size(),
              bitsPerVertex(stream.size(), mesh.vertexCount()), (unsigned long long)raw_bytes);
  printStreamTable(stdout, report.info);
  std::printf("candidates %llu, corrections %llu, winding exceptions %llu\n",
              (unsigned long long)report.candidate_triangles, (unsigned long long)report.info.correction_count,
              (unsigned long long)report.winding_exceptions);
  std::printf("encode %.2f ms, decode %.2f ms (%.1f million triangles/s)\n", 1e3 * encode_seconds,
              1e3 * decode_seconds, decode_seconds > 0 ? 1e-6 * double(mesh.triangleCount()) / decode_seconds : 0.0);
  st = verifyDecoded(mesh, options, decoded);
  if (!st.ok()) return fail(st);
  std::printf("decoded mesh equals the input: same %zu faces with the same winding, positions within half a step "
              "(max error %.3g, step %.3g)\n",
              decoded.triangleCount(), maxPositionError(mesh, options, decoded), gridStep(mesh, options));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "%s", topHelp().c_str());
    return kExitUsage;
  }
  std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::printf("%s", topHelp().c_str());
    return 0;
  }
  if (command == "--version") {
    // The format version is the one encode() writes, the only one decode() reads.
    std::printf("wfc %s (format version %u)\n", WFC_VERSION, formatVersion());
    return 0;
  }
  if (kCommandHelp.count(command) == 0) return usageError("", "unknown command '" + command + "'");
  for (int i = 2; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf("%s", kCommandHelp.at(command).c_str());
      return 0;
    }
  if (command == "encode") return runEncode(argc, argv);
  if (command == "decode") return runDecode(argc, argv);
  if (command == "info") return runInfo(argc, argv);
  if (command == "check") return runCheck(argc, argv);
  if (command == "compare") return runCompare(argc, argv);
  if (command == "gltf") return runGltf(argc, argv);
  return runDemo(argc, argv);
}
