#include "hil/bench/perf/codec_rate.hpp"

#include "hil/bench/perf/clocks.hpp"
#include "hil/bench/perf/codec_workload.hpp"

namespace hil::bench::perf {
namespace {

// Frames between two clock reads: large enough that reading the clock costs nothing measurable.
constexpr std::uint64_t kBatchFrames = 1U << 16U;

template <class RoundTrip>
CodecRate measure(double min_wall_s) {
  RoundTrip codec;
  CodecRate rate;
  const Stopwatch watch;
  do {
    for (std::uint64_t i = 0; i < kBatchFrames; ++i) {
      rate.mismatches += codec.run(codec_sample(rate.frames + i)) ? 0U : 1U;
    }
    rate.frames += kBatchFrames;
    rate.wall_s = watch.wall_s();
  } while (rate.wall_s < min_wall_s);
  rate.cpu_s = watch.cpu_s();
  return rate;
}

}  // namespace

CodecRate measure_codec(CodecKind kind, double min_wall_s) {
  return kind == CodecKind::kSerial ? measure<SerialRoundTrip>(min_wall_s)
                                    : measure<CanRoundTrip>(min_wall_s);
}

}  // namespace hil::bench::perf
