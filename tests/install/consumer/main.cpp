// A downstream avionics prototype: links the installed ehsa::core and uses it.
#include <cstdio>

#include "ehsa/core/rng.hpp"

int main() {
  ehsa::core::Rng rng(1);
  const double u = rng.uniform();
  if (!(u >= 0.0 && u < 1.0)) return 1;
  std::printf("consumer: ok (%g)\n", u);
  return 0;
}
