/* Arm semihosting (bkpt 0xAB): text output and exit through the debugger or qemu
   (-semihosting-config enable=on). The only I/O of the image; no C library stdio. */
#ifndef EHSA_BAREMETAL_SEMIHOSTING_H
#define EHSA_BAREMETAL_SEMIHOSTING_H
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

static inline uint32_t ehsa_semihost_call(uint32_t op, const void* arg) {
  register uint32_t r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

/* SYS_WRITE0: a NUL-terminated string to the host console. */
static inline void ehsa_semihost_write0(const char* s) { (void)ehsa_semihost_call(0x04u, s); }

/* SYS_EXIT: ADP_Stopped_ApplicationExit (qemu exits 0) or RunTimeErrorUnknown (qemu exits 1). */
static inline void ehsa_semihost_exit(int success) {
  (void)ehsa_semihost_call(0x18u, (const void*)(uintptr_t)(success ? 0x20026u : 0x20023u));
  for (;;) {
  }
}

#ifdef __cplusplus
}
#endif
#endif
