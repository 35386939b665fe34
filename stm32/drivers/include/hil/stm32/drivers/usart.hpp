#pragma once
// The host's serial link: a USART at 8N1 with interrupt-driven ring buffers both ways. The
// receive interrupt moves every byte into the receive ring; a write puts a whole frame into the
// transmit ring (or nothing, when it does not fit: the host's deframer then sees a frame lost,
// never a cut one), feeds the data register while it is empty, and leaves the rest to the
// transmit-empty interrupt. Nothing here waits on a flag, so the driver also runs where the USART
// is emulated: QEMU's TXE always reads set (a write sends the whole frame at once) and its
// transmit-empty interrupt is raised only together with a receive, so a write must not count on
// it; BRR is ignored there.
#include <cstddef>
#include <cstdint>

#include "hil/stm32/drivers/ring_buffer.hpp"

namespace hil::stm32::drivers {

class Usart {
 public:
  explicit Usart(std::uintptr_t base) : base_(base) {}

  // 8N1 at `baud` from the peripheral clock; enables receive, transmit and the receive interrupt.
  void start(std::uint32_t peripheral_clock_hz, std::uint32_t baud);

  std::size_t read(std::uint8_t* buffer, std::size_t capacity);
  bool write(const std::uint8_t* data, std::size_t size);
  // Drops what was received and not yet read (an MCU held in reset loses it).
  void discard_input();
  bool input_pending() const { return !rx_.empty(); }

  // The USART's interrupt handler calls this.
  void on_interrupt();

  // Bytes lost because the receive ring or the data register overran.
  std::uint32_t receive_overruns() const { return overruns_; }

 private:
  // Data register from the transmit ring while it takes bytes; the interrupt for the rest.
  void feed_transmitter();

  static constexpr std::size_t kReceiveBytes = 1024;
  static constexpr std::size_t kTransmitBytes = 4096;

  std::uintptr_t base_;
  RingBuffer<std::uint8_t, kReceiveBytes> rx_;
  RingBuffer<std::uint8_t, kTransmitBytes> tx_;
  volatile std::uint32_t overruns_ = 0;
};

}  // namespace hil::stm32::drivers
