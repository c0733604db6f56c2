// Rate and ETA from the items finished since the process started.
#include "gn/app/progress.hpp"

#include <fmt/format.h>

#include <cmath>

namespace gn::app {

Progress::Progress(std::string what, std::int64_t done, std::int64_t total, double interval_s,
                   bool quiet)
    : what_(std::move(what)),
      start_done_(done),
      total_(total),
      interval_s_(interval_s),
      quiet_(quiet),
      start_(std::chrono::steady_clock::now()),
      last_(start_ - std::chrono::hours(1)) {}

void Progress::update(std::int64_t done, const std::string& detail) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_last < interval_s_ && done < total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done - start_done_) / elapsed : 0.0;
  const std::string eta =
      rate > 0 ? format_duration(static_cast<double>(total_ - done) / rate) : std::string("?");
  fmt::print(stderr, "{} {}/{}  {:.3g} {}/s  ETA {}  {}\n", what_, done, total_, rate, what_, eta,
             detail);
}

std::string format_duration(double seconds) {
  const auto s = static_cast<long>(std::lround(seconds));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

}  // namespace gn::app
