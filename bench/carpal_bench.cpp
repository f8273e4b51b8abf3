// Google Benchmark of every Carpal Wrist kernel in double and float (docs/performance.md, "Carpal Wrist").
#include "benchmark_table.hpp"
#include "carpal_kernels.hpp"

int main(int argc, char** argv) {
  using namespace pardyn_bench_carpal;
  pardyn_bench::register_table<CarpalStates<double>>("carpal", "double", &kernels<double>);
  pardyn_bench::register_table<CarpalStates<float>>("carpal", "float", &kernels<float>);
  return pardyn_bench::run_benchmarks(argc, argv);
}
