// The benchmark bed: the paper's 512-grain random deposit, settled once per process.
#pragma once

#include <cstdint>

#include "gn/dem/deposit.hpp"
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

}  // namespace gn::bench
