// Canonical frames from raw rows, and the small parsing helpers of the import readers.
#include "import_frame.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>

#include "gn/core/error.hpp"

namespace gn::network::detail {

std::optional<double> parse_number(std::string_view text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r')) ++k;
    const std::size_t begin = k;
    while (k < line.size() && line[k] != ' ' && line[k] != '\t' && line[k] != '\r') ++k;
    if (k > begin) out.push_back(line.substr(begin, k - begin));
  }
  return out;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    out.push_back(line);
    begin = end + 1;
  }
  return out;
}

ImportBox bounding_box(const std::vector<RawGrain>& grains) {
  if (grains.empty()) return {};
  ImportBox b{grains[0].x - grains[0].r, grains[0].x + grains[0].r, grains[0].y - grains[0].r,
              grains[0].y + grains[0].r, false};
  for (const RawGrain& g : grains) {
    b.x0 = std::min(b.x0, g.x - g.r);
    b.x1 = std::max(b.x1, g.x + g.r);
    b.y0 = std::min(b.y0, g.y - g.r);
    b.y1 = std::max(b.y1, g.y + g.r);
  }
  return b;
}

void require_flat(const std::vector<double>& z, std::string_view name, std::int64_t frame) {
  if (z.empty()) return;
  const auto [lo, hi] = std::minmax_element(z.begin(), z.end());
  if (*lo != *hi)
    usage_error("{}: frame {} is 3D (z ranges from {} to {}): netan import reads 2D packings only",
                name, frame, *lo, *hi);
}

ImportedFrame build_frame(RawFrame&& raw, bool drop_non_touching) {
  ImportedFrame out;
  out.timestep = raw.timestep;
  out.time = raw.time;
  out.info = std::move(raw.info);
  out.box = raw.box;
  std::sort(raw.grains.begin(), raw.grains.end(),
            [](const RawGrain& a, const RawGrain& b) { return a.id < b.id; });
  Packing& p = out.packing;
  for (std::size_t k = 0; k < raw.grains.size(); ++k) {
    const RawGrain& g = raw.grains[k];
    if (k > 0 && g.id == raw.grains[k - 1].id)
      usage_error("{}: timestep {}: grain id {} is listed twice", raw.grains_name, raw.timestep,
                  g.id);
    if (!(g.r > 0.0))
      usage_error("{}: timestep {}: radius {} of grain {} must be > 0", raw.grains_name,
                  raw.timestep, g.r, g.id);
    out.ids.push_back(g.id);
    p.x.push_back(g.x);
    p.y.push_back(g.y);
    p.r.push_back(g.r);
    if (raw.has_velocity) {
      out.motion.vx.push_back(g.vx);
      out.motion.vy.push_back(g.vy);
    }
    if (raw.has_force) {
      out.motion.fx.push_back(g.fx);
      out.motion.fy.push_back(g.fy);
    }
    if (raw.has_omega) out.motion.omega.push_back(g.omega);
  }
  if (raw.box.periodic) p.periodic_box = Vec2(raw.box.x1 - raw.box.x0, raw.box.y1 - raw.box.y0);

  const auto index_of = [&](std::int64_t id, const RawPair& row) {
    const auto it = std::lower_bound(out.ids.begin(), out.ids.end(), id);
    if (it == out.ids.end() || *it != id)
      usage_error("{}:{}: pair refers to grain id {}, which timestep {} of the grains lacks",
                  raw.pairs_name, row.line, id, raw.timestep);
    return static_cast<int>(it - out.ids.begin());
  };
  for (const RawPair& row : raw.pairs) {
    const int a = index_of(row.a, row);
    PackingContact c;
    if (row.b < 0) {
      GN_ASSERT(!row.vector);
      if (!row.point)
        usage_error("{}:{}: wall contact of grain {} has no contact point (columns cx, cy)",
                    raw.pairs_name, row.line, row.a);
      c = {a, static_cast<int>(row.b), row.f1, row.f2, row.point};
      p.contacts.push_back(c);
      continue;
    }
    const int b = index_of(row.b, row);
    if (a == b) usage_error("{}:{}: self-contact of grain {}", raw.pairs_name, row.line, row.a);
    const int lo = std::min(a, b), hi = std::max(a, b);
    const Vec2 d = centre_separation(p, lo, hi);  // from lo to hi
    const double dist = d.norm();
    if (drop_non_touching && !(p.r[lo] + p.r[hi] - dist > 0.0)) {
      ++out.dropped_pairs;
      continue;
    }
    c.i = lo;
    c.j = hi;
    if (row.vector) {
      // The row gives the force on its first grain; grain lo feels it, or its opposite.
      const Vec2 f = (lo == a ? 1.0 : -1.0) * Vec2(row.f1, row.f2);
      const Vec2 n = -d / dist;
      c.fn = f.dot(n);
      c.ft = f.dot(Vec2(-n.y(), n.x()));
      if (c.fn < 0.0) {
        c.fn = 0.0;
        ++out.clipped_fn;
      }
    } else {
      // F_n and F_t are the same seen from either grain (n and t both flip).
      c.fn = row.f1;
      c.ft = row.f2;
    }
    c.point =
        row.point ? *row.point : Vec2(Vec2(p.x[lo], p.y[lo]) + pair_contact_offset(p, lo, hi));
    p.contacts.push_back(c);
  }
  out.merged_duplicates = canonicalize_contacts(p);
  validate(p);
  return out;
}

}  // namespace gn::network::detail
