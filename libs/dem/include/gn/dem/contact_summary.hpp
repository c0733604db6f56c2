// What the protocols and the tools read off a contact list: its contact set (has the packing
// rearranged?) and the mean contact number Z = 2E/N.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "gn/dem/world.hpp"

namespace gn::dem {

/// The touching pairs (i, j) of a contact list (walls as their Wall codes), sorted: two lists
/// hold the same contacts exactly when their sets are equal, whatever order each was listed in
/// (a live World and a stored snapshot list them differently).
using ContactSet = std::vector<std::pair<std::int32_t, std::int32_t>>;
ContactSet contact_set(const std::vector<ContactRecord>& contacts);

/// Z = 2E/N: the mean number of grain-grain contacts per grain, E the contacts with j >= 0
/// (walls excluded), over all n grains (rattlers included); 0 for n = 0. The <k> of the whole
/// packing's contact network (netan's mean_degree is the same over a region).
double mean_contact_number(const std::vector<ContactRecord>& contacts, std::size_t n);

}  // namespace gn::dem
