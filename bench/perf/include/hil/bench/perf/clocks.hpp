#pragma once
// The two clocks a figure is measured on: wall (steady) and this thread's CPU time. On a loaded
// machine the second shows what the code costs, the first what a user waits.
namespace hil::bench::perf {

struct Stopwatch {
  Stopwatch();
  [[nodiscard]] double wall_s() const;
  [[nodiscard]] double cpu_s() const;

 private:
  double wall_start_s_;
  double cpu_start_s_;
};

}  // namespace hil::bench::perf
