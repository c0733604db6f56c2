// Running a tool as a subprocess with captured output, and what a refusal looks like (for
// end-to-end tests).
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace gn::test {

struct ProcessResult {
  int exit_code = -1;  ///< -1 if killed by a signal
  std::string out, err;
};

/// A child process running `argv`, stdout and stderr redirected to files.
class Process {
 public:
  /// With `unprivileged`, a child started by root runs as nobody (uid/gid 65534), so that file
  /// modes apply to it (root ignores them).
  Process(const std::vector<std::string>& argv, const std::string& log_prefix,
          bool unprivileged = false)
      : out_path_(log_prefix + ".out"), err_path_(log_prefix + ".err") {
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      const int out = open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(out, 1);
      dup2(err, 2);
      const int devnull = open("/dev/null", O_RDONLY);
      dup2(devnull, 0);
      if (unprivileged && geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(126);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  ~Process() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  /// True while the child has not exited.
  bool running() {
    if (reaped_) return false;
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      status_ = status;
      return false;
    }
    return true;
  }
  void kill_hard() { kill(pid_, SIGKILL); }

  ProcessResult wait() {
    if (!reaped_) {
      waitpid(pid_, &status_, 0);
      reaped_ = true;
    }
    ProcessResult r;
    r.exit_code = WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
    r.out = slurp(out_path_);
    r.err = slurp(err_path_);
    return r;
  }

 private:
  static std::string slurp(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::string out_path_, err_path_;
};

inline ProcessResult run_process(const std::vector<std::string>& argv, const std::string& log) {
  Process p(argv, log);
  return p.wait();
}

/// Lines of a captured stream (a tool's error is exactly one).
inline int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

/// Expects `r` to be a tool's refusal: exit 2 and one line on stderr that contains `mentions`.
inline void expect_refusal(const ProcessResult& r, const std::string& mentions) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(mentions), std::string::npos) << r.err;
}

/// run_process as an unprivileged user when run by root (see Process).
inline ProcessResult run_process_as_unprivileged(const std::vector<std::string>& argv,
                                                 const std::string& log) {
  Process p(argv, log, true);
  return p.wait();
}

}  // namespace gn::test
