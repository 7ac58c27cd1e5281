# Global allocation counter: replaces operator new/delete and wraps malloc/calloc/realloc/free
# (glibc __libc_* entry points) so a test can assert that a region made no heap allocation.
add_library(ehsa_test_alloc_counter STATIC alloc_counter.cpp)
target_include_directories(ehsa_test_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
ehsa_target_defaults(ehsa_test_alloc_counter)
