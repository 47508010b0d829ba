#include "file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace wfc {

Status readAll(const std::string& path, std::string& bytes) {
  bytes.clear();
  FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) return Status::failure(Error::kIoError, path + ": cannot open: " + std::strerror(errno));
  char buffer[1 << 16];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) bytes.append(buffer, n);
  bool failed = std::ferror(f);
  if (f != stdin) std::fclose(f);
  if (failed) return Status::failure(Error::kIoError, path + ": read failed");
  return Status::success();
}

Status writeAtomically(const std::string& path, const std::string& bytes) {
  if (path == "-") {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
      return Status::failure(Error::kIoError, "stdout: write failed");
    return Status::success();
  }
  std::string temp = path + ".tmp-XXXXXX";
  int fd = mkstemp(&temp[0]);
  if (fd < 0) return Status::failure(Error::kIoError, path + ": cannot create a temporary file: " + std::strerror(errno));
  const char* p = bytes.data();
  size_t left = bytes.size();
  bool ok = true;
  while (left > 0) {
    ssize_t w = ::write(fd, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      ok = false;
      break;
    }
    p += w;
    left -= size_t(w);
  }
  // Files default to 0666 & ~umask, as any other tool's output would.
  mode_t mask = umask(0);
  umask(mask);
  ok = ok && fchmod(fd, 0666 & ~mask) == 0 && fsync(fd) == 0;
  ok = (::close(fd) == 0) && ok;
  if (!ok || std::rename(temp.c_str(), path.c_str()) != 0) {
    int saved = errno;
    std::remove(temp.c_str());
    return Status::failure(Error::kIoError, path + ": write failed: " + std::strerror(saved));
  }
  return Status::success();
}

}  // namespace wfc
