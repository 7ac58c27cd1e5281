#include "alloc_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EHSA_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define EHSA_TEST_ASAN 1
#endif

namespace {
std::atomic<bool> g_armed{false};
std::atomic<std::size_t> g_count{0};
std::atomic<std::size_t> g_bytes{0};
std::atomic<std::size_t> g_frees{0};

void note(std::size_t n) noexcept {
  if (g_armed.load(std::memory_order_relaxed)) {
    g_count.fetch_add(1, std::memory_order_relaxed);
    g_bytes.fetch_add(n, std::memory_order_relaxed);
  }
}
void note_free(const volatile void* p) noexcept {
  if (p != nullptr && g_armed.load(std::memory_order_relaxed))
    g_frees.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(EHSA_TEST_ASAN)
// The sanitizer allocator calls these for every allocation and free it serves (malloc family
// and operator new/delete alike); public interface of sanitizer/allocator_interface.h.
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void*, std::size_t),
    void (*free_hook)(const volatile void*));

namespace {
void asan_malloc_hook(const volatile void*, std::size_t n) { note(n); }
void asan_free_hook(const volatile void* p) { note_free(p); }
bool install_hooks() noexcept {
  static const bool ok =
      __sanitizer_install_malloc_and_free_hooks(&asan_malloc_hook, &asan_free_hook) != 0;
  return ok;
}
// Allocation counted by the hooks: operator new must not count it again.
constexpr bool kNewCounts = false;
void* raw_malloc(std::size_t n) noexcept { return std::malloc(n); }
void* raw_aligned(std::size_t align, std::size_t n) noexcept {
  void* p = nullptr;
  return posix_memalign(&p, align, n) == 0 ? p : nullptr;
}
void raw_free(void* p) noexcept { std::free(p); }
}  // namespace

#else
// glibc's real allocator entry points, used by our wrappers below.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
bool install_hooks() noexcept { return true; }
constexpr bool kNewCounts = true;
void* raw_malloc(std::size_t n) noexcept { return __libc_malloc(n); }
void* raw_aligned(std::size_t align, std::size_t n) noexcept { return __libc_memalign(align, n); }
void raw_free(void* p) noexcept { __libc_free(p); }
bool valid_alignment(std::size_t a) noexcept {
  return a >= sizeof(void*) && (a & (a - 1)) == 0;
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  note(n);
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  note(k * n);
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  note(n);
  return __libc_realloc(p, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n) {
  if (!valid_alignment(align)) return EINVAL;
  note(n);
  void* p = __libc_memalign(align, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void* aligned_alloc(std::size_t align, std::size_t n) {
  note(n);
  return __libc_memalign(align, n);
}
void* memalign(std::size_t align, std::size_t n) {
  note(n);
  return __libc_memalign(align, n);
}
void free(void* p) {
  note_free(p);
  __libc_free(p);
}
}
#endif

namespace ehsa::test {
void arm_alloc_counter() noexcept {
  (void)install_hooks();
  g_count = 0;
  g_bytes = 0;
  g_frees = 0;
  g_armed = true;
}
AllocStats disarm_alloc_counter() noexcept {
  g_armed = false;
  return AllocStats{g_count.load(), g_bytes.load(), g_frees.load()};
}

bool alloc_counter_self_test() noexcept {
  if (!install_hooks()) return false;
  void* (*volatile do_malloc)(std::size_t) = &std::malloc;
  void* (*volatile do_calloc)(std::size_t, std::size_t) = &std::calloc;
  void* (*volatile do_realloc)(void*, std::size_t) = &std::realloc;
  void (*volatile do_free)(void*) = &std::free;
  void* (*volatile do_new)(std::size_t) = &::operator new;
  void (*volatile do_delete)(void*) noexcept = &::operator delete;
  arm_alloc_counter();
  void* a = do_malloc(24);
  void* b = do_calloc(3, 8);
  void* c = a != nullptr ? do_realloc(a, 4096) : nullptr;
  if (c != nullptr) a = c;
  do_free(a);
  do_free(b);
  void* d = nullptr;
  {
    // operator new may throw; with the memory this process has, it does not.
    d = do_new(32);
  }
  do_delete(d);
  const AllocStats s = disarm_alloc_counter();
  return a != nullptr && b != nullptr && c != nullptr && s.allocations >= 4 && s.frees >= 3;
}
}  // namespace ehsa::test

namespace {
// Allocate without passing through a counting malloc again (one count per new).
void* counted_new(std::size_t n) {
  if (kNewCounts) note(n);
  void* p = raw_malloc(n == 0 ? 1 : n);
  if (!p) throw std::bad_alloc();
  return p;
}
void* counted_new_aligned(std::size_t n, std::size_t align) {
  if (kNewCounts) note(n);
  void* p = raw_aligned(align < sizeof(void*) ? sizeof(void*) : align, n == 0 ? 1 : n);
  if (!p) throw std::bad_alloc();
  return p;
}
void counted_delete(void* p) noexcept {
  if (kNewCounts) note_free(p);
  raw_free(p);
}
}  // namespace

void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (kNewCounts) note(n);
  return raw_malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  if (kNewCounts) note(n);
  return raw_malloc(n == 0 ? 1 : n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return counted_new_aligned(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return counted_new_aligned(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { counted_delete(p); }
void operator delete[](void* p) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete(void* p, std::align_val_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { counted_delete(p); }
