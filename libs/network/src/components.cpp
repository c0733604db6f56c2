// Connected components by breadth-first search over the CSR adjacency.
#include "gn/network/components.hpp"

#include <algorithm>

namespace gn::network {

void Components::run() {
  const int n = graph_.n_nodes();
  label_.assign(static_cast<std::size_t>(n), -1);
  sizes_.clear();
  order_.clear();
  order_.reserve(static_cast<std::size_t>(n));
  const auto off = graph_.offsets();
  const auto nb = graph_.neighbours();
  for (int s = 0; s < n; ++s) {
    if (label_[s] >= 0) continue;
    const int c = static_cast<int>(sizes_.size());
    const std::size_t head = order_.size();
    label_[s] = c;
    order_.push_back(s);
    for (std::size_t q = head; q < order_.size(); ++q) {
      const int v = order_[q];
      for (int h = off[v]; h < off[v + 1]; ++h) {
        const int w = nb[h];
        if (label_[w] < 0) {
          label_[w] = c;
          order_.push_back(w);
        }
      }
    }
    sizes_.push_back(static_cast<int>(order_.size() - head));
  }
  giant_size_ = sizes_.empty() ? 0 : *std::max_element(sizes_.begin(), sizes_.end());
}

int Components::n_components_of_size_at_least(int min_size) const {
  return static_cast<int>(
      std::count_if(sizes_.begin(), sizes_.end(), [&](int s) { return s >= min_size; }));
}

}  // namespace gn::network
