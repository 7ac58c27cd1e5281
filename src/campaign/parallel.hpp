#pragma once
// Internal: the campaign's worker threads. An exception must never leave a std::thread (that is
// std::terminate: a CVODE failure in the threshold sweep with --jobs 2 aborted the app), and
// the calling thread's own share must not leave joinable threads behind.
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace ehsa::campaign::detail {

// Runs work(j) for j = 0 .. jobs-1, j = 0 on the calling thread and the others on their own;
// after every one has finished, rethrows the exception of the lowest-numbered worker that threw
// (so which error is reported does not depend on timing).
template <class Work>
void run_parallel(int jobs, Work work) {
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(jobs > 0 ? jobs : 1));
  const auto guarded = [&](int j) {
    try {
      work(j);
    } catch (...) {
      errors[static_cast<std::size_t>(j)] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(guarded, j);
  guarded(0);
  for (auto& t : threads) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

// Runs item(order[k]) for every k on `jobs` workers that each take the next k when they are
// free (a shared queue, so a worker dealt only short items does not sit idle while another
// works through the long ones: put the longest first). Each item must write its own result; no
// result depends on which worker ran it. After all have finished, rethrows the exception of the
// lowest-numbered item that threw (not the first in time).
template <class Item>
void run_queue(int jobs, const std::vector<int>& order, Item item) {
  std::vector<std::exception_ptr> errors(order.size());
  std::atomic<std::size_t> next{0};
  run_parallel(jobs, [&](int) {
    for (std::size_t k = next.fetch_add(1); k < order.size(); k = next.fetch_add(1)) {
      try {
        item(order[k]);
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  });
  std::exception_ptr first;
  int first_item = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (errors[k] && (!first || order[k] < first_item)) {
      first = errors[k];
      first_item = order[k];
    }
  }
  if (first) std::rethrow_exception(first);
}

}  // namespace ehsa::campaign::detail
