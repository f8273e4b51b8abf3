// Purpose-built bad firmware code for the no-heap guard test (tests/cpp/firmware): each
// variant allocates, so linking it must fail on ld/sections.ld's ASSERT. Never built by
// default (EXCLUDE_FROM_ALL). The allocation escapes into a volatile global, so that the
// compiler cannot elide it.
#include <cstdlib>
#include <vector>

extern "C" void SysTick_Handler() {}

volatile int g_n = 3;
float* volatile g_escape;

int main() {
#if PARDYN_FW_BAD_HEAP == 1
  // malloc itself.
  float* v = static_cast<float*>(std::malloc(sizeof(float) * static_cast<unsigned>(g_n)));
  g_escape = v;
  std::free(g_escape);
#else
  // A std::vector: operator new, hence malloc.
  static std::vector<float>* keep;
  keep = new std::vector<float>(static_cast<unsigned>(g_n), 1.0f);
  g_escape = keep->data();
#endif
  return 0;
}
