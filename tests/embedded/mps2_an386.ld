/* QEMU's mps2-an386 (Arm MPS2 with the AN386 FPGA image, a Cortex-M4 with FPU): 4 MiB of ZBT
   SSRAM1 at 0x00000000, where the vector table must be (it plays the part of the flash: code
   and constants), and 4 MiB of ZBT SSRAM2/3 at 0x20000000 (the RAM). The program uses far less:
   scripts/embedded prints each part's text/data/bss, which is what a real part must hold. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* The stack: the top of the RAM, down to __stack_limit. startup.cpp paints it to measure the
   deepest use of each part. */
__stack_top = ORIGIN(RAM) + LENGTH(RAM);
__stack_size = 256K;
__stack_limit = __stack_top - __stack_size;

ENTRY(reset_handler)

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > FLASH
  .text : {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH
  /* Static initialisers: the program fails if there are any (the core must have none). */
  .init_array : {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH
  .data : {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);
  .bss (NOLOAD) : {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM
  /* newlib's sbrk would start here; nothing may call it (no allocation). */
  end = .;
  ASSERT(__bss_end <= __stack_limit, "static data overlaps the stack")
}
