// Work items run on several threads; their results reach the calling thread strictly in index
// order, in batches (netan analyze: snapshots analysed in parallel, written in id order).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>
#include <vector>

#include "gn/core/error.hpp"

namespace gn::app {

/// When ordered_parallel hands a batch over.
struct OrderedBatching {
  std::size_t max_batch = 256;               ///< results per delivery, at most
  std::chrono::milliseconds max_delay{500};  ///< a started batch waits at most this long
  std::chrono::milliseconds poll{50};        ///< how often the delay is checked
};

/// Runs work(k, worker) for every k in [0, n) on `workers` threads (worker in [0, workers), to
/// pick a per-thread resource such as a database connection), each thread taking the next
/// index as it becomes free, and calls deliver(first, batch) on the calling thread with
/// consecutive results in index order: batch[0] is the result of index `first`, and the
/// `first` of a delivery is the end of the one before. A batch is handed over when it has
/// max_batch results, when it is max_delay old and the next result is not ready, or at the end.
///
/// Errors: when work(k) throws, every result before k is delivered and then its exception is
/// rethrown here; the threads stop taking new indices and later results are dropped. An
/// exception thrown by deliver propagates the same way. The threads are joined before this
/// returns or throws. Returns the number of results delivered (n unless it throws).
///
/// So the output (and, on an error, how much of it was delivered) does not depend on the
/// number of threads or on how long each item takes.
template <typename Work, typename Deliver>
std::size_t ordered_parallel(std::size_t n, int workers, Work&& work, Deliver&& deliver,
                             const OrderedBatching& batching = {}) {
  using Result = std::decay_t<std::invoke_result_t<Work&, std::size_t, int>>;
  GN_ASSERT(workers >= 1 && batching.max_batch >= 1);
  struct Slot {
    bool done = false;
    std::optional<Result> value;
    std::exception_ptr error;
  };
  std::vector<Slot> slots(n);
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};

  const auto run = [&](int worker) {
    for (std::size_t k = next++; k < n && !stop; k = next++) {
      Slot slot;
      try {
        slot.value.emplace(work(k, worker));
      } catch (...) {
        slot.error = std::current_exception();
      }
      slot.done = true;
      {
        const std::lock_guard lock(mutex);
        slots[k] = std::move(slot);
      }
      ready.notify_all();
    }
  };
  std::vector<std::jthread> threads;
  struct StopOnExit {  // destroyed before `threads`: workers stop, then are joined
    std::atomic<bool>& flag;
    ~StopOnExit() { flag = true; }
  } stop_on_exit{stop};
  for (int w = 0; w < workers; ++w) threads.emplace_back(run, w);

  using Clock = std::chrono::steady_clock;
  std::size_t delivered = 0;
  auto last_delivery = Clock::now();
  std::vector<Result> batch;
  while (delivered < n) {
    std::exception_ptr failed;
    {
      std::unique_lock lock(mutex);
      for (;;) {
        std::size_t k = delivered + batch.size();
        while (k < n && slots[k].done && !slots[k].error && batch.size() < batching.max_batch) {
          batch.push_back(std::move(*slots[k].value));
          slots[k].value.reset();
          ++k;
        }
        if (k < n && slots[k].done && slots[k].error) failed = slots[k].error;
        const bool due = Clock::now() - last_delivery >= batching.max_delay;
        if (k == n || failed || batch.size() >= batching.max_batch || (due && !batch.empty()))
          break;
        ready.wait_for(lock, batching.poll);
      }
    }
    if (!batch.empty()) {
      deliver(delivered, batch);
      delivered += batch.size();
      batch.clear();
      last_delivery = Clock::now();
    }
    if (failed) std::rethrow_exception(failed);
  }
  return delivered;
}

}  // namespace gn::app
