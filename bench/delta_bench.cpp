// Google Benchmark of every Delta kernel in double and float (docs/performance.md).
#include "benchmark_table.hpp"
#include "delta_kernels.hpp"

int main(int argc, char** argv) {
  using namespace pardyn_bench;
  register_table<DeltaStates<double>>("delta", "double", &kernels<double>);
  register_table<DeltaStates<float>>("delta", "float", &kernels<float>);
  return run_benchmarks(argc, argv);
}
