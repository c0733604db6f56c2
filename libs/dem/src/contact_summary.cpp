// Contact set and mean contact number of a contact list.
#include "gn/dem/contact_summary.hpp"

#include <algorithm>

namespace gn::dem {

ContactSet contact_set(const std::vector<ContactRecord>& contacts) {
  ContactSet set;
  set.reserve(contacts.size());
  for (const ContactRecord& c : contacts) set.emplace_back(c.i, c.j);
  std::sort(set.begin(), set.end());
  return set;
}

double mean_contact_number(const std::vector<ContactRecord>& contacts, std::size_t n) {
  if (n == 0) return 0.0;
  std::size_t edges = 0;
  for (const ContactRecord& c : contacts) edges += c.j >= 0 ? 1 : 0;
  return 2.0 * static_cast<double>(edges) / static_cast<double>(n);
}

}  // namespace gn::dem
