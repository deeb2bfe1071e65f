#include "output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "common.hpp"

namespace gur::cli {

namespace {

namespace fs = std::filesystem;

bool stdout_was_closed = false;

std::string reason(int err) { return std::strerror(err); }

std::string directory_of(const std::string& path) {
  const fs::path p(path);
  const fs::path parent = p.parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// "" when `dir` is a directory we may write into.
std::string writable_dir(const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) return dir + ": " + reason(errno);
  if (!S_ISDIR(st.st_mode)) return dir + ": not a directory";
  if (::access(dir.c_str(), W_OK | X_OK) != 0) return dir + ": " + reason(errno);
  return {};
}

bool write_all(int fd, std::string_view data, int& err) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      err = errno;
      return false;
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

std::string write_file_atomic(const std::string& path, std::string_view content) {
  if (path.empty()) return "an empty file name";
  const std::string dir = directory_of(path);
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) return path + ": cannot create its directory: " + ec.message();
  }
  std::string tmp = path + ".tmp-XXXXXX";
  std::vector<char> name(tmp.begin(), tmp.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) return path + ": " + reason(errno);
  tmp.assign(name.data());
  // mkstemp creates the file with mode 0600; give it the mode a plain
  // open() would have given (0666 less the umask).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  int err = 0;
  bool ok = ::fchmod(fd, 0666 & ~mask) == 0 || (err = errno, false);
  ok = ok && write_all(fd, content, err);
  ok = ok && (::fsync(fd) == 0 || (err = errno, false));
  if (::close(fd) != 0 && ok) {
    err = errno;
    ok = false;
  }
  ok = ok && (::rename(tmp.c_str(), path.c_str()) == 0 || (err = errno, false));
  if (!ok) {
    ::unlink(tmp.c_str());
    return path + ": " + reason(err);
  }
  return {};
}

std::string check_output_file(const std::string& path) {
  if (path.empty()) return "an empty file name";
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return path + ": is a directory";
  const std::string dir = directory_of(path);
  std::error_code ec;
  if (!fs::exists(dir, ec)) return path + ": its directory " + dir + " does not exist";
  if (std::string e = writable_dir(dir); !e.empty()) return path + ": " + e;
  return {};
}

std::string check_output_dir(const std::string& dir) {
  if (dir.empty()) return "an empty directory name";
  fs::path p(dir);
  std::error_code ec;
  while (!p.empty() && !fs::exists(p, ec)) {
    if (!p.has_parent_path() || p.parent_path() == p) {
      p = ".";
      break;
    }
    p = p.parent_path();
  }
  if (p.empty()) p = ".";
  if (std::string e = writable_dir(p.string()); !e.empty()) return dir + ": " + e;
  return {};
}

void guard_standard_descriptors() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    // Standard input reads as empty; standard output and error take a
    // descriptor whose writes fail (a read-only one), so that the failure is
    // seen and reported rather than lost.
    const int got = ::open("/dev/null", O_RDONLY);
    if (got != fd && got >= 0) {
      ::dup2(got, fd);
      ::close(got);
    }
    if (fd == 1) stdout_was_closed = true;
  }
}

int finish_stdout(int code) {
  errno = 0;
  std::cout.flush();
  const bool stream_ok = static_cast<bool>(std::cout);
  const int flushed = std::fflush(stdout);
  const int err = errno;
  if (stream_ok && flushed == 0 && !std::ferror(stdout)) return code;
  const std::string why = stdout_was_closed ? std::string("standard output is closed")
                          : err != 0        ? reason(err)
                                            : std::string("the write failed");
  std::cerr << "gur: error writing standard output: " << why << '\n';
  return code == kExitOk ? kExitFailed : code;
}

}  // namespace gur::cli
