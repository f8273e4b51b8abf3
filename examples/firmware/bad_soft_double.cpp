// Purpose-built bad code for the single-precision build's soft-double check: one double
// operation on a Cortex-M4F (no double FPU) becomes a libgcc call (__aeabi_dmul), which
// the post-link check must reject. Never built by default (EXCLUDE_FROM_ALL).
extern "C" void SysTick_Handler() {}

volatile double g_in = 3.0;
volatile double g_out;

int main() {
  g_out = g_in * g_in;
  return 0;
}
