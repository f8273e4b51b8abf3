// Google Benchmark of every Carpal Wrist kernel in double and float (docs/performance.md).
#include <benchmark/benchmark.h>

#include <string>

#include "carpal_kernels.hpp"

namespace {

template <class S>
void register_all(const char* scalar) {
  static const pardyn_bench_carpal::CarpalStates<S> states;
  int n = 0;
  const auto* list = pardyn_bench_carpal::kernels<S>(n);
  for (int i = 0; i < n; ++i) {
    const auto kernel = list[i];
    benchmark::RegisterBenchmark((std::string("carpal/") + kernel.name + "/" + scalar).c_str(), [kernel](benchmark::State& st) {
      int k = 0;
      for (auto _ : st) {
        benchmark::DoNotOptimize(kernel.run(states, k));
        k = (k + 1) & (pardyn_bench_carpal::CarpalStates<S>::kCount - 1);
      }
    });
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all<double>("double");
  register_all<float>("float");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
