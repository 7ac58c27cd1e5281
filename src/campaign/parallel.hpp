#pragma once
// Internal: the campaign's worker threads. An exception must never leave a std::thread (that is
// std::terminate: a CVODE failure in the threshold sweep with --jobs 2 aborted the app), and
// the calling thread's own share must not leave joinable threads behind.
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

}  // namespace ehsa::campaign::detail
