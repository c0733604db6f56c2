// Disk-band intersection areas against closed forms and numerical integration; slab packing
// fractions of lattices whose value is known exactly.
#include "gn/dem/packing_fraction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "gn/core/rng.hpp"

namespace gn::dem {
namespace {

constexpr double kPi = std::numbers::pi;
// Closed forms evaluated with a few libm calls: rounding only, 1e-13 relative of O(1) areas.
constexpr double kExact = 1e-13;

TEST(DiskAreaInBand, ClosedForms) {
  const double r = 0.7, yc = 2.0, a = kPi * r * r;
  // Whole disk, whether the band is just wider or much wider.
  EXPECT_NEAR(disk_area_in_band(yc, r, yc - r, yc + r), a, kExact);
  EXPECT_NEAR(disk_area_in_band(yc, r, -100.0, 100.0), a, kExact);
  // Half disks.
  EXPECT_NEAR(disk_area_in_band(yc, r, yc, yc + 5.0), 0.5 * a, kExact);
  EXPECT_NEAR(disk_area_in_band(yc, r, yc - 5.0, yc), 0.5 * a, kExact);
  // Segment above a chord at height r/2 over the centre: the chord subtends 2 pi / 3, so the
  // segment is r^2 (pi/3 - sqrt(3)/4).
  const double seg = r * r * (kPi / 3.0 - std::sqrt(3.0) / 4.0);
  EXPECT_NEAR(disk_area_in_band(yc, r, yc + 0.5 * r, yc + 3.0), seg, kExact);
  EXPECT_NEAR(disk_area_in_band(yc, r, yc - 3.0, yc - 0.5 * r), seg, kExact);
  // Band cutting the disk twice, |y - yc| < r/2: the disk minus two such segments,
  // r^2 (pi/3 + sqrt(3)/2).
  EXPECT_NEAR(disk_area_in_band(yc, r, yc - 0.5 * r, yc + 0.5 * r),
              r * r * (kPi / 3.0 + std::sqrt(3.0) / 2.0), kExact);
  // Asymmetric cut: from the centre to r/2 above it = half disk minus the segment.
  EXPECT_NEAR(disk_area_in_band(yc, r, yc, yc + 0.5 * r), 0.5 * a - seg, kExact);
  // Disjoint bands, touching bands, empty and inverted bands.
  EXPECT_EQ(disk_area_in_band(yc, r, yc + r, yc + 2.0), 0.0);
  EXPECT_EQ(disk_area_in_band(yc, r, yc + 1.0, yc + 2.0), 0.0);
  EXPECT_EQ(disk_area_in_band(yc, r, yc - 3.0, yc - 1.0), 0.0);
  EXPECT_EQ(disk_area_in_band(yc, r, yc, yc), 0.0);
  EXPECT_EQ(disk_area_in_band(yc, r, yc + 0.2, yc - 0.2), 0.0);
}

// The chord length 2 sqrt(r^2 - (y - yc)^2) integrated over [lo, hi] by the midpoint rule with
// the substitution y = yc + r sin(u) (so the integrand 2 r^2 cos^2 u is smooth and the
// square-root end points cause no loss of order). 2000 panels: error ~ (h^2 / 24) * 8 r^2 ~ 1e-7
// r^2 at worst, so 1e-6 is a safe tolerance for r <= 1.
double numeric_area(double yc, double r, double lo, double hi) {
  const double ulo = std::asin(std::clamp((lo - yc) / r, -1.0, 1.0));
  const double uhi = std::asin(std::clamp((hi - yc) / r, -1.0, 1.0));
  if (uhi <= ulo) return 0.0;
  const int n = 2000;
  const double h = (uhi - ulo) / n;
  double s = 0.0;
  for (int k = 0; k < n; ++k) {
    const double c = std::cos(ulo + (k + 0.5) * h);
    s += 2.0 * r * r * c * c;
  }
  return s * h;
}

TEST(DiskAreaInBand, MatchesNumericalIntegrationOnRandomBands) {
  Rng rng(2024);
  for (int k = 0; k < 500; ++k) {
    const double r = rng.uniform(0.2, 1.0), yc = rng.uniform(-3.0, 3.0);
    double lo = rng.uniform(-4.0, 4.0), hi = rng.uniform(-4.0, 4.0);
    if (hi < lo) std::swap(lo, hi);
    EXPECT_NEAR(disk_area_in_band(yc, r, lo, hi), numeric_area(yc, r, lo, hi), 1e-6)
        << "yc " << yc << " r " << r << " [" << lo << ", " << hi << "]";
  }
}

TEST(DiskAreaInBand, MatchesMonteCarloOnAFewCuts) {
  // A third, cruder check that shares nothing with the formulas: uniform points in the
  // bounding square. With n = 4e5 points the standard error of a fraction f of the square
  // (4 r^2) is 4 r^2 sqrt(f (1 - f) / n) <= 4 r^2 * 7.9e-4; we allow 5 standard errors.
  Rng rng(7);
  const double r = 0.5, yc = 0.0;
  const double cuts[][2] = {{-0.1, 0.3}, {0.2, 1.0}, {-1.0, -0.45}};
  for (const auto& cut : cuts) {
    const int n = 400000;
    int inside = 0;
    for (int k = 0; k < n; ++k) {
      const double x = rng.uniform(-r, r), y = rng.uniform(-r, r);
      inside += (x * x + y * y < r * r && y >= cut[0] && y < cut[1]) ? 1 : 0;
    }
    const double f = static_cast<double>(inside) / n;
    const double se = 4.0 * r * r * std::sqrt(f * (1.0 - f) / n);
    EXPECT_NEAR(disk_area_in_band(yc, r, cut[0], cut[1]), 4.0 * r * r * f, 5.0 * se + 1e-12);
  }
}

// Unit disks (d = 1) in rows: `cols` per row, at y_k = y0 + k * pitch; row k is shifted by
// `shift` when k is odd.
Particles lattice(int rows, int cols, double y0, double pitch, double shift) {
  Particles p;
  for (int k = 0; k < rows; ++k)
    for (int c = 0; c < cols; ++c)
      p.add(0.5 + c + (k % 2 == 1 ? shift : 0.0), y0 + k * pitch, 0.5, kUnitDensity);
  return p;
}

// Why these lattices give exact values: the disk area per unit height at height y, summed over
// a row of `cols` disks, depends only on y (not on the shift), and the rows repeat with period
// `pitch`. So over any band whose height is a whole number L of pitches and that keeps r away
// from the first and last rows, every row contributes, in total, exactly L rows' worth of area:
// area = L * cols * pi r^2 whatever the band's offset.
TEST(SlabPackingFraction, SquareLatticeOfTouchingDisksIsPiOverFour) {
  // 8 rows, 6 columns of touching disks in a box of width 6, floor at 0: column height H = 8,
  // centre of mass at 4, slab [2, 6] of height 4 = 4 pitches, rows at 0.5 .. 7.5 (the slab
  // keeps r = 0.5 from both ends: 2 - 0.5 >= 0.5 and 6 + 0.5 <= 7.5).
  const Particles p = lattice(8, 6, 0.5, 1.0, 0.0);
  const SlabFraction s = slab_packing_fraction(p, 6.0, 0.0);
  EXPECT_NEAR(s.column_height, 8.0, kExact);
  EXPECT_NEAR(s.slab_lo, 2.0, kExact);
  EXPECT_NEAR(s.slab_hi, 6.0, kExact);
  EXPECT_NEAR(s.phi, kPi / 4.0, kExact);
  // The offset does not matter: any band of 3 pitches inside gives pi/4 too.
  EXPECT_NEAR(packing_fraction_in_band(p, 6.0, 1.37, 4.37), kPi / 4.0, kExact);
  // ... and a band that is not a whole number of pitches does not: [2, 2.25] holds only the
  // bottom cap (depth r/2) of each disk of the row at 2.5, r^2 (pi/3 - sqrt(3)/4) each, so
  // phi = 6 * 0.25 (pi/3 - sqrt3/4) / (6 * 0.25) = pi/3 - sqrt(3)/4 = 0.614 (not 0.785).
  EXPECT_NEAR(packing_fraction_in_band(p, 6.0, 2.0, 2.25), kPi / 3.0 - std::sqrt(3.0) / 4.0,
              kExact);
}

TEST(SlabPackingFraction, TriangularLatticeIsPiOverTwoRootThree) {
  // Close-packed rows: pitch sqrt(3)/2, odd rows shifted by 1/2 (their last disk sticks half
  // through the right wall; slab_packing_fraction counts it whole, as documented, so every row
  // has 6 disks' area). Floor at 1 - sqrt(3)/2 makes H = 8 pitches, so the slab is 4 pitches:
  // rows at 0.5 + k sqrt(3)/2, k = 0..7; slab [cm - H/4, cm + H/4] = [1.80, 5.26], inside
  // [0.5 + r, 6.56 - r]. Then phi = (6 pi/4) / (6 sqrt(3)/2) = pi / (2 sqrt 3).
  const double pitch = std::sqrt(3.0) / 2.0;
  const Particles p = lattice(8, 6, 0.5, pitch, 0.5);
  const double floor_y = 1.0 - pitch;
  const SlabFraction s = slab_packing_fraction(p, 6.0, floor_y);
  EXPECT_NEAR(s.column_height, 8.0 * pitch, kExact);
  const double cm = 0.5 + 3.5 * pitch;
  EXPECT_NEAR(s.slab_lo, cm - 2.0 * pitch, kExact);
  EXPECT_NEAR(s.slab_hi, cm + 2.0 * pitch, kExact);
  EXPECT_NEAR(s.phi, kPi / (2.0 * std::sqrt(3.0)), kExact);
}

TEST(SlabPackingFraction, UsesMassWeightedCentreAndTopOfHighestGrain) {
  // Two disks of different sizes: the centre of mass weights by m = density pi r^2, and H is
  // measured to the top of the highest grain (not its centre). Expected values by hand.
  Particles p;
  p.add(1.0, 0.5, 0.5, kUnitDensity);  // m = 1
  p.add(3.0, 3.0, 1.0, kUnitDensity);  // m = 4
  const SlabFraction s = slab_packing_fraction(p, 5.0, 0.0);
  const double cm = (1.0 * 0.5 + 4.0 * 3.0) / 5.0;  // 2.5
  EXPECT_NEAR(s.column_height, 4.0, kExact);
  EXPECT_NEAR(s.slab_lo, cm - 1.0, kExact);
  EXPECT_NEAR(s.slab_hi, cm + 1.0, kExact);
  // Slab [1.5, 3.5]: the small disk (top at 1.0) is outside; the big one (r = 1, centre 3)
  // reaches below 1.5 entirely (its bottom is at 2), so it loses only the cap above 3.5, at
  // r/2 over its centre: area pi - (pi/3 - sqrt(3)/4).
  const double big = kPi - (kPi / 3.0 - std::sqrt(3.0) / 4.0);
  EXPECT_NEAR(s.phi, big / (5.0 * 2.0), kExact);
}

}  // namespace
}  // namespace gn::dem
