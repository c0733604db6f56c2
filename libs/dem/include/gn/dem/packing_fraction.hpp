// Packing fraction in a horizontal slab, with exact disk-slab intersection areas.
#pragma once

#include "gn/dem/particles.hpp"

namespace gn::dem {

/// Area of the disk of centre height yc and radius r that lies between y = lo and y = hi
/// (circular segments, exact).
double disk_area_in_band(double yc, double r, double lo, double hi);

/// Packing fraction of the paper: in a slab of height H/2 centred at the centre of mass,
/// where H is the column height (top of the highest grain minus the floor), the disk area
/// inside the slab divided by width * H/2. Disk parts that overlap a side wall are counted
/// (overlaps are ~1e-4 d).
struct SlabFraction {
  double phi;
  double column_height;
  double slab_lo, slab_hi;
};
SlabFraction slab_packing_fraction(const Particles& p, double width, double floor_y);

/// Disk area between lo and hi divided by width * (hi - lo).
double packing_fraction_in_band(const Particles& p, double width, double lo, double hi);

}  // namespace gn::dem
