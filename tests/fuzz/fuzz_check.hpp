#pragma once
// A failed property of a fuzz target: say which one (libFuzzer then prints the stack and saves
// the input as a crash artifact).
#include <cstdio>
#include <cstdlib>

#define EHSA_FUZZ_CHECK(cond)                                                          \
  do {                                                                                 \
    if (!(cond)) {                                                                     \
      std::fprintf(stderr, "fuzz property failed: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
      std::abort();                                                                    \
    }                                                                                  \
  } while (0)
