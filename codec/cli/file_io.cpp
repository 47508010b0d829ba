#include "file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace wfc {

namespace {

// The folder a path's file is in, as the user wrote it ("." for none).
std::string folderOf(const std::string& path) {
  size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Why a file cannot be created in path's folder, from mkstemp's errno.
std::string whyNotCreated(const std::string& path, int error) {
  const std::string folder = folderOf(path);
  switch (error) {
    case ENOENT: return "the folder '" + folder + "' does not exist";
    case ENOTDIR: return "'" + folder + "' is not a folder";
    case EACCES:
    case EPERM: return "no permission to write in the folder '" + folder + "'";
    case EROFS: return "the folder '" + folder + "' is on a read-only file system";
    default: return std::string("cannot create a file in '") + folder + "': " + std::strerror(error);
  }
}

}  // namespace

Status readAll(const std::string& path, std::string& bytes) {
  bytes.clear();
  FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) return Status::failure(Error::kIoError, path + ": cannot open: " + std::strerror(errno));
  struct stat info;
  if (f != stdin && fstat(fileno(f), &info) == 0 && S_ISDIR(info.st_mode)) {
    std::fclose(f);
    return Status::failure(Error::kIoError, path + ": is a directory, not a file");
  }
  char buffer[1 << 16];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) bytes.append(buffer, n);
  bool failed = std::ferror(f);
  int error = errno;
  if (f != stdin) std::fclose(f);
  if (failed)
    return Status::failure(Error::kIoError, (path == "-" ? std::string("stdin") : path) + ": read failed: " +
                                                std::strerror(error));
  return Status::success();
}

bool sameFile(const std::string& a, const std::string& b) {
  if (a == "-" || b == "-") return false;
  struct stat sa, sb;
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

Status writeAtomically(const std::string& path, const std::string& bytes) {
  if (path == "-") {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
      return Status::failure(Error::kIoError, "stdout: write failed");
    return Status::success();
  }
  struct stat info;
  if (stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    return Status::failure(Error::kIoError, path + ": is a directory, not a file");
  std::string temp = path + ".tmp-XXXXXX";
  int fd = mkstemp(&temp[0]);
  if (fd < 0) return Status::failure(Error::kIoError, path + ": cannot write: " + whyNotCreated(path, errno));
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
