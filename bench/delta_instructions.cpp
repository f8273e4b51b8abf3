// Runs one Delta kernel N times over the benchmark's state ring; scripts/instructions.sh
// runs it under callgrind for two N and divides the difference of the instruction totals.
// Usage: delta_instructions <kernel> <double|float> <iterations>   (no args: list kernels)
#include <cstdlib>
#include <cstring>

#include "delta_kernels.hpp"

template <class S>
int run(const char* name, long iterations) {
  const pardyn_bench::DeltaStates<S> states;
  int n = 0;
  const auto* list = pardyn_bench::kernels<S>(n);
  for (int i = 0; i < n; ++i) {
    if (std::strcmp(list[i].name, name) != 0) continue;
    volatile S sink = S(0);
    for (long it = 0; it < iterations; ++it) sink = sink + list[i].run(states, static_cast<int>(it & 255));
    return 0;
  }
  return 2;
}

int main(int argc, char** argv) {
  if (argc < 4) {
    int n = 0;
    const auto* list = pardyn_bench::kernels<double>(n);
    for (int i = 0; i < n; ++i) std::printf("%s\n", list[i].name);
    return 0;
  }
  const long iterations = std::atol(argv[3]);
  return std::strcmp(argv[2], "float") == 0 ? run<float>(argv[1], iterations) : run<double>(argv[1], iterations);
}
