// The benchmarks' starting states, each made once per process: the paper's 512-grain random
// deposit, settled, and the 1024-grain periodic packing compressed near jamming.
#pragma once

#include <cstdint>

#include "gn/dem/deposit.hpp"
#include "gn/dem/periodic_world.hpp"
#include "gn/dem/tap_protocol.hpp"
#include "gn/dem/world.hpp"

namespace gn::bench {

/// Seed of the benchmark deposit (fixed, so every run times the same tap).
inline constexpr std::uint64_t kBedSeed = 1;

/// Deposit parameters of the bed: DepositParams defaults (n 512, width 13.39), seed kBedSeed.
[[nodiscard]] dem::DepositParams bed_deposit_params();

/// The bed after random_column + relax with default WorldConfig and EquilibriumParams,
/// computed on first use (a few seconds) and kept for the life of the process.
/// `relax` reports how the settling went.
[[nodiscard]] const dem::World& settled_bed(dem::RelaxResult* relax = nullptr);

/// A bed of n grains in a box widened in proportion (width 13.39 n / 512, so about the same
/// height as the paper's bed): random_column with seed kBedSeed, then relax as settled_bed.
/// Made on first use for each n and kept; n = 512 is settled_bed() itself.
[[nodiscard]] const dem::World& settled_bed_of(int n);

/// The start of BM_CompressStep1024: 1024 bidisperse grains (BidisperseParams defaults, seed 1)
/// from a random start at phi 0.5, compressed at rate 2e-2 to 0.83, then at 1e-3 to 0.84 so that
/// its contacts are those of a slow compression. Made on first use (a few seconds).
[[nodiscard]] const dem::PeriodicWorld& compressed_packing();

}  // namespace gn::bench
