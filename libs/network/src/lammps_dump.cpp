// LAMMPS text dumps: `dump custom` (grains) and `dump local` (pair forces), matched by timestep.
//
// A dump is a sequence of snapshots, each a list of "ITEM: NAME" headers with their values:
// optional UNITS and TIME, TIMESTEP, NUMBER OF ATOMS (custom) or NUMBER OF ENTRIES (local),
// BOX BOUNDS with one boundary flag pair per dimension (pp periodic; f, s, m not) and a line
// "lo hi" per dimension (a third number, or the "xy xz yz" / "abc origin" keywords, mean a
// triclinic box), then ATOMS or ENTRIES naming the columns of the rows that follow.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>

#include "gn/core/error.hpp"
#include "gn/network/packing_import.hpp"
#include "import_frame.hpp"

namespace gn::network {
namespace {

using detail::parse_integer;
using detail::parse_number;
using detail::split_words;

struct DumpSnapshot {
  std::string_view file;
  bool local = false;  ///< dump local (ENTRIES) rather than dump custom (ATOMS)
  std::int64_t timestep = 0;
  std::optional<double> time;
  ImportBox box;
  std::vector<std::string_view> columns;
  std::vector<std::string_view> rows;
  int first_row_line = 0;  ///< 1-based line number of rows[0]
};

/// Splits one dump file into its snapshots.
class DumpParser {
 public:
  explicit DumpParser(const TextFile& file) : file_(file), lines_(detail::split_lines(file.text)) {}

  std::vector<DumpSnapshot> parse() {
    std::vector<DumpSnapshot> out;
    DumpSnapshot s;
    s.file = file_.name;
    std::size_t count = 0;
    bool have_count = false;
    bool have_timestep = false;
    while (k_ < lines_.size()) {
      const std::string_view line = next();
      if (split_words(line).empty()) continue;
      if (line.substr(0, 6) != "ITEM: ") fail("expected an 'ITEM:' line, found '{}'", line);
      const std::string_view item = line.substr(6);
      if (item == "UNITS") {
        next();
      } else if (item == "TIME") {
        s.time = number(next(), "TIME");
      } else if (item == "TIMESTEP") {
        s.timestep = integer(next(), "TIMESTEP");
        have_timestep = true;
      } else if (item == "NUMBER OF ATOMS" || item == "NUMBER OF ENTRIES") {
        s.local = item == "NUMBER OF ENTRIES";
        const std::int64_t n = integer(next(), std::string(item));
        if (n < 0) fail("{} is negative", item);
        count = static_cast<std::size_t>(n);
        have_count = true;
      } else if (item.substr(0, 10) == "BOX BOUNDS") {
        s.box = box(split_words(item.substr(10)));
      } else if (item.substr(0, 5) == "ATOMS" || item.substr(0, 7) == "ENTRIES") {
        if (!have_timestep || !have_count)
          fail("'ITEM: {}' before TIMESTEP and NUMBER OF ...", item);
        s.columns = split_words(item.substr(item[0] == 'A' ? 5 : 7));
        s.first_row_line = static_cast<int>(k_) + 1;
        for (std::size_t r = 0; r < count; ++r) s.rows.push_back(next());
        out.push_back(std::move(s));
        s = DumpSnapshot{};
        s.file = file_.name;
        have_count = false;
        have_timestep = false;
      } else {
        fail("unknown item 'ITEM: {}'", item);
      }
    }
    if (have_timestep) usage_error("{}: the last timestep has no ATOMS or ENTRIES", file_.name);
    if (out.empty()) usage_error("{}: no timestep found (not a LAMMPS text dump?)", file_.name);
    return out;
  }

 private:
  template <typename... Args>
  [[noreturn]] void fail(fmt::format_string<Args...> f, Args&&... args) const {
    usage_error("{}:{}: {}", file_.name, k_, fmt::format(f, std::forward<Args>(args)...));
  }

  std::string_view next() {
    if (k_ >= lines_.size())
      usage_error("{}: unexpected end of file after line {}", file_.name, k_);
    return lines_[k_++];
  }

  double number(std::string_view text, std::string_view what) const {
    const auto words = split_words(text);
    const auto v = words.size() == 1 ? parse_number(words[0]) : std::nullopt;
    if (!v) fail("{} '{}' is not a number", what, text);
    return *v;
  }

  std::int64_t integer(std::string_view text, const std::string& what) const {
    const auto words = split_words(text);
    const auto v = words.size() == 1 ? parse_integer(words[0]) : std::nullopt;
    if (!v) fail("{} '{}' is not an integer", what, text);
    return *v;
  }

  ImportBox box(const std::vector<std::string_view>& flags) {
    if (!flags.empty() && (flags[0] == "xy" || flags[0] == "abc"))
      fail("triclinic box (BOX BOUNDS {}): netan import reads orthogonal 2D boxes only",
           fmt::join(flags, " "));
    if (flags.size() != 3)
      fail("BOX BOUNDS: expected three boundary flags, found {}", flags.size());
    double bounds[3][2] = {};
    for (auto& b : bounds) {
      const std::string_view line = next();
      const auto words = split_words(line);
      if (words.size() == 3)
        fail("triclinic box (a tilt factor on '{}'): netan import reads orthogonal boxes only",
             line);
      if (words.size() != 2) fail("BOX BOUNDS: expected 'lo hi', found '{}'", line);
      for (int e = 0; e < 2; ++e) {
        const auto v = parse_number(words[e]);
        if (!v) fail("BOX BOUNDS: '{}' is not a number", words[e]);
        b[e] = *v;
      }
      if (!(b[0] < b[1])) fail("BOX BOUNDS: lo {} is not below hi {}", b[0], b[1]);
    }
    const bool px = flags[0] == "pp", py = flags[1] == "pp";
    if (px != py)
      fail(
          "the box is periodic in {} but not in {} (BOX BOUNDS {}): netan import reads boxes "
          "periodic in x and y, or walled",
          px ? "x" : "y", px ? "y" : "x", fmt::join(flags, " "));
    return {bounds[0][0], bounds[0][1], bounds[1][0], bounds[1][1], px};
  }

  const TextFile& file_;
  std::vector<std::string_view> lines_;
  std::size_t k_ = 0;
};

/// Index of the first column named one of `names`, or -1.
int find_column(const std::vector<std::string_view>& columns,
                std::initializer_list<std::string_view> names) {
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (const std::string_view n : names)
      if (columns[c] == n) return static_cast<int>(c);
  return -1;
}

/// The fields of row r of a snapshot, checked against its column count.
std::vector<std::string_view> fields(const DumpSnapshot& s, std::size_t r) {
  auto f = split_words(s.rows[r]);
  if (f.size() != s.columns.size())
    usage_error("{}:{}: {} fields, the ITEM line names {} columns", s.file,
                s.first_row_line + static_cast<int>(r), f.size(), s.columns.size());
  return f;
}

double field_number(const DumpSnapshot& s, std::size_t r, const std::vector<std::string_view>& f,
                    int c) {
  const auto v = parse_number(f[static_cast<std::size_t>(c)]);
  if (!v)
    usage_error("{}:{}: {} '{}' is not a finite number", s.file,
                s.first_row_line + static_cast<int>(r), s.columns[static_cast<std::size_t>(c)],
                f[static_cast<std::size_t>(c)]);
  return *v;
}

std::int64_t field_id(const DumpSnapshot& s, std::size_t r, const std::vector<std::string_view>& f,
                      int c) {
  const auto v = parse_integer(f[static_cast<std::size_t>(c)]);
  if (!v || *v < 0)
    usage_error("{}:{}: {} '{}' is not an atom id", s.file, s.first_row_line + static_cast<int>(r),
                s.columns[static_cast<std::size_t>(c)], f[static_cast<std::size_t>(c)]);
  return *v;
}

void read_grains(const DumpSnapshot& s, const ImportOptions& options, detail::RawFrame& frame) {
  const auto& cols = s.columns;
  const int c_id = find_column(cols, {"id"});
  const int c_x = find_column(cols, {"x", "xu", "xs"});
  const int c_y = find_column(cols, {"y", "yu", "ys"});
  const int c_z = find_column(cols, {"z", "zu", "zs"});
  const int c_r = find_column(cols, {"radius"});
  const int c_d = find_column(cols, {"diameter"});
  if (c_id < 0 || c_x < 0 || c_y < 0)
    usage_error("{}: timestep {}: the ATOMS columns ({}) need id, x and y", s.file, s.timestep,
                fmt::join(cols, " "));
  if (c_r < 0 && c_d < 0 && !options.radius)
    usage_error(
        "{}: timestep {}: no radius or diameter column: give the radius of every grain "
        "(--radius)",
        s.file, s.timestep);
  const int c_vx = find_column(cols, {"vx"}), c_vy = find_column(cols, {"vy"});
  const int c_fx = find_column(cols, {"fx"}), c_fy = find_column(cols, {"fy"});
  const int c_w = find_column(cols, {"omegaz"});
  frame.has_velocity = c_vx >= 0 && c_vy >= 0;
  frame.has_force = c_fx >= 0 && c_fy >= 0;
  frame.has_omega = c_w >= 0;
  const bool scaled_x = cols[static_cast<std::size_t>(c_x)] == "xs";
  const bool scaled_y = cols[static_cast<std::size_t>(c_y)] == "ys";
  const ImportBox& b = s.box;
  std::vector<double> z;
  for (std::size_t r = 0; r < s.rows.size(); ++r) {
    const auto f = fields(s, r);
    detail::RawGrain g;
    g.id = field_id(s, r, f, c_id);
    g.x = field_number(s, r, f, c_x);
    g.y = field_number(s, r, f, c_y);
    if (scaled_x) g.x = b.x0 + g.x * (b.x1 - b.x0);
    if (scaled_y) g.y = b.y0 + g.y * (b.y1 - b.y0);
    if (c_z >= 0) z.push_back(field_number(s, r, f, c_z));
    g.r = c_r >= 0   ? field_number(s, r, f, c_r)
          : c_d >= 0 ? 0.5 * field_number(s, r, f, c_d)
                     : *options.radius;
    if (frame.has_velocity) {
      g.vx = field_number(s, r, f, c_vx);
      g.vy = field_number(s, r, f, c_vy);
    }
    if (frame.has_force) {
      g.fx = field_number(s, r, f, c_fx);
      g.fy = field_number(s, r, f, c_fy);
    }
    if (frame.has_omega) g.omega = field_number(s, r, f, c_w);
    frame.grains.push_back(g);
  }
  detail::require_flat(z, s.file, s.timestep);
}

/// The meaning of each ENTRIES column: the option's words, else the column names.
std::vector<std::string> pair_meanings(const DumpSnapshot& s, const ImportOptions& options) {
  static const std::map<std::string_view, std::string> kByName = {
      {"id1", "id1"},    {"patom1", "id1"}, {"natom1", "id1"}, {"i", "id1"}, {"id2", "id2"},
      {"patom2", "id2"}, {"natom2", "id2"}, {"j", "id2"},      {"fx", "fx"}, {"fy", "fy"},
      {"fn", "fn"},      {"ft", "ft"},      {"cx", "cx"},      {"cy", "cy"}};
  std::vector<std::string> out;
  if (!options.pair_columns.empty()) {
    if (options.pair_columns.size() != s.columns.size())
      usage_error("{}: timestep {}: --pair-columns names {} columns, the ENTRIES line has {} ({})",
                  s.file, s.timestep, options.pair_columns.size(), s.columns.size(),
                  fmt::join(s.columns, " "));
    out = options.pair_columns;
  } else {
    for (const std::string_view c : s.columns) {
      const auto it = kByName.find(c);
      if (it == kByName.end())
        usage_error(
            "{}: ENTRIES column '{}' has no meaning netan knows: name every column with "
            "--pair-columns (e.g. id1,id2,fx,fy,-,fx,fy,- for patom1 patom2 and pair/local "
            "fx fy fz p1 p2 p3)",
            s.file, c);
      out.push_back(it->second);
    }
  }
  for (const std::string& m : out) {
    static const std::vector<std::string> kWords = {"id1", "id2", "fx", "fy", "fn",
                                                    "ft",  "cx",  "cy", "-"};
    if (std::find(kWords.begin(), kWords.end(), m) == kWords.end())
      usage_error("--pair-columns: unknown word '{}' (expected {})", m, fmt::join(kWords, ", "));
  }
  const auto n = [&](std::string_view w) { return std::count(out.begin(), out.end(), w); };
  if (n("id1") != 1 || n("id2") != 1)
    usage_error("{}: the pair columns ({}) need id1 and id2 once each", s.file,
                fmt::join(out, ","));
  const bool vector = n("fx") > 0 || n("fy") > 0;
  if (vector && (n("fx") == 0 || n("fy") == 0 || n("fn") > 0 || n("ft") > 0))
    usage_error("{}: the pair columns ({}) need fx and fy, or fn (and ft), not both", s.file,
                fmt::join(out, ","));
  if (!vector && n("fn") != 1)
    usage_error("{}: the pair columns ({}) need the force: fx and fy, or fn", s.file,
                fmt::join(out, ","));
  if (n("cx") != n("cy") || n("cx") > 1)
    usage_error("{}: the pair columns ({}) need cx and cy once each or not at all", s.file,
                fmt::join(out, ","));
  return out;
}

void read_pairs(const DumpSnapshot& s, const ImportOptions& options, detail::RawFrame& frame) {
  const std::vector<std::string> meaning = pair_meanings(s, options);
  const bool vector = std::count(meaning.begin(), meaning.end(), "fx") > 0;
  frame.pairs_name = std::string(s.file);
  for (std::size_t r = 0; r < s.rows.size(); ++r) {
    const auto f = fields(s, r);
    detail::RawPair p;
    p.vector = vector;
    p.line = s.first_row_line + static_cast<int>(r);
    std::optional<double> cx, cy;
    for (std::size_t c = 0; c < meaning.size(); ++c) {
      const std::string& m = meaning[c];
      const int ci = static_cast<int>(c);
      if (m == "id1") p.a = field_id(s, r, f, ci);
      if (m == "id2") p.b = field_id(s, r, f, ci);
      if (m == "fx" || m == "fn") p.f1 += field_number(s, r, f, ci);
      if (m == "fy" || m == "ft") p.f2 += field_number(s, r, f, ci);
      if (m == "cx") cx = field_number(s, r, f, ci);
      if (m == "cy") cy = field_number(s, r, f, ci);
    }
    if (cx) p.point = Vec2(*cx, *cy);
    if (!vector && p.f1 < 0.0)
      usage_error("{}:{}: normal force fn = {} is negative", s.file, p.line, p.f1);
    frame.pairs.push_back(p);
  }
}

}  // namespace

std::vector<ImportedFrame> read_lammps_dumps(std::span<const TextFile> files,
                                             const ImportOptions& options) {
  std::map<std::int64_t, DumpSnapshot> grains, pairs;
  for (const TextFile& file : files) {
    for (DumpSnapshot& s : DumpParser(file).parse()) {
      auto& into = s.local ? pairs : grains;
      const std::int64_t t = s.timestep;
      const auto [it, fresh] = into.try_emplace(t, std::move(s));
      if (!fresh)
        usage_error("{}: timestep {} of the {} is also in {}", file.name, t,
                    it->second.local ? "pair forces" : "grains", it->second.file);
    }
  }
  if (grains.empty()) usage_error("no dump custom of the grains (ITEM: NUMBER OF ATOMS) given");
  if (pairs.empty())
    usage_error(
        "no dump local of the pair forces (ITEM: NUMBER OF ENTRIES) given: the contacts "
        "and their forces come from it");
  for (const auto& [t, s] : pairs)
    if (!grains.count(t))
      usage_error("{}: timestep {} has pair forces but no grains in the dump custom files", s.file,
                  t);
  std::vector<ImportedFrame> out;
  for (const auto& [t, s] : grains) {
    const auto p = pairs.find(t);
    if (p == pairs.end())
      usage_error("{}: timestep {} has no pair forces in the dump local files", s.file, t);
    detail::RawFrame frame;
    frame.grains_name = std::string(s.file);
    frame.timestep = t;
    frame.time = s.time;
    frame.box = s.box;
    read_grains(s, options, frame);
    read_pairs(p->second, options, frame);
    out.push_back(detail::build_frame(std::move(frame), true));
  }
  return out;
}

}  // namespace gn::network
