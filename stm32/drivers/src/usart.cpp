#include "hil/stm32/drivers/usart.hpp"

#include "hil/stm32/chip/cpu.hpp"
#include "hil/stm32/chip/registers.hpp"

namespace hil::stm32::drivers {

namespace r = chip::usart;

void Usart::start(std::uint32_t peripheral_clock_hz, std::uint32_t baud) {
  // Oversampling by 16: BRR holds clock / baud as 12.4 fixed point, rounded.
  chip::reg(base_ + r::kBrr) = (peripheral_clock_hz + baud / 2U) / baud;
  chip::reg(base_ + r::kCr1) =
      r::kCr1Enable | r::kCr1ReceiverEnable | r::kCr1TransmitterEnable | r::kCr1RxInterrupt;
}

std::size_t Usart::read(std::uint8_t* buffer, std::size_t capacity) {
  std::size_t size = 0;
  while (size < capacity && rx_.pop(buffer[size])) {
    ++size;
  }
  return size;
}

bool Usart::write(const std::uint8_t* data, std::size_t size) {
  if (!tx_.has_room(size)) {
    return false;
  }
  for (std::size_t i = 0; i < size; ++i) {
    tx_.push(data[i]);
  }
  const chip::CriticalSection section;  // the handler feeds the data register too
  feed_transmitter();
  return true;
}

void Usart::feed_transmitter() {
  std::uint8_t byte = 0;
  while ((chip::reg(base_ + r::kSr) & r::kSrTxEmpty) != 0U) {
    if (!tx_.pop(byte)) {
      chip::reg(base_ + r::kCr1) &= ~r::kCr1TxEmptyInterrupt;
      return;
    }
    chip::reg(base_ + r::kDr) = byte;
  }
  chip::reg(base_ + r::kCr1) |= r::kCr1TxEmptyInterrupt;
}

void Usart::discard_input() {
  std::uint8_t byte = 0;
  while (rx_.pop(byte)) {
  }
}

void Usart::on_interrupt() {
  const std::uint32_t status = chip::reg(base_ + r::kSr);
  if ((status & (r::kSrRxNotEmpty | r::kSrOverrun)) != 0U) {
    // Reading DR after SR clears both RXNE and the overrun flag.
    const auto byte = static_cast<std::uint8_t>(chip::reg(base_ + r::kDr));
    if ((status & r::kSrOverrun) != 0U || !rx_.push(byte)) {
      overruns_ = overruns_ + 1U;
    }
  }
  if ((chip::reg(base_ + r::kCr1) & r::kCr1TxEmptyInterrupt) != 0U) {
    feed_transmitter();
  }
}

}  // namespace hil::stm32::drivers
