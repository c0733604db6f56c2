// Spring carry-over across neighbour-list rebuilds, lookup and contact counts of tracked pairs.
#include "gn/dem/pair_list.hpp"

#include <algorithm>

#include "gn/core/error.hpp"

namespace gn::dem {

std::vector<TrackedPair> carry_springs(const std::vector<TrackedPair>& old,
                                       const std::vector<IndexPair>& fresh) {
  std::vector<TrackedPair> next;
  next.reserve(fresh.size());
  // Both lists are sorted by (i, j): carry the spring of every pair that survives.
  auto it = old.begin();
  for (const auto& [i, j] : fresh) {
    while (it != old.end() && (it->i < i || (it->i == i && it->j < j))) {
      GN_ASSERT(!it->touching);
      ++it;
    }
    if (it != old.end() && it->i == i && it->j == j) {
      next.push_back(*it);
      ++it;
    } else {
      next.push_back(TrackedPair{i, j, 0.0, 0.0, 0.0, false});
    }
  }
  for (; it != old.end(); ++it) GN_ASSERT(!it->touching);
  return next;
}

TrackedPair* find_pair(std::vector<TrackedPair>& pairs, std::uint32_t i, std::uint32_t j) {
  const auto it = std::lower_bound(pairs.begin(), pairs.end(), IndexPair(i, j),
                                   [](const TrackedPair& c, const IndexPair& k) {
                                     return c.i < k.first || (c.i == k.first && c.j < k.second);
                                   });
  if (it == pairs.end() || it->i != i || it->j != j) return nullptr;
  return &*it;
}

void add_contact_counts(const std::vector<TrackedPair>& pairs, std::vector<int>& count) {
  for (const TrackedPair& c : pairs) {
    if (!c.touching) continue;
    ++count[c.i];
    ++count[c.j];
  }
}

}  // namespace gn::dem
