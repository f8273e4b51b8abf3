/* Cortex-M startup: the vector table, the reset handler (FPU on, .data copied, .bss
   zeroed, constructors run, then main) and the fault handlers. Symbols come from
   ld/sections.ld. C, not C++: C++ may not call main. */
#include <stdint.h>

extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _estack[];
extern void (*__preinit_array_start[])(void), (*__preinit_array_end[])(void);
extern void (*__init_array_start[])(void), (*__init_array_end[])(void);
int main(void);
void Reset_Handler(void);
void SysTick_Handler(void); /* the application's */

#define REG(address) (*(volatile uint32_t*)(address))
#define CPACR 0xE000ED88u /* Coprocessor Access Control Register (ARMv7-M ARM, B3.2.20) */

/* Semihosting SYS_EXIT (0x18) with ADP_Stopped_ApplicationExit (QEMU exits 0) or
   ADP_Stopped_RunTimeErrorUnknown (QEMU exits 1). */
static void __attribute__((noreturn)) semihosting_exit(int success) {
  register uint32_t r0 __asm__("r0") = 0x18u;
  register uint32_t r1 __asm__("r1") = success ? 0x20026u : 0x20023u;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  for (;;) {
  }
}

static void __attribute__((noreturn)) fault(const char* what) {
  register uint32_t r0 __asm__("r0") = 0x04u; /* SYS_WRITE0 */
  register const char* r1 __asm__("r1") = what;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  semihosting_exit(0);
}

static void nmi_handler(void) { fault("fault: NMI\n"); }
static void hard_fault_handler(void) { fault("fault: HardFault\n"); }
static void mem_manage_handler(void) { fault("fault: MemManage\n"); }
static void bus_fault_handler(void) { fault("fault: BusFault\n"); }
static void usage_fault_handler(void) { fault("fault: UsageFault\n"); }
static void unexpected_handler(void) { fault("fault: unexpected exception\n"); }

/* The first 16 entries of the ARMv7-M vector table: initial SP, then exceptions 1..15. */
typedef union {
  uint32_t* stack;
  void (*handler)(void);
} vector_t;
__attribute__((section(".isr_vector"), used)) const vector_t pardyn_fw_vectors[16] = {
    {.stack = _estack},
    {.handler = Reset_Handler},
    {.handler = nmi_handler},
    {.handler = hard_fault_handler},
    {.handler = mem_manage_handler},
    {.handler = bus_fault_handler},
    {.handler = usage_fault_handler},
    {0}, {0}, {0}, {0},
    {.handler = unexpected_handler}, /* SVCall */
    {.handler = unexpected_handler}, /* DebugMonitor */
    {0},
    {.handler = unexpected_handler}, /* PendSV */
    {.handler = SysTick_Handler},
};

void Reset_Handler(void) {
  /* The FPU first: full access to CP10 and CP11, and DSB; ISB so that the write takes
     effect before any floating-point instruction (Cortex-M4 Generic User Guide, 4.6.6). */
  REG(CPACR) |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  for (uint32_t *src = _sidata, *dst = _sdata; dst < _edata;) *dst++ = *src++;
  for (uint32_t* dst = _sbss; dst < _ebss;) *dst++ = 0u;
  for (void (**f)(void) = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (*f)();
  semihosting_exit(main() == 0);
}
