#pragma once
// Counts heap allocations and frees made by this process while armed. Link
// ehsa_test_alloc_counter into a test executable. Without AddressSanitizer it replaces the
// global operator new/delete family and wraps malloc, calloc, realloc, posix_memalign,
// aligned_alloc, memalign and free (forwarding to glibc's __libc_* entry points). Under
// AddressSanitizer the runtime owns malloc (our definitions would bypass its allocator), so
// the counting goes through its allocator hooks (__sanitizer_install_malloc_and_free_hooks),
// which see every allocation and free of that allocator, operator new included.
// alloc_counter_self_test() proves the counting works in this build: an allocation test should
// assert it, so a build where counting is impossible fails instead of passing silently.
#include <cstddef>

namespace ehsa::test {

struct AllocStats {
  std::size_t allocations = 0;  // new/malloc/calloc/realloc/aligned allocations while armed
  std::size_t bytes = 0;
  std::size_t frees = 0;        // delete/free of non-null pointers while armed
};

void arm_alloc_counter() noexcept;
AllocStats disarm_alloc_counter() noexcept;

// Arms the counter, makes one malloc, calloc, realloc, operator new, free (x2) and operator
// delete through volatile function pointers (so they cannot be optimised away), and returns
// true if every one of them was counted (allocations >= 4, frees >= 3). Leaves the counter
// disarmed.
bool alloc_counter_self_test() noexcept;

// RAII scope: counts allocations between construction and stop().
class AllocScope {
 public:
  AllocScope() noexcept { arm_alloc_counter(); }
  ~AllocScope() { (void)disarm_alloc_counter(); }
  AllocScope(const AllocScope&) = delete;
  AllocScope& operator=(const AllocScope&) = delete;
  AllocStats stop() noexcept { return disarm_alloc_counter(); }
};

}  // namespace ehsa::test
