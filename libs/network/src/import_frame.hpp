// What the format readers of packing_import.hpp share: a frame as read (ids, rows of pair
// forces in the file's convention) and its conversion to a canonical ImportedFrame.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gn/network/packing_import.hpp"

namespace gn::network::detail {

struct RawGrain {
  std::int64_t id = 0;
  double x = 0.0, y = 0.0, r = 0.0;
  double vx = 0.0, vy = 0.0, fx = 0.0, fy = 0.0, omega = 0.0;
};

/// One pair row as the file gives it, in terms of source ids.
struct RawPair {
  std::int64_t a = 0, b = 0;  ///< ids; b < 0 a wall (scalar rows only)
  bool vector = false;        ///< true: (f1, f2) = force on a (x, y); false: (f1, f2) = (F_n, F_t)
  double f1 = 0.0, f2 = 0.0;
  std::optional<Vec2> point;
  int line = 0;
};

struct RawFrame {
  std::string grains_name, pairs_name;  ///< files, for messages
  std::int64_t timestep = 0;
  std::optional<double> time;
  std::map<std::string, std::string> info;
  std::vector<RawGrain> grains;
  bool has_velocity = false, has_force = false, has_omega = false;
  std::vector<RawPair> pairs;
  ImportBox box;
};

/// Sorts the grains by id, orients each pair as (i, j) with i < j, projects vector forces on
/// the line of centres (ImportedFrame's convention), drops non-overlapping pairs if asked, fills
/// missing contact points, merges duplicates. Throws gn::UsageError naming the file and line of
/// a bad row.
ImportedFrame build_frame(RawFrame&& raw, bool drop_non_touching);

/// The box of a file that states none: walls and floor at the outermost grain edges.
ImportBox bounding_box(const std::vector<RawGrain>& grains);

/// Throws gn::UsageError if the z values of a frame differ (a 3D packing).
void require_flat(const std::vector<double>& z, std::string_view name, std::int64_t frame);

/// Parses a whole string_view as a finite double / an integer; nullopt if it is not one.
std::optional<double> parse_number(std::string_view text);
std::optional<std::int64_t> parse_integer(std::string_view text);

/// Whitespace-separated fields of a line.
std::vector<std::string_view> split_words(std::string_view line);

/// Lines of a text (without their '\n' and a trailing '\r').
std::vector<std::string_view> split_lines(std::string_view text);

}  // namespace gn::network::detail
