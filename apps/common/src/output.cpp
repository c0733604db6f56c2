// Checked, atomic data output and "-" streams (see output.hpp).
#include "gn/app/output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "gn/core/error.hpp"

namespace gn::app {
namespace {

/// Mode of a new file: what open(..., 0666) would give under the process's umask.
mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

/// Errors of creating a file that say the path itself is unusable (the user's choice: exit 2),
/// not that the environment failed while writing (a full disk, an I/O error: exit 1).
bool refused_path(int error) {
  return error == EACCES || error == EPERM || error == EROFS || error == ENAMETOOLONG ||
         error == ELOOP || error == EISDIR;
}

}  // namespace

Output::Output(std::string path) : path_(std::move(path)) {
  if (is_std_stream(path_)) {
    // Data written through stdio before this stream comes first.
    std::cout.flush();
    std::fflush(stdout);
    fd_ = 1;
    to_stdout_ = true;
    return;
  }
  struct stat st {};
  const bool exists = ::lstat(path_.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) usage_error("cannot write '{}': it is a directory", path_);
  if (exists && !S_ISREG(st.st_mode)) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      const int error = errno;
      if (refused_path(error)) usage_error("cannot write '{}': {}", path_, std::strerror(error));
      fail("open", error);
    }
    return;
  }
  const std::filesystem::path target(path_);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string temp = (dir / fmt::format(".{}.XXXXXX", target.filename().string())).string();
  fd_ = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd_ < 0) {
    const int error = errno;
    if (error == ENOENT || error == ENOTDIR)
      usage_error("cannot write '{}': no directory '{}'", path_, dir.string());
    if (refused_path(error))
      usage_error("cannot write '{}' in '{}': {}", path_, dir.string(), std::strerror(error));
    fail("create a file for", error);
  }
  temp_ = std::move(temp);
  if (::fchmod(fd_, exists ? (st.st_mode & 07777) : new_file_mode()) != 0) fail("write", errno);
}

Output::Output(Output&& other) noexcept
    : path_(std::move(other.path_)),
      temp_(std::move(other.temp_)),
      fd_(other.fd_),
      to_stdout_(other.to_stdout_),
      buffer_(std::move(other.buffer_)),
      closed_(other.closed_) {
  other.temp_.clear();
  other.fd_ = -1;
  other.closed_ = true;
}

Output::~Output() {
  if (!to_stdout_ && fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

std::string Output::name() const {
  return to_stdout_ ? std::string("standard output") : fmt::format("'{}'", path_);
}

void Output::fail(const char* what, int error) const {
  if (error == EPIPE) throw BrokenPipe();
  runtime_error("cannot {} {}: {}", what, name(), std::strerror(error));
}

void Output::write(std::string_view data) {
  buffer_.append(data);
  if (buffer_.size() >= kFlushAt) flush();
}

void Output::flush() {
  GN_ASSERT(!closed_);
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      buffer_.clear();
      fail("write", error);
    }
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void Output::close() {
  if (closed_) return;
  flush();
  closed_ = true;
  if (to_stdout_) return;
  // A temporary file reaches the disk before it replaces the old one (delayed allocation would
  // otherwise report a full disk only after the rename, or never).
  if (!temp_.empty() && ::fsync(fd_) != 0) fail("write", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("write", errno);
}

void Output::commit() {
  close();
  if (temp_.empty()) return;
  if (::rename(temp_.c_str(), path_.c_str()) != 0) fail("rename a file onto", errno);
  temp_.clear();
}

void write_stdout(std::string_view data) {
  Output out("-");
  out.write(data);
  out.close();
}

void close_stdout() {
  std::cout.flush();
  const bool lost = !std::cout || std::ferror(stdout) != 0;
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  // Closing reports what only the close can see (a file on NFS); EBADF there means standard
  // output was closed when the tool started and nothing was written to it.
  const bool closed = std::fclose(stdout) == 0 || errno == EBADF;
  if (!flushed || !closed) {
    const int e = flushed ? errno : error;
    if (e == EPIPE) throw BrokenPipe();
    runtime_error("cannot write standard output: {}", std::strerror(e));
  }
  if (lost) runtime_error("cannot write standard output");
}

Input::Input(const std::string& path) : in_(&file_) {
  if (is_std_stream(path)) {
    in_ = &std::cin;
    name_ = "standard input";
    return;
  }
  file_.open(path);
  if (!file_) usage_error("cannot read '{}': {}", path, std::strerror(errno));
  name_ = path;
}

}  // namespace gn::app
