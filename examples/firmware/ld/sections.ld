/* Sections of the pardyn firmware, shared by every target; the target's script defines
   the FLASH and RAM regions and STACK_SIZE, then includes this file. */
ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector ORIGIN(FLASH) : { KEEP(*(.isr_vector)) } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  /* No exceptions are used, but libgcc's helpers still carry unwind index entries. */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .preinit_array : ALIGN(4)
  {
    __preinit_array_start = .;
    KEEP(*(.preinit_array*))
    __preinit_array_end = .;
  } > FLASH
  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array*))
    __init_array_end = .;
  } > FLASH

  .data : ALIGN(4)
  {
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH
  _sidata = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

  /* The only stack: main's and every handler's (MSP). No heap section exists. */
  .stack (NOLOAD) : ALIGN(8)
  {
    _sstack = .;
    . = . + STACK_SIZE;
    . = ALIGN(8);
    _estack = .;
  } > RAM
}

/* No-heap guard: the link fails if anything pulls in the allocator. newlib's malloc
   family ends in _malloc_r and the _sbrk system call; operator new (_Znwj, _Znaj) calls
   malloc. tests/cpp/firmware checks that purpose-built bad code trips this (and links
   once the guard is switched off with --defsym=PARDYN_ALLOW_HEAP=1). */
ASSERT(DEFINED(PARDYN_ALLOW_HEAP) || (!DEFINED(malloc) && !DEFINED(_malloc_r) && !DEFINED(calloc) && !DEFINED(_calloc_r) &&
       !DEFINED(realloc) && !DEFINED(_realloc_r) && !DEFINED(_sbrk) && !DEFINED(_sbrk_r) &&
       !DEFINED(_Znwj) && !DEFINED(_Znaj)),
       "pardyn no-heap guard: the firmware links malloc, _malloc_r, _sbrk or operator new")
