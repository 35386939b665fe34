#include "hil/stm32/drivers/bxcan.hpp"

#include "hil/stm32/board/board.hpp"
#include "hil/stm32/chip/cpu.hpp"
#include "hil/stm32/chip/registers.hpp"
#include "hil/stm32/drivers/gpio.hpp"
#include "hil/stm32/drivers/ring_buffer.hpp"

namespace hil::stm32::drivers::bxcan {
namespace {

namespace r = chip::can;

constexpr std::uintptr_t kBase = r::kCan1;
// The controller acknowledges a mode change within 11 recessive bits: a few microseconds.
constexpr std::uint32_t kModePolls = 100000;
// 14 time quanta per bit: sync + 11 (segment 1) + 2 (segment 2), sample point at 86 %.
constexpr std::uint32_t kQuantaPerBit = 14;
constexpr std::uint32_t kSegment1 = 11;
constexpr std::uint32_t kSegment2 = 2;

RingBuffer<protocol::CanFrame, 64> g_received;

bool wait_init_ack(bool set) {
  for (std::uint32_t poll = 0; poll < kModePolls; ++poll) {
    if (((chip::reg(kBase + r::kMsr) & r::kMsrInitAck) != 0U) == set) {
      return true;
    }
  }
  return false;
}

std::uint32_t data_word(const protocol::CanFrame& frame, std::uint8_t first) {
  std::uint32_t word = 0;
  for (std::uint8_t i = 0; i < 4; ++i) {
    word |= static_cast<std::uint32_t>(frame.data[first + i]) << (8U * i);
  }
  return word;
}

}  // namespace

bool start(std::uint32_t peripheral_clock_hz, std::uint32_t bitrate) {
  chip::reg(chip::rcc::kApb1enr) |= chip::rcc::kApb1Can1;
  gpio::alternate(board::kCanRx, board::kCanAlternateFunction);
  gpio::alternate(board::kCanTx, board::kCanAlternateFunction);
  chip::reg(kBase + r::kMcr) = r::kMcrInitRequest;  // and out of sleep
  if (!wait_init_ack(true)) {
    return false;
  }
  const std::uint32_t prescaler = peripheral_clock_hz / (bitrate * kQuantaPerBit);
  chip::reg(kBase + r::kBtr) = (prescaler - 1U) | ((kSegment1 - 1U) << 16U) | ((kSegment2 - 1U) << 20U);
  // Filter bank 0: 32-bit mask mode with an all-zero mask, to FIFO 0.
  chip::reg(kBase + r::kFmr) |= r::kFmrInit;
  chip::reg(kBase + r::kFm1r) &= ~1U;
  chip::reg(kBase + r::kFs1r) |= 1U;
  chip::reg(kBase + r::kFfa1r) &= ~1U;
  chip::reg(kBase + r::kFilter0) = 0;
  chip::reg(kBase + r::kFilter0 + 4U) = 0;
  chip::reg(kBase + r::kFa1r) |= 1U;
  chip::reg(kBase + r::kFmr) &= ~r::kFmrInit;
  chip::reg(kBase + r::kIer) = r::kIerFifo0Pending;
  chip::reg(kBase + r::kMcr) = 0;
  if (!wait_init_ack(false)) {
    return false;
  }
  chip::enable_irq(chip::irq::kCan1Rx0);
  return true;
}

bool receive(protocol::CanFrame& frame) { return g_received.pop(frame); }

bool send(const protocol::CanFrame& frame) {
  const std::uint32_t status = chip::reg(kBase + r::kTsr);
  for (std::uint32_t box = 0; box < 3; ++box) {
    if ((status & (r::kTsrMailboxEmpty0 << box)) == 0U) {
      continue;
    }
    const std::uintptr_t mailbox = kBase + r::kTxMailbox + 0x10U * box;
    chip::reg(mailbox + 0x4) = frame.len;
    chip::reg(mailbox + 0x8) = data_word(frame, 0);
    chip::reg(mailbox + 0xC) = data_word(frame, 4);
    chip::reg(mailbox) = (static_cast<std::uint32_t>(frame.id) << 21U) | r::kTirTransmitRequest;
    return true;
  }
  return false;
}

bool input_pending() { return !g_received.empty(); }

void discard_input() {
  protocol::CanFrame frame;
  while (g_received.pop(frame)) {
  }
}

void on_interrupt() {
  while ((chip::reg(kBase + r::kRf0r) & r::kRf0rPending) != 0U) {
    const std::uintptr_t fifo = kBase + r::kRxFifo0;
    protocol::CanFrame frame;
    frame.id = static_cast<std::uint16_t>(chip::reg(fifo) >> 21U);
    frame.len = static_cast<std::uint8_t>(chip::reg(fifo + 0x4) & 0xFU);
    if (frame.len > protocol::kCanMaxDataBytes) {
      frame.len = protocol::kCanMaxDataBytes;
    }
    const std::uint32_t low = chip::reg(fifo + 0x8);
    const std::uint32_t high = chip::reg(fifo + 0xC);
    for (std::uint8_t i = 0; i < 4; ++i) {
      frame.data[i] = static_cast<std::uint8_t>(low >> (8U * i));
      frame.data[4 + i] = static_cast<std::uint8_t>(high >> (8U * i));
    }
    chip::reg(kBase + r::kRf0r) = r::kRf0rRelease;
    g_received.push(frame);  // a full ring drops the frame; the rolling counter shows the gap
  }
}

}  // namespace hil::stm32::drivers::bxcan
