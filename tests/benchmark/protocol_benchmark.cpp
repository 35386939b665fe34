// Encode + decode throughput for the largest message (MotorTelemetry: 7-byte payload, i.e. a
// full 8-byte CAN frame with its rolling counter). Issue 7 needs >= 10 million encode+decode per
// second per core, i.e. <= 100 ns per iteration. The serial and CAN round trips are the ones
// `hilbench perf` times (hil/bench/perf/codec_workload.hpp), so both report the same work.
#include <benchmark/benchmark.h>

#include "hil/bench/perf/codec_workload.hpp"
#include "hil/protocol/protocol.hpp"

namespace {

using namespace hil::protocol;
using hil::bench::perf::codec_sample;

void BM_PayloadEncodeDecode(benchmark::State& state) {
  std::uint64_t i = 0;
  std::uint8_t payload[kMaxPayloadBytes] = {};
  for (auto _ : state) {
    const MotorTelemetry sent = codec_sample(i++);
    benchmark::DoNotOptimize(encode_payload(sent, payload));
    benchmark::ClobberMemory();
    MotorTelemetry received;
    benchmark::DoNotOptimize(decode_payload(std::span<const std::uint8_t>(payload, kPayloadBytes<MotorTelemetry>), received));
    benchmark::DoNotOptimize(received);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PayloadEncodeDecode);

// Runs `round_trip` on a new message per iteration; a message that does not come back equal
// fails the benchmark rather than timing broken work.
template <class RoundTrip>
void run_round_trips(benchmark::State& state, RoundTrip& round_trip) {
  std::uint64_t i = 0;
  for (auto _ : state) {
    const bool same = round_trip.run(codec_sample(i++));
    benchmark::DoNotOptimize(same);
    if (!same) {
      state.SkipWithError("a message did not come back equal");
      break;
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_SerialFrameEncodeDecode(benchmark::State& state) {
  hil::bench::perf::SerialRoundTrip round_trip;
  run_round_trips(state, round_trip);
  state.counters["wire_bytes"] = static_cast<double>(serial_wire_bytes_single(kPayloadBytes<MotorTelemetry>));
}
BENCHMARK(BM_SerialFrameEncodeDecode);

void BM_CanFrameEncodeDecode(benchmark::State& state) {
  hil::bench::perf::CanRoundTrip round_trip;
  run_round_trips(state, round_trip);
}
BENCHMARK(BM_CanFrameEncodeDecode);

void BM_Crc32c(benchmark::State& state) {
  std::uint8_t data[kMaxFrameBytes] = {};
  for (auto _ : state) {
    benchmark::DoNotOptimize(crc32c(data));
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(sizeof data));
}
BENCHMARK(BM_Crc32c);

}  // namespace
