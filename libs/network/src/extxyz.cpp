// Extended XYZ frames (a count line, a comment line of key=value pairs, one row per grain) and
// the CSV files of their contacts.
//
// The comment line's Properties key names the columns as name:type:count triples (R real,
// I integer, S string, L logical); Lattice holds the three cell vectors, pbc one flag per
// vector; OVITO adds Origin. Without Properties the columns are species and pos (3 reals).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "gn/core/error.hpp"
#include "gn/network/csv_packing.hpp"
#include "gn/network/packing_import.hpp"
#include "import_frame.hpp"

namespace gn::network {
namespace {

using detail::parse_integer;
using detail::parse_number;
using detail::split_words;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// key=value pairs of a comment line; values may be "quoted"; keys are lowercased.
std::map<std::string, std::string> parse_comment(std::string_view line) {
  std::map<std::string, std::string> out;
  std::size_t k = 0;
  const auto space = [&](std::size_t i) { return line[i] == ' ' || line[i] == '\t'; };
  while (k < line.size()) {
    while (k < line.size() && space(k)) ++k;
    const std::size_t key_begin = k;
    while (k < line.size() && !space(k) && line[k] != '=') ++k;
    const std::string key = lower(line.substr(key_begin, k - key_begin));
    if (key.empty()) {
      ++k;
      continue;
    }
    std::string value = "T";  // a bare key is a true flag
    if (k < line.size() && line[k] == '=') {
      ++k;
      value.clear();
      if (k < line.size() && line[k] == '"') {
        for (++k; k < line.size() && line[k] != '"'; ++k) {
          if (line[k] == '\\' && k + 1 < line.size()) ++k;
          value += line[k];
        }
        ++k;
      } else {
        while (k < line.size() && !space(k)) value += line[k++];
      }
    }
    out[key] = value;
  }
  return out;
}

struct Column {
  std::size_t first = 0, count = 0;
};

/// Columns of a frame by lowercased property name.
std::map<std::string, Column> parse_properties(const std::string& spec, std::string_view where) {
  std::map<std::string, Column> out;
  std::vector<std::string> parts;
  std::stringstream ss(spec);
  for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
  if (parts.size() % 3 != 0)
    usage_error("{}: Properties '{}' is not a list of name:type:count", where, spec);
  std::size_t col = 0;
  for (std::size_t k = 0; k < parts.size(); k += 3) {
    const auto n = parse_integer(parts[k + 2]);
    if (!n || *n < 1) usage_error("{}: Properties '{}': bad count '{}'", where, spec, parts[k + 2]);
    out[lower(parts[k])] = {col, static_cast<std::size_t>(*n)};
    col += static_cast<std::size_t>(*n);
  }
  return out;
}

std::vector<double> numbers(const std::string& text, std::string_view key, std::string_view where) {
  std::vector<double> out;
  for (const std::string_view w : split_words(text)) {
    const auto v = parse_number(w);
    if (!v) usage_error("{}: {}=\"{}\": '{}' is not a number", where, key, text, w);
    out.push_back(*v);
  }
  return out;
}

bool flag(std::string_view w) {
  const std::string l = lower(w);
  return l == "t" || l == "true" || l == "1";
}

/// The box from Lattice, pbc and Origin; nullopt without a Lattice.
std::optional<ImportBox> frame_box(const std::map<std::string, std::string>& kv,
                                   std::string_view where) {
  const auto lat = kv.find("lattice");
  std::vector<bool> pbc;
  if (const auto p = kv.find("pbc"); p != kv.end())
    for (const std::string_view w : split_words(p->second)) pbc.push_back(flag(w));
  if (lat == kv.end()) {
    if (std::find(pbc.begin(), pbc.end(), true) != pbc.end())
      usage_error("{}: pbc=\"{}\" without a Lattice", where, kv.at("pbc"));
    return std::nullopt;
  }
  const std::vector<double> l = numbers(lat->second, "Lattice", where);
  if (l.size() != 9) usage_error("{}: Lattice has {} numbers, expected 9", where, l.size());
  if (l[1] != 0.0 || l[2] != 0.0 || l[3] != 0.0 || l[5] != 0.0)
    usage_error("{}: Lattice=\"{}\" is triclinic: netan import reads orthogonal 2D cells only",
                where, lat->second);
  if (!(l[0] > 0.0 && l[4] > 0.0))
    usage_error("{}: Lattice=\"{}\": the cell sides must be > 0", where, lat->second);
  if (pbc.empty()) pbc = {true, true, true};  // ASE's default with a Lattice
  if (pbc.size() < 2) usage_error("{}: pbc=\"{}\" needs a flag per direction", where, kv.at("pbc"));
  if (pbc[0] != pbc[1])
    usage_error(
        "{}: pbc=\"{}\" is periodic in only one of x, y: netan import reads cells "
        "periodic in x and y, or walled",
        where, kv.at("pbc"));
  double ox = 0.0, oy = 0.0;
  if (const auto o = kv.find("origin"); o != kv.end()) {
    const std::vector<double> v = numbers(o->second, "Origin", where);
    if (v.size() != 3) usage_error("{}: Origin has {} numbers, expected 3", where, v.size());
    ox = v[0];
    oy = v[1];
  }
  return ImportBox{ox, ox + l[0], oy, oy + l[4], static_cast<bool>(pbc[0])};
}

/// Whether a file holds extended XYZ (its first line is a count) rather than CSV.
bool is_xyz(const TextFile& file) {
  for (const std::string_view line : detail::split_lines(file.text)) {
    const auto words = split_words(line);
    if (words.empty()) continue;
    return words.size() == 1 && parse_integer(words[0]).has_value();
  }
  return false;
}

void read_frames(const TextFile& file, const ImportOptions& options,
                 std::vector<detail::RawFrame>& out) {
  const auto lines = detail::split_lines(file.text);
  std::size_t k = 0;
  while (k < lines.size()) {
    if (split_words(lines[k]).empty()) {
      ++k;
      continue;
    }
    const std::string where = fmt::format("{}:{}", file.name, k + 1);
    const auto n = parse_integer(split_words(lines[k])[0]);
    if (!n || *n < 0 || split_words(lines[k]).size() != 1)
      usage_error("{}: expected the number of grains, found '{}'", where, lines[k]);
    if (k + 1 + static_cast<std::size_t>(*n) >= lines.size())
      usage_error("{}: the file ends inside a frame of {} grains", where, *n);
    std::map<std::string, std::string> kv = parse_comment(lines[k + 1]);
    const auto props = parse_properties(
        kv.count("properties") ? kv.at("properties") : "species:S:1:pos:R:3", where);
    const auto column = [&](std::initializer_list<std::string_view> names,
                            std::size_t min_count) -> std::optional<Column> {
      for (const std::string_view name : names) {
        const auto it = props.find(std::string(name));
        if (it != props.end() && it->second.count >= min_count) return it->second;
      }
      return std::nullopt;
    };
    const auto pos = column({"pos", "positions"}, 2);
    if (!pos) usage_error("{}: Properties has no pos column", where);
    const auto radius = column({"radius", "radii"}, 1);
    if (!radius && !options.radius)
      usage_error("{}: no radius property: give the radius of every grain (--radius)", where);
    const auto id = column({"id"}, 1);
    const auto velo = column({"velo", "velocities", "velocity"}, 2);
    const auto force = column({"force", "forces"}, 2);
    const auto omega = column({"omega"}, 1);
    std::size_t n_cols = 0;
    for (const auto& [name, c] : props) n_cols = std::max(n_cols, c.first + c.count);

    detail::RawFrame frame;
    frame.grains_name = file.name;
    frame.timestep = static_cast<std::int64_t>(out.size());
    frame.has_velocity = velo.has_value();
    frame.has_force = force.has_value();
    frame.has_omega = omega.has_value();
    std::vector<double> z;
    for (std::int64_t g = 0; g < *n; ++g) {
      const std::size_t line_no = k + 2 + static_cast<std::size_t>(g);
      const auto f = split_words(lines[line_no]);
      if (f.size() != n_cols)
        usage_error("{}:{}: {} fields, Properties names {}", file.name, line_no + 1, f.size(),
                    n_cols);
      const auto num = [&](std::size_t c) {
        const auto v = parse_number(f[c]);
        if (!v) usage_error("{}:{}: '{}' is not a finite number", file.name, line_no + 1, f[c]);
        return *v;
      };
      detail::RawGrain grain;
      if (id) {
        const auto v = parse_integer(f[id->first]);
        if (!v || *v < 0)
          usage_error("{}:{}: id '{}' is not an integer >= 0", file.name, line_no + 1,
                      f[id->first]);
        grain.id = *v;
      } else {
        grain.id = g;
      }
      grain.x = num(pos->first);
      grain.y = num(pos->first + 1);
      if (pos->count > 2) z.push_back(num(pos->first + 2));
      grain.r = radius ? num(radius->first) : *options.radius;
      if (velo) {
        grain.vx = num(velo->first);
        grain.vy = num(velo->first + 1);
      }
      if (force) {
        grain.fx = num(force->first);
        grain.fy = num(force->first + 1);
      }
      if (omega) grain.omega = num(omega->first);
      frame.grains.push_back(grain);
    }
    detail::require_flat(z, file.name, frame.timestep);
    const std::optional<ImportBox> box = frame_box(kv, where);
    frame.box = box ? *box : options.box ? *options.box : detail::bounding_box(frame.grains);
    if (const auto t = kv.find("time"); t != kv.end()) frame.time = parse_number(t->second);
    for (const char* key : {"properties", "lattice", "pbc", "origin", "time"}) kv.erase(key);
    frame.info = std::move(kv);
    out.push_back(std::move(frame));
    k += 2 + static_cast<std::size_t>(*n);
  }
}

}  // namespace

std::vector<ImportedFrame> read_extxyz(std::span<const TextFile> files,
                                       const ImportOptions& options) {
  std::vector<detail::RawFrame> frames;
  std::vector<const TextFile*> contacts;
  for (const TextFile& file : files) {
    if (is_xyz(file)) {
      read_frames(file, options, frames);
    } else {
      contacts.push_back(&file);
    }
  }
  if (frames.empty()) usage_error("no extended XYZ file among the inputs");
  if (contacts.size() != frames.size())
    usage_error(
        "{} extended XYZ frames but {} contacts CSV files: give one contacts file "
        "(i,j,fn[,ft,cx,cy]) per frame, in the order of the frames",
        frames.size(), contacts.size());
  std::vector<ImportedFrame> out;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    std::istringstream in(contacts[f]->text);
    frames[f].pairs_name = contacts[f]->name;
    for (const CsvContact& c : read_contacts_csv(in, contacts[f]->name))
      frames[f].pairs.push_back({c.i, c.j, false, c.fn, c.ft, c.point, c.line});
    out.push_back(detail::build_frame(std::move(frames[f]), false));
  }
  return out;
}

std::vector<ImportedFrame> read_csv_pairs(std::span<const TextFile> files,
                                          const ImportOptions& options) {
  if (files.empty() || files.size() % 2 != 0)
    usage_error("--format csv reads pairs of files (disks, contacts); {} given", files.size());
  std::vector<ImportedFrame> out;
  for (std::size_t k = 0; k < files.size(); k += 2) {
    const TextFile& disks = files[k];
    const TextFile& contacts = files[k + 1];
    std::istringstream din(disks.text), cin(contacts.text);
    std::optional<Vec2> periodic;
    if (options.box && options.box->periodic)
      periodic = Vec2(options.box->x1 - options.box->x0, options.box->y1 - options.box->y0);
    const CsvPacking csv =
        read_packing_csv(din, disks.name, cin, contacts.name, periodic, options.radius);
    detail::RawFrame frame;
    frame.grains_name = disks.name;
    frame.pairs_name = contacts.name;
    frame.timestep = static_cast<std::int64_t>(out.size());
    const Packing& p = csv.packing;
    for (int g = 0; g < p.size(); ++g)
      frame.grains.push_back({csv.ids[static_cast<std::size_t>(g)], p.x[g], p.y[g], p.r[g]});
    for (const PackingContact& c : p.contacts) {
      if (c.j < 0 && !c.point)
        usage_error("{}: wall contact (j = {}) of disk {} has no contact point (columns cx, cy)",
                    contacts.name, c.j, csv.ids[static_cast<std::size_t>(c.i)]);
      const std::int64_t j = c.j < 0 ? c.j : csv.ids[static_cast<std::size_t>(c.j)];
      frame.pairs.push_back(
          {csv.ids[static_cast<std::size_t>(c.i)], j, false, c.fn, c.ft, c.point, 0});
    }
    frame.box = options.box ? *options.box : detail::bounding_box(frame.grains);
    ImportedFrame f = detail::build_frame(std::move(frame), false);
    f.merged_duplicates += csv.merged_duplicates;
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace gn::network
