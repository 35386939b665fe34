// The codec workload the perf figure and the Google Benchmark time must really encode and
// decode: a round trip gives the message back, for thousands of different messages.
#include <gtest/gtest.h>

#include "hil/bench/perf/codec_workload.hpp"

namespace {

using namespace hil::bench::perf;

TEST(CodecWorkload, SerialAndCanGiveEveryMessageBack) {
  SerialRoundTrip serial;
  CanRoundTrip can;
  for (std::uint64_t i = 0; i < 5000; ++i) {  // wraps the 8-bit sequence and counter many times
    ASSERT_TRUE(serial.run(codec_sample(i))) << "serial, message " << i;
    ASSERT_TRUE(can.run(codec_sample(i))) << "CAN, message " << i;
  }
}

TEST(CodecWorkload, SamplesDiffer) {
  EXPECT_NE(codec_sample(1), codec_sample(2));
  EXPECT_NE(codec_sample(2), codec_sample(6));
}

}  // namespace
