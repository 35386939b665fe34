#include "hil/emulator/firmware/plant_exchange.hpp"

#include <bit>

namespace hil::emulator::firmware::exchange {
namespace {

// Little-endian writer and reader over a fixed record; offsets follow the field order.
template <std::size_t N>
class Writer {
 public:
  explicit Writer(std::array<std::uint8_t, N>& bytes) : bytes_(bytes) {}
  void u8(std::uint8_t value) { bytes_[at_++] = value; }
  void u16(std::uint16_t value) {
    u8(static_cast<std::uint8_t>(value));
    u8(static_cast<std::uint8_t>(value >> 8U));
  }
  void u32(std::uint32_t value) {
    u16(static_cast<std::uint16_t>(value));
    u16(static_cast<std::uint16_t>(value >> 16U));
  }
  void f32(float value) { u32(std::bit_cast<std::uint32_t>(value)); }

 private:
  std::array<std::uint8_t, N>& bytes_;
  std::size_t at_ = 0;
};

template <std::size_t N>
class Reader {
 public:
  explicit Reader(const std::array<std::uint8_t, N>& bytes) : bytes_(bytes) {}
  std::uint8_t u8() { return bytes_[at_++]; }
  std::uint16_t u16() {
    const std::uint16_t low = u8();
    return static_cast<std::uint16_t>(low | static_cast<std::uint16_t>(u8() << 8U));
  }
  std::uint32_t u32() {
    const std::uint32_t low = u16();
    return low | (static_cast<std::uint32_t>(u16()) << 16U);
  }
  float f32() { return std::bit_cast<float>(u32()); }

 private:
  const std::array<std::uint8_t, N>& bytes_;
  std::size_t at_ = 0;
};

bool valid_state(std::uint8_t state) {
  return state <= static_cast<std::uint8_t>(BridgeState::kShortBrake);
}

}  // namespace

RequestBytes encode(const Request& request) {
  RequestBytes bytes{};
  Writer out(bytes);
  out.u8(static_cast<std::uint8_t>(request.op));
  out.u8(request.channel);
  out.u16(0);
  out.u32(request.magic);
  out.u32(request.wake_us);
  out.u32(request.event_instructions);
  for (const Bridge& bridge : request.bridges) {
    out.u8(static_cast<std::uint8_t>(bridge.state));
    out.u8(0);
    out.u16(static_cast<std::uint16_t>(bridge.duty_counts));
  }
  return bytes;
}

bool decode(const RequestBytes& bytes, Request& request) {
  Reader in(bytes);
  const std::uint8_t op = in.u8();
  if (op < static_cast<std::uint8_t>(Op::kHello) || op > static_cast<std::uint8_t>(Op::kReadSensorPorts)) {
    return false;
  }
  request.op = static_cast<Op>(op);
  request.channel = in.u8();
  in.u16();
  request.magic = in.u32();
  request.wake_us = in.u32();
  request.event_instructions = in.u32();
  for (Bridge& bridge : request.bridges) {
    const std::uint8_t state = in.u8();
    if (!valid_state(state)) {
      return false;
    }
    bridge.state = static_cast<BridgeState>(state);
    in.u8();
    bridge.duty_counts = static_cast<std::int16_t>(in.u16());
  }
  return true;
}

ReplyBytes encode(const Reply& reply) {
  ReplyBytes bytes{};
  Writer out(bytes);
  out.u8(static_cast<std::uint8_t>(reply.status));
  out.u8(reply.mcu_faults);
  out.u8(reply.speed_mode_at_boot ? 1U : 0U);
  out.u8(0);
  out.u32(reply.time_us);
  out.u32(reply.watchdog_timeout_ms);
  out.u16(reply.terminals.high_counts);
  out.u16(reply.terminals.low_counts);
  out.u16(reply.counts);
  out.u16(0);
  for (const float value : reply.imu.gyro_dps) out.f32(value);
  for (const float value : reply.imu.accel_m_s2) out.f32(value);
  out.f32(reply.imu.heading_cw_deg);
  for (const std::uint16_t counts : reply.analog) out.u16(counts);
  out.u16(reply.digital_bits);
  return bytes;
}

bool decode(const ReplyBytes& bytes, Reply& reply) {
  Reader in(bytes);
  const std::uint8_t status = in.u8();
  if (status < static_cast<std::uint8_t>(Status::kValue) ||
      status > static_cast<std::uint8_t>(Status::kWait)) {
    return false;
  }
  reply.status = static_cast<Status>(status);
  reply.mcu_faults = in.u8();
  reply.speed_mode_at_boot = in.u8() != 0U;
  in.u8();
  reply.time_us = in.u32();
  reply.watchdog_timeout_ms = in.u32();
  reply.terminals.high_counts = in.u16();
  reply.terminals.low_counts = in.u16();
  reply.counts = in.u16();
  in.u16();
  for (float& value : reply.imu.gyro_dps) value = in.f32();
  for (float& value : reply.imu.accel_m_s2) value = in.f32();
  reply.imu.heading_cw_deg = in.f32();
  for (std::uint16_t& counts : reply.analog) counts = in.u16();
  reply.digital_bits = in.u16();
  return true;
}

}  // namespace hil::emulator::firmware::exchange
