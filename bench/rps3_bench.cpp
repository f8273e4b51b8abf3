// Google Benchmark of every 3-RPS kernel in double and float (docs/performance.md, "3-RPS").
#include "benchmark_table.hpp"
#include "rps3_kernels.hpp"

int main(int argc, char** argv) {
  using namespace pardyn_bench_rps3;
  pardyn_bench::register_table<RPS3States<double>>("rps3", "double", &kernels<double>);
  pardyn_bench::register_table<RPS3States<float>>("rps3", "float", &kernels<float>);
  return pardyn_bench::run_benchmarks(argc, argv);
}
