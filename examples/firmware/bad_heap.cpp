// Purpose-built bad firmware code for the no-heap guard test (tests/cpp/firmware): each
// variant allocates, so linking it must fail on ld/sections.ld's ASSERT. Never built by
// default (EXCLUDE_FROM_ALL).
#include <cstdlib>
#include <vector>

extern "C" void SysTick_Handler() {}

volatile int g_n = 3;
volatile float g_out;

int main() {
#if PARDYN_FW_BAD_HEAP == 1
  // malloc itself.
  float* v = static_cast<float*>(std::malloc(sizeof(float) * static_cast<unsigned>(g_n)));
  v[0] = 1.0f;
  g_out = v[0];
  std::free(v);
#else
  // A std::vector: operator new, hence malloc.
  std::vector<float> v(static_cast<unsigned>(g_n), 1.0f);
  g_out = v[0];
#endif
  return 0;
}
