// The tools' data streams: standard output and output files with every write checked, files
// replaced atomically, "-" for standard input or output, and a broken pipe ending quietly.
//
// The contract every tool follows (docs/tools.md, "Shell use"): standard output carries data only,
// in a stated format; messages go to standard error. A data file is written to a temporary file in
// its directory and renamed onto its name only when complete, so a failed export or render
// leaves the old file (or none) and no partial one. Rejected: writing in place through stdio and
// checking at exit (a full disk would leave a truncated file), and leaving SIGPIPE at its
// default (the process would die inside a write, before destructors remove temporary files).
#pragma once

#include <fmt/format.h>

#include <exception>
#include <fstream>
#include <iosfwd>
#include <iterator>
#include <string>
#include <string_view>

namespace gn::app {

/// True for "-", which names standard input or standard output wherever a file is expected.
[[nodiscard]] inline bool is_std_stream(std::string_view path) { return path == "-"; }

/// Thrown when standard output is a pipe whose reader has gone (EPIPE): run_main then ends the
/// process by SIGPIPE, without a message, as a shell pipeline expects (`... | head -1`).
class BrokenPipe : public std::exception {
 public:
  [[nodiscard]] const char* what() const noexcept override { return "broken pipe"; }
};

/// One data stream: standard output for "-", else the file `path`. Writes are buffered and
/// checked; a failure throws gn::RuntimeError naming the stream (exit 1), or BrokenPipe.
/// A regular file (new or existing) is written as a temporary file `.NAME.XXXXXX` beside it and
/// renamed onto it by commit(); destroyed without commit(), the temporary file is removed. An
/// existing non-regular file (a device such as /dev/null, a FIFO, a symbolic link) is written in
/// place. A path that cannot be written at all (a missing, read-only or unwritable directory,
/// a directory as the name) throws gn::UsageError (exit 2); create the Output before opening
/// anything else, so that such a refusal touches no other file.
class Output {
 public:
  explicit Output(std::string path);
  Output(Output&& other) noexcept;
  Output& operator=(Output&&) = delete;
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  ~Output();

  void write(std::string_view data);
  template <typename... Args>
  void print(fmt::format_string<Args...> f, Args&&... args) {
    fmt::format_to(std::back_inserter(buffer_), f, std::forward<Args>(args)...);
    if (buffer_.size() >= kFlushAt) flush();
  }
  /// Writes out the buffer; for a file also syncs it to the disk and closes it, so that every
  /// error the data could meet has been seen. Standard output stays open (run_main closes it).
  void close();
  /// close(), then renames the temporary file onto the path: the data is in place.
  void commit();

  /// "standard output" or 'path', for messages.
  [[nodiscard]] std::string name() const;
  [[nodiscard]] bool is_stdout() const { return to_stdout_; }

 private:
  static constexpr std::size_t kFlushAt = 1 << 16;
  void flush();
  [[noreturn]] void fail(const char* what, int error) const;

  std::string path_;
  std::string temp_;  ///< the temporary file, empty when writing in place
  int fd_ = -1;
  bool to_stdout_ = false;
  std::string buffer_;
  bool closed_ = false;
};

/// Writes `data` on standard output now (written and flushed): the run id, a JSON document.
void write_stdout(std::string_view data);

/// Flushes and closes standard output (stdio and iostreams) at the end of a tool, so that data
/// written anywhere (also --help) that cannot be delivered is an error, not exit 0.
/// Throws gn::RuntimeError, or BrokenPipe.
void close_stdout();

/// A file to read, or standard input for "-"; a file that cannot be opened throws
/// gn::UsageError naming it (exit 2).
class Input {
 public:
  explicit Input(const std::string& path);
  [[nodiscard]] std::istream& stream() { return *in_; }
  /// "standard input" or the path, for messages.
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::ifstream file_;
  std::istream* in_;
  std::string name_;
};

}  // namespace gn::app
