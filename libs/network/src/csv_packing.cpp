// CSV reader for disks and contacts, with errors that name the file and line.
#include "gn/network/csv_packing.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <unordered_map>

#include "gn/core/error.hpp"

namespace gn::network {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

void split_fields(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = line.find(',', begin);
    out.push_back(
        trim(line.substr(begin, end == std::string_view::npos ? line.npos : end - begin)));
    if (end == std::string_view::npos) return;
    begin = end + 1;
  }
}

// Line-oriented CSV with a header; columns are looked up by name.
class CsvTable {
 public:
  CsvTable(std::istream& in, std::string_view name) : in_(in), name_(name) {
    if (!next_row()) usage_error("{}: empty file, expected a header line", name_);
    header_.assign(fields_.begin(), fields_.end());
  }

  // Index of a column, or -1 if absent and optional; throws if absent and required.
  int column(std::string_view col, bool required) const {
    for (std::size_t k = 0; k < header_.size(); ++k) {
      if (header_[k] == col) return static_cast<int>(k);
    }
    if (required) usage_error("{}:1: missing column {} in header", name_, gn::quoted(col));
    return -1;
  }

  bool next_row() {
    while (std::getline(in_, line_)) {
      ++line_no_;
      if (trim(line_).empty()) continue;
      split_fields(line_, fields_);
      // Exactly the header's fields: a stray column or a decimal comma ("1,5") would otherwise
      // shift every later value into the wrong column unnoticed.
      if (!header_.empty() && fields_.size() != header_.size())
        usage_error(
            "{}:{}: {} fields, but the header has {} (a stray or missing column, or a "
            "decimal comma?)",
            name_, line_no_, fields_.size(), header_.size());
      return true;
    }
    if (in_.bad()) usage_error("{}: read error after line {}", name_, line_no_);
    return false;
  }

  std::string_view field(int col) const {
    if (col >= static_cast<int>(fields_.size())) {
      usage_error("{}:{}: {} fields, expected at least {}", name_, line_no_, fields_.size(),
                  col + 1);
    }
    return fields_[col];
  }

  double number(int col, std::string_view what) const {
    const std::string_view f = field(col);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || ptr != f.data() + f.size() || !std::isfinite(v)) {
      usage_error("{}:{}: {} {} is not a finite number", name_, line_no_, what, gn::quoted(f));
    }
    return v;
  }

  std::int64_t integer(int col, std::string_view what) const {
    const std::string_view f = field(col);
    std::int64_t v = 0;
    const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || ptr != f.data() + f.size()) {
      usage_error("{}:{}: {} {} is not an integer", name_, line_no_, what, gn::quoted(f));
    }
    return v;
  }

  int line() const { return line_no_; }

  template <typename... Args>
  [[noreturn]] void fail(fmt::format_string<Args...> f, Args&&... args) const {
    usage_error("{}:{}: {}", name_, line_no_, fmt::format(f, std::forward<Args>(args)...));
  }

 private:
  std::istream& in_;
  std::string_view name_;
  std::string line_;
  std::vector<std::string_view> fields_;
  std::vector<std::string> header_;
  int line_no_ = 0;
};

}  // namespace

std::vector<CsvContact> read_contacts_csv(std::istream& contacts, std::string_view name) {
  CsvTable ct(contacts, name);
  const int c_i = ct.column("i", true);
  const int c_j = ct.column("j", true);
  const int c_fn = ct.column("fn", true);
  const int c_ft = ct.column("ft", false);
  const int c_cx = ct.column("cx", false);
  const int c_cy = ct.column("cy", false);
  if ((c_cx < 0) != (c_cy < 0)) usage_error("{}:1: header has only one of cx, cy", name);
  std::vector<CsvContact> out;
  while (ct.next_row()) {
    CsvContact c;
    c.i = ct.integer(c_i, "i");
    c.j = ct.integer(c_j, "j");
    c.fn = ct.number(c_fn, "fn");
    c.ft = c_ft >= 0 ? ct.number(c_ft, "ft") : 0.0;
    if (c_cx >= 0) c.point = Vec2(ct.number(c_cx, "cx"), ct.number(c_cy, "cy"));
    if (c.fn < 0.0) ct.fail("normal force fn = {} is negative", c.fn);
    c.line = ct.line();
    out.push_back(c);
  }
  return out;
}

CsvPacking read_packing_csv(std::istream& disks, std::string_view disks_name,
                            std::istream& contacts, std::string_view contacts_name,
                            std::optional<Vec2> periodic_box,
                            std::optional<double> default_radius) {
  CsvPacking out;
  Packing& p = out.packing;
  p.periodic_box = periodic_box;
  std::unordered_map<std::int64_t, int> index_of;

  CsvTable dt(disks, disks_name);
  const int c_id = dt.column("id", true);
  const int c_x = dt.column("x", true);
  const int c_y = dt.column("y", true);
  const int c_r = dt.column("r", !default_radius);
  while (dt.next_row()) {
    const std::int64_t id = dt.integer(c_id, "id");
    if (id < 0) dt.fail("disk id {} is negative (negative ids mean walls in contacts)", id);
    const double x = dt.number(c_x, "x");
    const double y = dt.number(c_y, "y");
    const double r = c_r >= 0 ? dt.number(c_r, "r") : *default_radius;
    if (!(r > 0.0)) dt.fail("radius {} of disk {} must be > 0", r, id);
    if (!index_of.try_emplace(id, p.size()).second) dt.fail("duplicate disk id {}", id);
    out.ids.push_back(id);
    p.x.push_back(x);
    p.y.push_back(y);
    p.r.push_back(r);
  }

  for (const CsvContact& row : read_contacts_csv(contacts, contacts_name)) {
    const auto fail = [&](std::string_view what, std::int64_t id) {
      usage_error("{}:{}: {} {}", contacts_name, row.line, what, id);
    };
    PackingContact c;
    c.fn = row.fn;
    c.ft = row.ft;
    c.point = row.point;
    const auto ii = index_of.find(row.i);
    if (ii == index_of.end()) fail("contact refers to unknown disk id i =", row.i);
    c.i = ii->second;
    if (row.j < 0) {
      // Keep the wall id: one grain may touch two walls (a corner), which are not duplicates.
      if (row.j < std::numeric_limits<int>::min()) fail("wall id out of range: j =", row.j);
      c.j = static_cast<int>(row.j);
      ++out.wall_contacts;
    } else {
      const auto jj = index_of.find(row.j);
      if (jj == index_of.end()) fail("contact refers to unknown disk id j =", row.j);
      if (row.i == row.j) fail("self-contact of disk", row.i);
      c.j = jj->second;
    }
    p.contacts.push_back(c);
  }
  out.merged_duplicates = canonicalize_contacts(p);
  validate(p);
  return out;
}

CsvPacking read_packing_csv_files(const std::filesystem::path& disks,
                                  const std::filesystem::path& contacts,
                                  std::optional<Vec2> periodic_box) {
  std::ifstream d(disks);
  if (!d) usage_error("{}: cannot open disks file", disks.string());
  std::ifstream c(contacts);
  if (!c) usage_error("{}: cannot open contacts file", contacts.string());
  return read_packing_csv(d, disks.string(), c, contacts.string(), periodic_box);
}

}  // namespace gn::network
