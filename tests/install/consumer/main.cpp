// A downstream avionics prototype: links the installed ehsa::core and uses it.
#include <cstdio>

#include "ehsa/core/rng.hpp"
#include "ehsa/core/static_vector.hpp"

int main() {
  ehsa::core::Rng rng(1);
  ehsa::core::StaticVector<double, 4> v;
  if (!ehsa::core::ok(v.push_back(rng.uniform()))) return 1;
  std::printf("consumer: ok (%zu value)\n", v.size());
  return 0;
}
