// Serial framing robustness: every single- and double-bit error is detected, bursts, truncation,
// garbage and oversized frames are rejected and counted, and the receiver is in sync again at
// the next frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "hil/protocol/protocol.hpp"
#include "random_messages.hpp"

namespace hil::protocol {
namespace {

using testing::random_message;

// A frame of exactly kMaxFrameBytes (raw): random telemetry, topped up by one record of an id
// the table does not define (the deframer checks structure only), so every byte is covered.
std::vector<std::uint8_t> max_size_frame(std::mt19937_64& rng, FrameEncoder& encoder) {
  while (encoder.add(random_message<MotorTelemetry>(rng)) == Error::Ok) {
  }
  const std::size_t remaining = kMaxFrameBytes - kCrcBytes - encoder.body_size();
  EXPECT_GE(remaining, kRecordHeaderBytes);
  std::vector<std::uint8_t> filler(remaining - kRecordHeaderBytes);
  for (std::uint8_t& byte : filler) {
    byte = static_cast<std::uint8_t>(rng());
  }
  EXPECT_EQ(encoder.add_record(0x7E, filler), Error::Ok);
  EXPECT_EQ(encoder.body_size() + kCrcBytes, kMaxFrameBytes);
  std::uint8_t wire[kMaxWireFrameBytes];
  const SizeResult frame = encoder.finish(wire);
  EXPECT_EQ(frame.error, Error::Ok);
  return {wire, wire + frame.size};
}

std::vector<std::uint8_t> frame_of(FrameEncoder& encoder, const auto&... messages) {
  const Error results[] = {encoder.add(messages)...};
  for (const Error e : results) {
    EXPECT_EQ(e, Error::Ok);
  }
  std::uint8_t wire[kMaxWireFrameBytes];
  const SizeResult frame = encoder.finish(wire);
  EXPECT_EQ(frame.error, Error::Ok);
  return {wire, wire + frame.size};
}

// Pushes bytes and collects the outcome of every frame end.
struct Outcome {
  int frames = 0;
  int rejected = 0;
};
Outcome push_all(Deframer& deframer, const std::vector<std::uint8_t>& bytes) {
  Outcome outcome;
  for (const std::uint8_t byte : bytes) {
    const RxResult r = deframer.push(byte);
    outcome.frames += r.status == RxStatus::Frame ? 1 : 0;
    outcome.rejected += r.status == RxStatus::Rejected ? 1 : 0;
  }
  return outcome;
}

TEST(Framing, CrcCheckValueOfTheSpec) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc32c(check), 0xE3069283U);
}

TEST(Framing, RawFrameLimitIsInsideTheCrcHammingDistanceSixRange) {
  // CRC-32C has Hamming distance 6 for data words up to 5243 bits (Koopman); the protected part
  // of the largest frame must stay below that for the error-detection guarantee to hold.
  EXPECT_LE((kMaxFrameBytes - kCrcBytes) * 8U, 5243U);
}

// Every single- and double-bit error of a maximum-size frame, applied to the bytes on the wire
// (COBS-encoded, delimiter excluded), must be rejected: no corrupted frame may be delivered.
TEST(Framing, EverySingleAndDoubleBitErrorOnTheWireIsDetected) {
  std::mt19937_64 rng(21);
  FrameEncoder encoder;
  const std::vector<std::uint8_t> wire = max_size_frame(rng, encoder);
  ASSERT_GE(wire.size(), kMaxFrameBytes);  // near the limit, so the test covers the longest frames
  const std::size_t bits = (wire.size() - 1U) * 8U;
  Deframer deframer;
  std::vector<std::uint8_t> corrupted = wire;
  std::uint64_t delivered_corrupt = 0;
  std::uint64_t patterns = 0;
  const auto check = [&]() {
    ++patterns;
    for (const std::uint8_t byte : corrupted) {
      if (deframer.push(byte).status == RxStatus::Frame) {
        ++delivered_corrupt;
      }
    }
  };
  for (std::size_t a = 0; a < bits; ++a) {
    corrupted[a / 8U] ^= static_cast<std::uint8_t>(1U << (a % 8U));
    check();
    for (std::size_t b = a + 1; b < bits; ++b) {
      corrupted[b / 8U] ^= static_cast<std::uint8_t>(1U << (b % 8U));
      check();
      corrupted[b / 8U] ^= static_cast<std::uint8_t>(1U << (b % 8U));
    }
    corrupted[a / 8U] ^= static_cast<std::uint8_t>(1U << (a % 8U));
  }
  EXPECT_EQ(delivered_corrupt, 0U);
  EXPECT_EQ(patterns, bits + bits * (bits - 1U) / 2U);
  // The clean frame still passes afterwards: the receiver is in sync.
  EXPECT_EQ(push_all(deframer, wire).frames, 1);
}

TEST(Framing, RandomBurstErrorsAreRejectedAndTheNextFrameIsReceived) {
  std::mt19937_64 rng(22);
  FrameEncoder encoder;
  Deframer deframer;
  int bursts = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<std::uint8_t> bad = frame_of(encoder, random_message<MotorTelemetry>(rng), random_message<ImuAccel>(rng));
    const std::vector<std::uint8_t> good = frame_of(encoder, random_message<Battery>(rng));
    // A burst of up to 32 bits anywhere in the frame body; 32 is the CRC-32's guaranteed burst length.
    const std::size_t body_bits = (bad.size() - 1U) * 8U;
    const std::size_t length = std::uniform_int_distribution<std::size_t>(2, 32)(rng);
    const std::size_t start = std::uniform_int_distribution<std::size_t>(0, body_bits - length)(rng);
    for (std::size_t b = start; b < start + length; ++b) {
      if (b == start || b == start + length - 1 || (rng() & 1U) != 0U) {
        bad[b / 8U] ^= static_cast<std::uint8_t>(1U << (b % 8U));
      }
    }
    const Outcome first = push_all(deframer, bad);
    EXPECT_EQ(first.frames, 0) << "burst " << i << " went undetected";
    const Outcome second = push_all(deframer, good);
    EXPECT_EQ(second.frames, 1) << "receiver not in sync after burst " << i;
    ++bursts;
  }
  EXPECT_EQ(deframer.counters().frames_ok, static_cast<std::uint32_t>(bursts));
  EXPECT_GE(deframer.counters().rejected(), static_cast<std::uint32_t>(bursts));
}

TEST(Framing, TruncatedFramesAreRejected) {
  std::mt19937_64 rng(23);
  FrameEncoder encoder;
  const std::vector<std::uint8_t> wire = frame_of(encoder, random_message<MotorTelemetry>(rng), random_message<ImuAttitude>(rng));
  for (std::size_t keep = 1; keep + 1 < wire.size(); ++keep) {
    Deframer deframer;
    std::vector<std::uint8_t> truncated(wire.begin(), wire.begin() + static_cast<std::ptrdiff_t>(keep));
    truncated.push_back(kFrameDelimiter);
    const Outcome outcome = push_all(deframer, truncated);
    EXPECT_EQ(outcome.frames, 0) << "kept " << keep << " bytes";
    EXPECT_EQ(outcome.rejected, 1);
    EXPECT_EQ(push_all(deframer, wire).frames, 1);
  }
}

TEST(Framing, GarbageBetweenFramesCostsNoGoodFrame) {
  std::mt19937_64 rng(24);
  FrameEncoder encoder;
  Deframer deframer;
  int good_frames = 0;
  for (int i = 0; i < 500; ++i) {
    std::vector<std::uint8_t> garbage(std::uniform_int_distribution<std::size_t>(0, 300)(rng));
    for (std::uint8_t& byte : garbage) {
      byte = static_cast<std::uint8_t>(rng());
    }
    push_all(deframer, garbage);
    // Garbage without a trailing delimiter glues onto the next frame; the sender's frame starts
    // after the garbage's last 0x00, so a sender that fears noise sends a leading delimiter.
    push_all(deframer, {kFrameDelimiter});
    good_frames += push_all(deframer, frame_of(encoder, random_message<DigitalInputs>(rng))).frames;
  }
  EXPECT_EQ(good_frames, 500);
}

TEST(Framing, OversizedFramesAreRejectedAsTooLong) {
  Deframer deframer;
  std::vector<std::uint8_t> endless(kMaxEncodedFrameBytes + 50, 0x55);
  endless.push_back(kFrameDelimiter);
  const Outcome outcome = push_all(deframer, endless);
  EXPECT_EQ(outcome.rejected, 1);
  EXPECT_EQ(deframer.counters().count_of(Error::FrameTooLong), 1U);
  FrameEncoder encoder;
  EXPECT_EQ(push_all(deframer, frame_of(encoder, Battery{7.5F})).frames, 1);
}

TEST(Framing, EncoderRefusesRecordsBeyondTheFrameLimit) {
  FrameEncoder encoder;
  int added = 0;
  while (encoder.add(MotorTelemetry{}) == Error::Ok) {
    ++added;
  }
  // (128 - 2 header - 4 CRC) / (2 + 7) = 13 telemetry records per frame.
  EXPECT_EQ(added, 13);
  EXPECT_EQ(encoder.add(MotorTelemetry{}), Error::RecordTooLarge);
  std::uint8_t small[10];
  EXPECT_EQ(encoder.finish(small).error, Error::BufferTooSmall);
  FrameEncoder empty;
  std::uint8_t wire[kMaxWireFrameBytes];
  EXPECT_EQ(empty.finish(wire).error, Error::FrameTooShort);
}

TEST(Framing, SequenceGapsCountAsLostAndRepeatsAsDuplicates) {
  FrameEncoder encoder(250);
  Deframer deframer;
  const std::vector<std::uint8_t> first = frame_of(encoder, Heartbeat{500});   // seq 250
  EXPECT_EQ(push_all(deframer, first).frames, 1);
  EXPECT_EQ(push_all(deframer, first).rejected, 1);  // replayed: duplicate
  EXPECT_EQ(deframer.counters().count_of(Error::Duplicate), 1U);
  frame_of(encoder, Heartbeat{500});  // seq 251 lost
  frame_of(encoder, Heartbeat{500});  // seq 252 lost
  const std::vector<std::uint8_t> later = frame_of(encoder, Heartbeat{500});  // seq 253
  EXPECT_EQ(push_all(deframer, later).frames, 1);
  EXPECT_EQ(deframer.counters().frames_lost, 2U);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(push_all(deframer, frame_of(encoder, Heartbeat{500})).frames, 1);  // wraps 255 -> 0
  }
  EXPECT_EQ(deframer.frame().sequence, 2);
  EXPECT_EQ(deframer.counters().frames_lost, 2U);
}

TEST(Framing, WrongVersionAndBadRecordLayoutAreRejected) {
  // Builds raw frames by hand, with a valid CRC, to reach the checks behind the CRC.
  const auto wire_of = [](std::vector<std::uint8_t> raw) {
    const std::uint32_t crc = crc32c(raw);
    for (int i = 0; i < 4; ++i) {
      raw.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
    }
    std::vector<std::uint8_t> wire(kMaxWireFrameBytes);
    const SizeResult encoded = cobs_encode(raw, wire);
    wire.resize(encoded.size);
    wire.push_back(kFrameDelimiter);
    return wire;
  };
  Deframer deframer;
  push_all(deframer, wire_of({2, 0, 0x33, 2, 0x10, 0x27}));
  EXPECT_EQ(deframer.counters().count_of(Error::BadFrameVersion), 1U);
  push_all(deframer, wire_of({kProtocolVersion, 1, 0x33, 5, 0x10, 0x27}));  // length past the end
  push_all(deframer, wire_of({kProtocolVersion, 2, 0x33, 2, 0x10, 0x27, 0x34}));  // trailing half header
  EXPECT_EQ(deframer.counters().count_of(Error::BadRecordLayout), 2U);
  EXPECT_EQ(push_all(deframer, wire_of({kProtocolVersion, 3, 0x33, 2, 0x10, 0x27})).frames, 1);
  // A record of an unknown id is structurally fine; the application rejects it when decoding.
  EXPECT_EQ(push_all(deframer, wire_of({kProtocolVersion, 4, 0x7E, 1, 0x10})).frames, 1);
  for (const Record record : deframer.frame().records) {
    deframer.counters().count(dispatch(record.id, record.payload, Direction::FirmwareToHost, [](const auto&) {}));
  }
  EXPECT_EQ(deframer.counters().count_of(Error::UnknownMessage), 1U);
  EXPECT_EQ(deframer.counters().last_error, Error::UnknownMessage);
}

TEST(Framing, IdleDelimitersAreIgnored) {
  Deframer deframer;
  const Outcome outcome = push_all(deframer, std::vector<std::uint8_t>(20, kFrameDelimiter));
  EXPECT_EQ(outcome.frames + outcome.rejected, 0);
  EXPECT_EQ(deframer.counters().rejected(), 0U);
}

// Bit-at-a-time CRC-32C, straight from the polynomial: the reference the table-driven one
// must equal for every length (whole 4-byte slices, a tail of 1 to 3 bytes, or both).
std::uint32_t bitwise_crc32c(std::span<const std::uint8_t> data) {
  std::uint32_t crc = kCrc32cInit;
  for (const std::uint8_t byte : data) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 1U) != 0U ? (crc >> 1U) ^ 0x82F63B78U : crc >> 1U;
    }
  }
  return crc ^ kCrc32cXorOut;
}

TEST(Framing, CrcEqualsTheBitwiseDefinitionAtEveryLengthAndSplit) {
  std::mt19937_64 rng(31);
  std::vector<std::uint8_t> data(kMaxFrameBytes);
  for (std::uint8_t& byte : data) {
    byte = static_cast<std::uint8_t>(rng());
  }
  for (std::size_t size = 0; size <= data.size(); ++size) {
    const std::span<const std::uint8_t> part(data.data(), size);
    const std::uint32_t expected = bitwise_crc32c(part);
    ASSERT_EQ(crc32c(part), expected) << size << " bytes";
    // The incremental form must not depend on where a caller splits its data.
    const std::size_t split = size / 3;
    const std::uint32_t state = crc32c_update(kCrc32cInit, part.first(split));
    ASSERT_EQ(crc32c_update(state, part.subspan(split)) ^ kCrc32cXorOut, expected) << size << " bytes";
  }
}

// What a receiver observes of one push: the result, the bytes it took and, for a frame, its
// content.
struct Observed {
  RxStatus status;
  Error error;
  std::size_t consumed;
  std::uint8_t sequence;
  std::vector<std::uint8_t> records;

  bool operator==(const Observed&) const = default;
};

Observed observe(const Deframer& deframer, const RxResult& result, std::size_t consumed) {
  Observed seen{result.status, result.error, consumed, 0, {}};
  if (result.status == RxStatus::Frame) {
    seen.sequence = deframer.frame().sequence;
    for (const Record record : deframer.frame().records) {
      seen.records.push_back(record.id);
      seen.records.insert(seen.records.end(), record.payload.begin(), record.payload.end());
    }
  }
  return seen;
}

// The span form is what links use (a read at a time); it must behave exactly as pushing the
// same bytes one by one: same results at the same bytes, same frames, same counters, through
// good frames, garbage, oversized runs and idle delimiters, whatever the read sizes.
TEST(Framing, SpanPushBehavesAsBytewisePush) {
  std::mt19937_64 rng(32);
  FrameEncoder encoder;
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < 300; ++i) {
    std::vector<std::uint8_t> piece;
    switch (rng() % 4) {
      case 0:
        piece = frame_of(encoder, random_message<MotorTelemetry>(rng), random_message<Battery>(rng));
        break;
      case 1:
        piece.resize(std::uniform_int_distribution<std::size_t>(0, 40)(rng));
        for (std::uint8_t& byte : piece) {
          byte = static_cast<std::uint8_t>(rng());
        }
        break;
      case 2:
        piece.assign(kMaxEncodedFrameBytes + rng() % 20, 0x55);
        break;
      default:
        piece.assign(1 + rng() % 3, kFrameDelimiter);
        break;
    }
    stream.insert(stream.end(), piece.begin(), piece.end());
  }

  Deframer bytewise;
  std::vector<Observed> expected;
  std::size_t since_last = 0;
  for (const std::uint8_t byte : stream) {
    ++since_last;
    const RxResult result = bytewise.push(byte);
    if (result.status != RxStatus::Pending) {
      expected.push_back(observe(bytewise, result, since_last));
      since_last = 0;
    }
  }

  Deframer spans;
  std::vector<Observed> seen;
  std::size_t at = 0;
  std::size_t pending_bytes = 0;
  while (at < stream.size()) {
    const std::size_t read = std::min<std::size_t>(stream.size() - at, 1 + rng() % 200);
    std::span<const std::uint8_t> rest(stream.data() + at, read);
    while (!rest.empty()) {
      const Deframer::SpanResult pushed = spans.push(rest);
      ASSERT_LE(pushed.consumed, rest.size());
      pending_bytes += pushed.consumed;
      rest = rest.subspan(pushed.consumed);
      if (pushed.result.status != RxStatus::Pending) {
        seen.push_back(observe(spans, pushed.result, pending_bytes));
        pending_bytes = 0;
      } else {
        ASSERT_TRUE(rest.empty()) << "a pending push must take every byte it was given";
      }
    }
    at += read;
  }

  EXPECT_EQ(seen, expected);
  const LinkCounters& a = bytewise.counters();
  const LinkCounters& b = spans.counters();
  EXPECT_EQ(b.bytes_received, a.bytes_received);
  EXPECT_EQ(b.frames_ok, a.frames_ok);
  EXPECT_EQ(b.frames_lost, a.frames_lost);
  EXPECT_EQ(b.rejected(), a.rejected());
  EXPECT_EQ(b.count_of(Error::FrameTooLong), a.count_of(Error::FrameTooLong));
  EXPECT_GT(a.count_of(Error::FrameTooLong), 0U);  // the stream did exercise the overflow path
  EXPECT_GT(a.frames_ok, 0U);
}

}  // namespace
}  // namespace hil::protocol
