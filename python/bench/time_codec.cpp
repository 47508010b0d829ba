// The C++ side of python/bench/binding_overhead.py: median encode and decode times of one mesh
// file through the C++ API (default options), the figures the Python binding is compared with.
// Times are CPU seconds of this (single) thread, which other jobs on a shared machine disturb
// far less than wall-clock time.
//   time_codec MESH_FILE [REPEAT]   -> prints "encode_s decode_s bytes"
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "wfc/mesh_io.h"
#include "wfc/wfc.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: time_codec MESH_FILE [REPEAT]\n");
    return 2;
  }
  const int repeat = argc > 2 ? std::atoi(argv[2]) : 5;
  wfc::Mesh mesh;
  wfc::Status st = wfc::readMeshFile(argv[1], mesh);
  if (!st.ok()) {
    std::fprintf(stderr, "time_codec: %s (%s)\n", st.message.c_str(), wfc::errorName(st.code));
    return 1;
  }
  auto now = [] {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  };
  std::vector<double> enc, dec;
  std::vector<uint8_t> stream;
  for (int i = 0; i < repeat; ++i) {
    double t = now();
    st = wfc::encode(mesh, wfc::EncodeOptions{}, stream);
    enc.push_back(now() - t);
    if (!st.ok()) return 1;
    wfc::Mesh back;
    t = now();
    st = wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, back);
    dec.push_back(now() - t);
    if (!st.ok()) return 1;
  }
  std::sort(enc.begin(), enc.end());
  std::sort(dec.begin(), dec.end());
  std::printf("%.6f %.6f %zu\n", enc[enc.size() / 2], dec[dec.size() / 2], stream.size());
  return 0;
}
