// SPDX-License-Identifier: MIT
#include "crater/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "crater/errors.hpp"

namespace crater {

std::filesystem::path temporarySibling(const std::filesystem::path& path) {
  return path.parent_path() / (path.filename().string() + ".tmp." + std::to_string(::getpid()));
}

namespace {
[[noreturn]] void failWith(const std::string& what, const std::filesystem::path& path) {
  throw OutputError(what + " '" + path.string() + "': " + std::strerror(errno));
}

// TEST-ONLY fault injection (the reliability tests in tests/study use it; never set in production):
//   CRATER_TEST_KILL_AT=NAME:N     raise SIGKILL in the middle of the N-th atomic write of a file
//                                  named NAME (half the bytes in the temporary file, before the rename)
//   CRATER_TEST_FAIL_WRITE=NAME:N  the N-th and every later atomic write of NAME fails with ENOSPC
//                                  (a disk that filled up), after half the bytes are written
// NAME is a file name such as run.json or report.json; N counts from 1 within one process.
struct FaultPoint {
  std::string name;
  long n = 0;
  std::atomic<long> seen{0};
  explicit FaultPoint(const char* variable) {
    const char* text = std::getenv(variable);
    if (text == nullptr) return;
    const std::string spec(text);
    const auto colon = spec.rfind(':');
    if (colon == std::string::npos) return;
    name = spec.substr(0, colon);
    n = std::atol(spec.c_str() + colon + 1);
  }
  // Counts a write of `file`; true when this one is the N-th (or, with `and_later`, any later one).
  bool hit(const std::filesystem::path& file, bool and_later) {
    if (n <= 0 || file.filename().string() != name) return false;
    const long count = ++seen;
    return and_later ? count >= n : count == n;
  }
};

enum class Fault { none, kill, no_space };

Fault injectedFault(const std::filesystem::path& path) {
  static FaultPoint kill_at("CRATER_TEST_KILL_AT");
  static FaultPoint fail_write("CRATER_TEST_FAIL_WRITE");
  if (kill_at.hit(path, false)) return Fault::kill;
  if (fail_write.hit(path, true)) return Fault::no_space;
  return Fault::none;
}

void syncFile(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) failWith("cannot open for sync", path);
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) failWith("cannot sync", path);
}
}  // namespace

void commitFile(const std::filesystem::path& from, const std::filesystem::path& to) {
  syncFile(from);
  if (std::rename(from.c_str(), to.c_str()) != 0) failWith("cannot rename to", to);
}

void writeFileAtomic(const std::filesystem::path& path, const std::string& content) {
  const auto temporary = temporarySibling(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) failWith("cannot create", temporary);
  const Fault fault = injectedFault(path);
  const std::size_t stop_at = fault == Fault::none ? content.size() : content.size() / 2;
  std::size_t written = 0;
  while (written < content.size()) {
    if (written >= stop_at) {  // test-only (see injectedFault)
      if (fault == Fault::kill) {
        ::fsync(fd);
        ::raise(SIGKILL);
      }
      ::close(fd);
      ::unlink(temporary.c_str());
      errno = ENOSPC;
      failWith("cannot write", temporary);
    }
    const ssize_t n = ::write(fd, content.data() + written, stop_at - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      ::unlink(temporary.c_str());
      errno = saved;
      failWith("cannot write", temporary);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int saved = errno;
    ::unlink(temporary.c_str());
    errno = saved;
    failWith("cannot flush", temporary);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temporary.c_str());
    errno = saved;
    failWith("cannot rename to", path);
  }
}

}  // namespace crater
