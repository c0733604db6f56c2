// Progress lines on stderr with rate and ETA, at most one every few seconds.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace gn::app {

class Progress {
 public:
  /// `what` names the unit ("taps"); `total` items are to be done, `done` already are.
  Progress(std::string what, std::int64_t done, std::int64_t total, double interval_s, bool quiet);
  /// Reports that item `done` is finished; `detail` is appended to the line.
  void update(std::int64_t done, const std::string& detail);
  /// Changes the amount of work (when it turns out smaller or larger than first thought).
  void set_total(std::int64_t total) { total_ = total; }

 private:
  std::string what_;
  std::int64_t start_done_, total_;
  double interval_s_;
  bool quiet_;
  std::chrono::steady_clock::time_point start_, last_;
};

/// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace gn::app
