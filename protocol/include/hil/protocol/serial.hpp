#pragma once
// Serial framing: [version][sequence][record...][CRC-32C LE], COBS-encoded, then one 0x00
// delimiter. A record is [message id][payload length][payload]. See SPEC.md "Serial framing".
#include <cstddef>
#include <cstdint>
#include <span>

#include "hil/protocol/codec.hpp"
#include "hil/protocol/cobs.hpp"
#include "hil/protocol/error.hpp"
#include "hil/protocol/link_counters.hpp"

namespace hil::protocol {

inline constexpr std::uint8_t kFrameDelimiter = 0x00;
inline constexpr std::size_t kFrameHeaderBytes = 2;   // version, sequence
inline constexpr std::size_t kRecordHeaderBytes = 2;  // message id, payload length
inline constexpr std::size_t kCrcBytes = 4;
// Raw frame limit (header, records and CRC, before COBS): 1024 bits, well inside the 5243-bit
// range where CRC-32C has Hamming distance 6.
inline constexpr std::size_t kMaxFrameBytes = 128;
inline constexpr std::size_t kMinFrameBytes = kFrameHeaderBytes + kRecordHeaderBytes + kCrcBytes;
inline constexpr std::size_t kMaxEncodedFrameBytes = cobs_max_encoded_size(kMaxFrameBytes);
inline constexpr std::size_t kMaxWireFrameBytes = kMaxEncodedFrameBytes + 1;  // + delimiter

struct Record {
  std::uint8_t id = 0;
  std::span<const std::uint8_t> payload;
};

// Records of a frame whose layout the deframer has already validated.
class RecordRange {
 public:
  class Iterator {
   public:
    Iterator() = default;
    explicit Iterator(std::span<const std::uint8_t> rest) : rest_(rest) {}
    Record operator*() const {
      return Record{rest_[0], rest_.subspan(kRecordHeaderBytes, rest_[1])};
    }
    Iterator& operator++() {
      rest_ = rest_.subspan(kRecordHeaderBytes + rest_[1]);
      return *this;
    }
    bool operator==(const Iterator& other) const { return rest_.size() == other.rest_.size(); }

   private:
    std::span<const std::uint8_t> rest_;
  };

  RecordRange() = default;
  explicit RecordRange(std::span<const std::uint8_t> records) : records_(records) {}
  Iterator begin() const { return Iterator{records_}; }
  Iterator end() const { return Iterator{records_.last(0)}; }

 private:
  std::span<const std::uint8_t> records_;
};

struct FrameView {
  std::uint8_t version = 0;
  std::uint8_t sequence = 0;
  RecordRange records;
};

// Builds one frame at a time in an internal raw buffer; finish() writes it to the caller's
// buffer COBS-encoded with its delimiter and advances the sequence counter.
class FrameEncoder {
 public:
  explicit FrameEncoder(std::uint8_t first_sequence = 0) : sequence_(first_sequence) {}

  // RecordTooLarge when the record does not fit the frame: finish() and add it to the next.
  template <class T>
  Error add(const T& message) {
    std::uint8_t payload[kMaxPayloadBytes] = {};
    if (const Error e = encode_payload(message, payload); e != Error::Ok) {
      return e;
    }
    return add_record(static_cast<std::uint8_t>(T::kId),
                      std::span<const std::uint8_t>(payload, kPayloadBytes<T>));
  }
  // Appends a pre-encoded payload. The id and length are not checked against the table, so
  // tests and tools can build frames a strict receiver must reject.
  Error add_record(std::uint8_t id, std::span<const std::uint8_t> payload);

  // out needs at most kMaxWireFrameBytes. FrameTooShort when no record was added.
  SizeResult finish(std::span<std::uint8_t> out);

  bool empty() const { return size_ == kFrameHeaderBytes; }
  // Header plus records so far, without the CRC.
  std::size_t body_size() const { return size_; }
  std::uint8_t next_sequence() const { return sequence_; }
  // Drops the records added so far; the sequence counter is kept.
  void clear() { size_ = kFrameHeaderBytes; }

 private:
  std::uint8_t raw_[kMaxFrameBytes] = {};
  std::size_t size_ = kFrameHeaderBytes;
  std::uint8_t sequence_ = 0;
};

enum class RxStatus : std::uint8_t {
  Pending,   // byte consumed, no frame complete yet
  Frame,     // a valid frame is available through frame() until the next push
  Rejected,  // a frame ended and was rejected; error says why (also counted)
};

struct RxResult {
  RxStatus status = RxStatus::Pending;
  Error error = Error::Ok;
};

// Byte-wise receiver. Any corruption costs at most the frame it hit: the next delimiter starts
// a fresh frame. Empty frames (consecutive delimiters) are idle fill and ignored.
class Deframer {
 public:
  RxResult push(std::uint8_t byte);

  struct SpanResult {
    RxResult result;
    std::size_t consumed = 0;
  };
  // Consumes bytes up to and including the first one that completes or rejects a frame.
  SpanResult push(std::span<const std::uint8_t> bytes);

  const FrameView& frame() const { return frame_; }
  const LinkCounters& counters() const { return counters_; }
  LinkCounters& counters() { return counters_; }

 private:
  void append(std::span<const std::uint8_t> run);
  RxResult finish_frame();
  RxResult reject(Error error);

  std::uint8_t buffer_[kMaxEncodedFrameBytes] = {};
  std::size_t size_ = 0;
  bool overflow_ = false;
  bool have_sequence_ = false;
  std::uint8_t last_sequence_ = 0;
  FrameView frame_;
  LinkCounters counters_;
};

}  // namespace hil::protocol
