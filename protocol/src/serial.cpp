#include "hil/protocol/serial.hpp"

#include <algorithm>
#include <cstring>

#include "hil/protocol/crc32c.hpp"

namespace hil::protocol {
namespace {

void store_crc(std::uint32_t crc, std::uint8_t* out) {
  for (std::size_t i = 0; i < kCrcBytes; ++i) {
    out[i] = static_cast<std::uint8_t>(crc >> (8U * i));
  }
}

std::uint32_t load_crc(const std::uint8_t* in) {
  std::uint32_t crc = 0;
  for (std::size_t i = 0; i < kCrcBytes; ++i) {
    crc |= static_cast<std::uint32_t>(in[i]) << (8U * i);
  }
  return crc;
}

// Record headers must tile the record area exactly; otherwise iterating would overrun.
bool records_tile(std::span<const std::uint8_t> records) {
  std::size_t at = 0;
  while (at < records.size()) {
    if (records.size() - at < kRecordHeaderBytes) {
      return false;
    }
    const std::size_t length = records[at + 1];
    at += kRecordHeaderBytes + length;
  }
  return at == records.size() && !records.empty();
}

}  // namespace

Error FrameEncoder::add_record(std::uint8_t id, std::span<const std::uint8_t> payload) {
  if (payload.size() > 0xFFU || kRecordHeaderBytes + payload.size() + kCrcBytes >
                                    kMaxFrameBytes - size_) {
    return Error::RecordTooLarge;
  }
  raw_[size_++] = id;
  raw_[size_++] = static_cast<std::uint8_t>(payload.size());
  for (const std::uint8_t byte : payload) {
    raw_[size_++] = byte;
  }
  return Error::Ok;
}

SizeResult FrameEncoder::finish(std::span<std::uint8_t> out) {
  if (empty()) {
    return {Error::FrameTooShort, 0};
  }
  raw_[0] = kProtocolVersion;
  raw_[1] = sequence_;
  const std::span<const std::uint8_t> body(raw_, size_);
  store_crc(crc32c(body), raw_ + size_);
  const std::size_t raw_size = size_ + kCrcBytes;
  if (out.size() < cobs_max_encoded_size(raw_size) + 1U) {
    return {Error::BufferTooSmall, 0};
  }
  const SizeResult encoded = cobs_encode(std::span<const std::uint8_t>(raw_, raw_size), out);
  if (encoded.error != Error::Ok) {
    return encoded;
  }
  out[encoded.size] = kFrameDelimiter;
  ++sequence_;
  clear();
  return {Error::Ok, encoded.size + 1U};
}

RxResult Deframer::push(std::uint8_t byte) {
  ++counters_.bytes_received;
  if (byte == kFrameDelimiter) {
    return finish_frame();
  }
  if (size_ == kMaxEncodedFrameBytes) {
    overflow_ = true;
    return {};
  }
  buffer_[size_++] = byte;
  return {};
}

// What push(byte) does to each byte of a run holding no delimiter, a run at a time: the
// receive side's loop went byte by byte through every link's traffic.
void Deframer::append(std::span<const std::uint8_t> run) {
  counters_.bytes_received += static_cast<std::uint32_t>(run.size());
  const std::size_t kept = std::min(run.size(), kMaxEncodedFrameBytes - size_);
  std::memcpy(buffer_ + size_, run.data(), kept);
  size_ += kept;
  if (kept < run.size()) {
    overflow_ = true;
  }
}

Deframer::SpanResult Deframer::push(std::span<const std::uint8_t> bytes) {
  std::size_t consumed = 0;
  while (consumed < bytes.size()) {
    const std::span<const std::uint8_t> rest = bytes.subspan(consumed);
    const void* delimiter = std::memchr(rest.data(), kFrameDelimiter, rest.size());
    if (delimiter == nullptr) {
      append(rest);
      break;
    }
    const auto run = static_cast<std::size_t>(static_cast<const std::uint8_t*>(delimiter) - rest.data());
    append(rest.first(run));
    consumed += run;
    const RxResult result = push(bytes[consumed++]);
    if (result.status != RxStatus::Pending) {
      return {result, consumed};
    }
  }
  return {RxResult{}, bytes.size()};
}

RxResult Deframer::reject(Error error) {
  counters_.count(error);
  size_ = 0;
  overflow_ = false;
  return {RxStatus::Rejected, error};
}

RxResult Deframer::finish_frame() {
  if (overflow_) {
    return reject(Error::FrameTooLong);
  }
  if (size_ == 0) {
    return {};
  }
  const SizeResult decoded = cobs_decode(std::span<const std::uint8_t>(buffer_, size_), buffer_);
  if (decoded.error != Error::Ok) {
    return reject(Error::BadCobs);
  }
  if (decoded.size < kMinFrameBytes) {
    return reject(Error::FrameTooShort);
  }
  if (decoded.size > kMaxFrameBytes) {
    return reject(Error::FrameTooLong);
  }
  const std::size_t body_size = decoded.size - kCrcBytes;
  const std::span<const std::uint8_t> body(buffer_, body_size);
  if (crc32c(body) != load_crc(buffer_ + body_size)) {
    return reject(Error::BadCrc);
  }
  if (buffer_[0] != kProtocolVersion) {
    return reject(Error::BadFrameVersion);
  }
  const std::span<const std::uint8_t> records = body.subspan(kFrameHeaderBytes);
  if (!records_tile(records)) {
    return reject(Error::BadRecordLayout);
  }
  const std::uint8_t sequence = buffer_[1];
  if (have_sequence_) {
    if (sequence == last_sequence_) {
      return reject(Error::Duplicate);
    }
    counters_.frames_lost += static_cast<std::uint8_t>(sequence - last_sequence_ - 1U);
  }
  have_sequence_ = true;
  last_sequence_ = sequence;
  ++counters_.frames_ok;
  frame_ = FrameView{buffer_[0], sequence, RecordRange{records}};
  size_ = 0;
  return {RxStatus::Frame, Error::Ok};
}

}  // namespace hil::protocol
