#pragma once
// Two-lane arithmetic for the particle loops (issue 15). GCC's vector extension: on x86-64
// the operations are SSE2 instructions, on aarch64 NEON ones, on the Cortex-M7 (no double
// SIMD) the compiler lowers every lane to the FPU's scalar instruction. Each lane is an
// ordinary IEEE-754 double operation (+, -, *, /, sqrt; -ffp-contract=off keeps them unfused),
// so a lane's result has the same bits on all three targets and as the same expression on
// plain doubles (tests/prognosis/test_det_math.cpp compares). Explicit lanes, so that the
// vector code does not hinge on the auto-vectoriser's cost model and flags (at -O2 GCC 12
// vectorises no loop of unknown length; the bit-casts and selects it often gives up on).
//
// The helpers are templates over D = double or V2d (and U = std::uint64_t or V2u), so one
// source gives both the scalar reference and the two-lane path.
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#elif defined(__ARM_NEON) && defined(__aarch64__)
#include <arm_neon.h>
#endif

namespace ehsa::prognosis::lanes {

typedef double V2d __attribute__((vector_size(16)));
typedef std::uint64_t V2u __attribute__((vector_size(16)));
typedef std::int64_t V2i __attribute__((vector_size(16)));

// Bits of a double and back.
inline std::uint64_t bits_of(double x) noexcept { return __builtin_bit_cast(std::uint64_t, x); }
inline V2u bits_of(V2d x) noexcept { return __builtin_bit_cast(V2u, x); }
inline double from_bits(std::uint64_t u) noexcept { return __builtin_bit_cast(double, u); }
inline V2d from_bits(V2u u) noexcept { return __builtin_bit_cast(V2d, u); }

// m ? a : b, for a scalar bool or a lane mask from a vector comparison.
inline double select(bool m, double a, double b) noexcept { return m ? a : b; }
inline V2d select(V2i m, V2d a, V2d b) noexcept { return m ? a : b; }
inline std::uint64_t select_u(bool m, std::uint64_t a, std::uint64_t b) noexcept {
  return m ? a : b;
}
inline V2u select_u(V2i m, V2u a, V2u b) noexcept { return m ? a : b; }

// Correctly rounded square root (IEEE-754), lane by lane.
inline double sqrt_lanes(double x) noexcept { return __builtin_sqrt(x); }
inline V2d sqrt_lanes(V2d x) noexcept {
#if defined(__SSE2__)
  return __builtin_bit_cast(V2d, _mm_sqrt_pd(__builtin_bit_cast(__m128d, x)));
#elif defined(__ARM_NEON) && defined(__aarch64__)
  return __builtin_bit_cast(V2d, vsqrtq_f64(__builtin_bit_cast(float64x2_t, x)));
#else
  V2d r;
  r[0] = __builtin_sqrt(x[0]);
  r[1] = __builtin_sqrt(x[1]);
  return r;
#endif
}

// Integer 0 <= k < 2^52 to double, exactly, without an int -> double conversion instruction
// (SSE2 has none for 64-bit lanes): 2^52 + k has k in its mantissa.
inline double small_uint_to_double(std::uint64_t k) noexcept {
  return from_bits(k | 0x4330000000000000ULL) - 0x1.0p52;
}
inline V2d small_uint_to_double(V2u k) noexcept {
  return from_bits(k | 0x4330000000000000ULL) - 0x1.0p52;
}

inline V2d load(const double* p) noexcept {
  V2d v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, V2d v) noexcept { std::memcpy(p, &v, sizeof v); }
inline V2d broadcast(double x) noexcept { return V2d{x, x}; }

}  // namespace ehsa::prognosis::lanes
