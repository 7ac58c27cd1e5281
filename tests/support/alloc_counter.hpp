#pragma once
// Counts heap allocations made by this process while armed. Link ehsa_test_alloc_counter into
// a test executable; it replaces the global operator new family and malloc/calloc/realloc.
#include <cstddef>

namespace ehsa::test {

struct AllocStats {
  std::size_t allocations = 0;  // calls to new/malloc/calloc/realloc while armed
  std::size_t bytes = 0;
};

void arm_alloc_counter() noexcept;
AllocStats disarm_alloc_counter() noexcept;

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
