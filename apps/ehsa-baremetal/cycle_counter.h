/* Instruction counting on the Cortex-M7 image under qemu-system-arm -icount shift=0.
   With -icount shift=0 qemu advances its virtual clock by exactly 1 ns per guest instruction,
   and the SysTick timer (processor clock source) counts that virtual clock at the board's
   CPU clock, so one SysTick tick stands for a fixed number of instructions. The image measures
   that ratio once, on a loop of a known instruction count (ehsa_cycles_calibrate), and reports
   every engine call's cost in instructions. On real silicon the same SysTick reads give
   processor cycles (calibrate then returns about the loop's cycles per tick, 1 at 1 IPC).
   SysTick is a 24-bit down-counter: a call must take less than 2^24 ticks (671 M instructions
   at qemu's 25 MHz CPU clock), which the caller checks against the per-call figures. */
#ifndef EHSA_BAREMETAL_CYCLE_COUNTER_H
#define EHSA_BAREMETAL_CYCLE_COUNTER_H
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define EHSA_SYST_CSR (*(volatile uint32_t*)0xE000E010u)
#define EHSA_SYST_RVR (*(volatile uint32_t*)0xE000E014u)
#define EHSA_SYST_CVR (*(volatile uint32_t*)0xE000E018u)

static inline void ehsa_cycles_start(void) {
  EHSA_SYST_RVR = 0x00FFFFFFu;
  EHSA_SYST_CVR = 0u;
  EHSA_SYST_CSR = 0x5u; /* enable, processor clock, no interrupt */
}

static inline uint32_t ehsa_cycles_now(void) { return EHSA_SYST_CVR; }

/* Ticks from `from` to `to` of the down-counter (modulo 2^24). */
static inline uint32_t ehsa_cycles_elapsed(uint32_t from, uint32_t to) { return (from - to) & 0x00FFFFFFu; }

/* Ticks of a loop of exactly 2 * n instructions (subs + bne per turn). */
static inline uint32_t ehsa_cycles_loop(uint32_t n) {
  const uint32_t t0 = ehsa_cycles_now();
  __asm volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n) : : "cc");
  return ehsa_cycles_elapsed(t0, ehsa_cycles_now());
}

#ifdef __cplusplus
}
#endif
#endif
