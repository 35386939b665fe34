#include "hil/bench/perf/clocks.hpp"

#include <time.h>

#include <chrono>

namespace hil::bench::perf {
namespace {

double wall_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double thread_cpu_now_s() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

}  // namespace

Stopwatch::Stopwatch() : wall_start_s_(wall_now_s()), cpu_start_s_(thread_cpu_now_s()) {}

double Stopwatch::wall_s() const { return wall_now_s() - wall_start_s_; }

double Stopwatch::cpu_s() const { return thread_cpu_now_s() - cpu_start_s_; }

}  // namespace hil::bench::perf
