#pragma once
// The host's CAN link on bxCAN (CAN1): classic frames with 11-bit identifiers, every identifier
// accepted (the core's CAN link filters its node id), received by the FIFO 0 interrupt into a
// ring, sent through whichever of the three transmit mailboxes is free.
#include <cstdint>

#include "hil/protocol/can_frame.hpp"

namespace hil::stm32::drivers::bxcan {

// False when the controller did not leave or enter initialisation mode in time (no transceiver
// power, or the bus held dominant).
bool start(std::uint32_t peripheral_clock_hz, std::uint32_t bitrate);
bool receive(protocol::CanFrame& frame);
// False when all three mailboxes are still busy: the frame is dropped, as a full queue does.
bool send(const protocol::CanFrame& frame);
void discard_input();
bool input_pending();
// CAN1 RX0's interrupt handler calls this.
void on_interrupt();

}  // namespace hil::stm32::drivers::bxcan
