/* Memory map of Arm's MPS2 AN500 (Cortex-M7 FPGA image; qemu -M mps2-an500): 4 MiB ZBT SSRAM1
   at 0 holds code and read-only data (the vector table must be at 0), 4 MiB SSRAM2/3 at
   0x20000000 holds .data, .bss and the stack. On a flash part (e.g. STM32H7: flash at
   0x08000000, AXI SRAM at 0x24000000) only these two ORIGIN/LENGTH lines change. No heap: the
   image has no .heap section and no _sbrk, so a malloc could not even link. */
MEMORY
{
  ROM (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(ehsa_reset_handler)
_stack_size = 0x4000;  /* 16 KiB: the deepest engine call chain uses well under 2 KiB */

SECTIONS
{
  .text :
  {
    KEEP(*(.isr_vector))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > ROM
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > ROM
  _sidata = LOADADDR(.data);
  .data : ALIGN(8)
  {
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(8);
    _edata = .;
  } > RAM AT > ROM
  .bss (NOLOAD) : ALIGN(8)
  {
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    _ebss = .;
  } > RAM
  .stack (NOLOAD) : ALIGN(8)
  {
    . = . + _stack_size;
    _estack = .;
  } > RAM
  /DISCARD/ : { *(.ARM.attributes) }
}
