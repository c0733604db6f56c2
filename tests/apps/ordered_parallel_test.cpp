// gn::app::ordered_parallel: results in index order whatever order the work finishes in, batches
// contiguous and bounded, an exception from a work item or from the delivery propagates after
// every earlier result was delivered.
#include "gn/app/ordered_parallel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "gn/core/rng.hpp"

namespace gn::app {
namespace {

using std::chrono::microseconds;

/// What the calling thread saw: every delivered value in delivery order, and each batch's
/// first index and size.
struct Seen {
  std::vector<std::size_t> values;
  std::vector<std::size_t> firsts, sizes;
  bool on_caller = true;
};

/// Work k sleeps delay[k] microseconds and returns 3 k + 1.
template <typename Delays>
std::size_t run(std::size_t n, int workers, const Delays& delay, Seen& seen,
                const OrderedBatching& batching = {}) {
  const auto caller = std::this_thread::get_id();
  return ordered_parallel(
      n, workers,
      [&](std::size_t k, int worker) {
        EXPECT_GE(worker, 0);
        EXPECT_LT(worker, workers);
        std::this_thread::sleep_for(microseconds(delay(k)));
        return 3 * k + 1;
      },
      [&](std::size_t first, std::vector<std::size_t>& batch) {
        seen.on_caller = seen.on_caller && std::this_thread::get_id() == caller;
        seen.firsts.push_back(first);
        seen.sizes.push_back(batch.size());
        seen.values.insert(seen.values.end(), batch.begin(), batch.end());
      },
      batching);
}

std::vector<std::size_t> expected_values(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = 3 * k + 1;
  return v;
}

void expect_contiguous(const Seen& seen, std::size_t max_batch) {
  std::size_t next = 0;
  for (std::size_t b = 0; b < seen.firsts.size(); ++b) {
    EXPECT_EQ(seen.firsts[b], next) << "batch " << b;
    EXPECT_GE(seen.sizes[b], 1u);
    EXPECT_LE(seen.sizes[b], max_batch);
    next += seen.sizes[b];
  }
  EXPECT_EQ(next, seen.values.size());
}

TEST(OrderedParallel, DeliversInIndexOrderWhateverTheCompletionOrder) {
  // Completion times shuffled (a random permutation of 0..n-1 times 20 us, seeded), and
  // reversed (later items finish first), on 1, 3 and 4 threads.
  const std::size_t n = 120;
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  Rng rng(7);
  for (std::size_t k = n - 1; k > 0; --k)
    std::swap(
        perm[k],
        perm[std::min(k, static_cast<std::size_t>(rng.uniform() * static_cast<double>(k + 1)))]);
  ASSERT_FALSE(std::is_sorted(perm.begin(), perm.end()));
  for (const int workers : {1, 3, 4}) {
    for (const bool reversed : {false, true}) {
      Seen seen;
      const OrderedBatching small{7, std::chrono::milliseconds(1), std::chrono::milliseconds(1)};
      const std::size_t done = run(
          n, workers, [&](std::size_t k) { return 20 * (reversed ? n - k : perm[k]); }, seen,
          small);
      EXPECT_EQ(done, n);
      EXPECT_EQ(seen.values, expected_values(n)) << workers << " workers";
      EXPECT_TRUE(seen.on_caller);
      expect_contiguous(seen, 7);
    }
  }
}

TEST(OrderedParallel, NothingToDoDeliversNothing) {
  Seen seen;
  EXPECT_EQ(run(
                0, 2, [](std::size_t) { return 0; }, seen),
            0u);
  EXPECT_TRUE(seen.firsts.empty());
}

TEST(OrderedParallel, AWorkErrorPropagatesAfterEveryEarlierResult) {
  // Item 37 throws after the later items have finished (it sleeps longest): exactly 0..36 are
  // delivered, then its exception reaches the caller; nothing after it is delivered.
  const std::size_t n = 80, bad = 37;
  for (const int workers : {1, 4}) {
    std::vector<std::size_t> values;
    try {
      ordered_parallel(
          n, workers,
          [&](std::size_t k, int) {
            if (k == bad) {
              std::this_thread::sleep_for(std::chrono::milliseconds(20));
              throw std::runtime_error("item " + std::to_string(k));
            }
            return k;
          },
          [&](std::size_t, std::vector<std::size_t>& batch) {
            values.insert(values.end(), batch.begin(), batch.end());
          });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "item 37");
    }
    std::vector<std::size_t> before(bad);
    std::iota(before.begin(), before.end(), std::size_t{0});
    EXPECT_EQ(values, before) << workers << " workers";
  }
}

TEST(OrderedParallel, ADeliveryErrorPropagatesAndStopsTheWork) {
  std::size_t deliveries = 0;
  const OrderedBatching one{1, std::chrono::milliseconds(0), std::chrono::milliseconds(1)};
  EXPECT_THROW(ordered_parallel(
                   1000, 3, [](std::size_t k, int) { return k; },
                   [&](std::size_t first, std::vector<std::size_t>&) {
                     ++deliveries;
                     if (first == 5) throw std::logic_error("full disk");
                   },
                   one),
               std::logic_error);
  EXPECT_EQ(deliveries, 6u);  // batches of one: indices 0..5, the sixth throws
}

}  // namespace
}  // namespace gn::app
