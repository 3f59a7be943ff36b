#include "tmrrt/cli/output.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace tmrrt::cli {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void failWrite(const std::string& path, const std::string& reason) {
  throw std::runtime_error("cannot write " + path + ": " + reason);
}

/// Write all of `contents` to the new file `tmp` and flush it to disk; returns "" or the reason.
std::string writeAndSync(const std::string& tmp, const std::string& contents) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return std::strerror(errno);
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = n < 0 ? std::strerror(errno) : "short write";
      ::close(fd);
      return reason;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    return reason;
  }
  if (::close(fd) != 0) return std::strerror(errno);
  return "";
}

}  // namespace

std::string temporaryPath(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  const std::string name = ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                           "-" + p.filename().string();
  return (p.parent_path() / name).string();
}

void discardFile(const std::string& path) {
  std::error_code ec;
  fs::remove(path, ec);
}

void commitFile(const std::string& from, const std::string& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) {
    discardFile(from);
    failWrite(to, ec.message());
  }
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  const std::string tmp = temporaryPath(path);
  const std::string reason = writeAndSync(tmp, contents);
  if (!reason.empty()) {
    discardFile(tmp);
    failWrite(path, reason);
  }
  commitFile(tmp, path);
}

void checkWritableFolder(const std::string& dir, const std::string& what) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(what + " " + dir + ": " + ec.message());
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(what + " " + dir + ": not a folder");
  const std::string probe = temporaryPath(dir + "/probe");
  const std::string reason = writeAndSync(probe, "");
  discardFile(probe);
  if (!reason.empty()) throw std::runtime_error(what + " " + dir + ": " + reason);
}

}  // namespace tmrrt::cli
