/* Minimal Cortex-M7 start-up: vector table, reset handler (FPU on, .data copied, .bss zeroed,
   static constructors run), fault handlers that report through semihosting. No C library
   start-up code (-nostartfiles): nothing here can pull in malloc, stdio or atexit. */
#include <stdint.h>

#include "semihosting.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss;
/* The linker script's top of stack, declared as a function so it can sit in the table of
   function pointers without an object-to-function pointer conversion (ISO C forbids it). */
extern void _estack(void);
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);
int main(void);

void ehsa_reset_handler(void);
void ehsa_fault_handler(void);

/* Full-precision FPU access (CP10/CP11) before any floating-point instruction executes. This
   function itself is integer-only, so the compiler emits no VFP instruction before it. */
#define EHSA_SCB_CPACR (*(volatile uint32_t*)0xE000ED88u)

void ehsa_reset_handler(void) {
  EHSA_SCB_CPACR |= (0xFu << 20);
  __asm volatile("dsb\n isb" ::: "memory");
  uint32_t* src = &_sidata;
  for (uint32_t* dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0u;
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (*f)();
  const int rc = main();
  ehsa_semihost_exit(rc == 0);
}

void ehsa_fault_handler(void) {
  ehsa_semihost_write0("ehsa-baremetal: fault\n");
  ehsa_semihost_exit(0);
}

/* Initial stack pointer, reset, then NMI, HardFault, MemManage, BusFault, UsageFault. */
__attribute__((section(".isr_vector"), used)) static void (*const kVectors[16])(void) = {
    _estack, ehsa_reset_handler, ehsa_fault_handler, ehsa_fault_handler,
    ehsa_fault_handler,        ehsa_fault_handler, ehsa_fault_handler, 0, 0, 0, 0,
    ehsa_fault_handler,        ehsa_fault_handler, 0, ehsa_fault_handler, ehsa_fault_handler};
