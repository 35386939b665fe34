#pragma once
// ARM semihosting, the debugger's host-call interface, which QEMU implements: the guest executes
// BKPT 0xAB with an operation in r0 and its argument block in r1, and QEMU performs the call on
// the host while the guest is frozen. The processor-in-the-loop image uses it for the plant
// channel (host FIFOs) and its command line; nothing else.
#include <cstddef>
#include <cstdint>

namespace hil::stm32::pil::semihosting {

// The command line given by QEMU's -semihosting-config arg=...; false when there is none.
bool command_line(char* buffer, std::size_t capacity);
// A host file handle, or -1.
int open(const char* path, bool for_writing);
// All of `size` bytes, or false (the host end is gone).
bool write(int handle, const std::uint8_t* data, std::size_t size);
bool read(int handle, std::uint8_t* data, std::size_t size);
// Writes a message to QEMU's console (its standard output).
void report(const char* message);
// Ends QEMU: exit status 0 for 0, 1 for anything else.
[[noreturn]] void exit(int status);

}  // namespace hil::stm32::pil::semihosting
