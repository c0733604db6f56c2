// Spring carry-over across neighbour-list rebuilds, lookup and contact counts of tracked pairs.
#include "gn/dem/pair_list.hpp"

#include <algorithm>

#include "gn/core/error.hpp"

namespace gn::dem {

void PairList::push_back(std::uint32_t a, std::uint32_t b, double spring, double normal,
                         double tangential, bool touch) {
  i.push_back(a);
  j.push_back(b);
  xi.push_back(spring);
  fn.push_back(normal);
  ft.push_back(tangential);
  touching.push_back(static_cast<std::uint8_t>(touch));
}

PairList carry_springs(const PairList& old, const std::vector<IndexPair>& fresh) {
  PairList next;
  next.i.reserve(fresh.size());
  next.j.reserve(fresh.size());
  next.xi.reserve(fresh.size());
  next.fn.reserve(fresh.size());
  next.ft.reserve(fresh.size());
  next.touching.reserve(fresh.size());
  // Both lists are sorted by (i, j): carry the spring of every pair that survives.
  std::size_t k = 0;
  const std::size_t n_old = old.size();
  for (const auto& [i, j] : fresh) {
    while (k < n_old && (old.i[k] < i || (old.i[k] == i && old.j[k] < j))) {
      GN_ASSERT(!old.touching[k]);
      ++k;
    }
    if (k < n_old && old.i[k] == i && old.j[k] == j) {
      next.push_back(i, j, old.xi[k], old.fn[k], old.ft[k], old.touching[k] != 0);
      ++k;
    } else {
      next.push_back(i, j, 0.0, 0.0, 0.0, false);
    }
  }
  for (; k < n_old; ++k) GN_ASSERT(!old.touching[k]);
  return next;
}

std::optional<std::size_t> find_pair(const PairList& pairs, std::uint32_t i, std::uint32_t j) {
  // Binary search on i, then on j within i's run.
  const auto first = std::lower_bound(pairs.i.begin(), pairs.i.end(), i);
  const auto last = std::upper_bound(first, pairs.i.end(), i);
  const auto lo = pairs.j.begin() + (first - pairs.i.begin());
  const auto hi = pairs.j.begin() + (last - pairs.i.begin());
  const auto it = std::lower_bound(lo, hi, j);
  if (it == hi || *it != j) return std::nullopt;
  return static_cast<std::size_t>(it - pairs.j.begin());
}

void add_contact_counts(const PairList& pairs, std::vector<int>& count) {
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs.touching[k]) continue;
    ++count[pairs.i[k]];
    ++count[pairs.j[k]];
  }
}

}  // namespace gn::dem
