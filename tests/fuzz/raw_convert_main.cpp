// fuzz_raw_convert: wfc streams <-> fuzz_decode_raw inputs.
//   fuzz_raw_convert unpack OUT_DIR STREAM...   each stream -> OUT_DIR/<name>.raw
//   fuzz_raw_convert pack OUT_DIR RAW...        each raw input -> OUT_DIR/<name>.wfc
// "pack" turns a fuzz_decode_raw crash input into the .wfc file the decoder saw.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "raw_container.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 4 || (std::strcmp(argv[1], "unpack") != 0 && std::strcmp(argv[1], "pack") != 0)) {
    std::fprintf(stderr, "usage: fuzz_raw_convert unpack|pack OUT_DIR FILE...\n");
    return 2;
  }
  const bool unpack = std::strcmp(argv[1], "unpack") == 0;
  fs::create_directories(argv[2]);
  int failures = 0;
  for (int i = 3; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    wfc_test::RawContainer c;
    std::vector<uint8_t> out;
    bool ok = unpack ? wfc_test::unpackStream(bytes.data(), bytes.size(), c)
                     : wfc_test::parseRaw(bytes.data(), bytes.size(), c);
    if (ok) {
      if (unpack) wfc_test::serializeRaw(c, out);
      else ok = wfc_test::packStream(c, out);
    }
    if (!ok) {
      std::fprintf(stderr, "fuzz_raw_convert: %s: not a %s\n", argv[i], unpack ? "wfc container" : "raw container");
      ++failures;
      continue;
    }
    fs::path target = fs::path(argv[2]) / (fs::path(argv[i]).filename().string() + (unpack ? ".raw" : ".wfc"));
    std::ofstream(target, std::ios::binary).write(reinterpret_cast<const char*>(out.data()), std::streamsize(out.size()));
  }
  return failures ? 1 : 0;
}
