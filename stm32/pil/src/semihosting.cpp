#include "semihosting.hpp"

#include <cstring>

namespace hil::stm32::pil::semihosting {
namespace {

enum Operation : std::uint32_t {
  kOpen = 0x01,
  kWrite0 = 0x04,
  kWrite = 0x05,
  kRead = 0x06,
  kGetCommandLine = 0x15,
  kExit = 0x18,
};
// SYS_OPEN modes: "rb" and "wb".
constexpr std::uint32_t kReadBinary = 1;
constexpr std::uint32_t kWriteBinary = 5;
// SYS_EXIT reasons; on a 32-bit target QEMU exits 0 for "application exit" and 1 otherwise.
constexpr std::uintptr_t kApplicationExit = 0x20026;
constexpr std::uintptr_t kRunTimeError = 0x20023;

std::int32_t call(Operation operation, const void* arguments) {
  std::int32_t result = 0;
  __asm__ volatile(
      "mov r0, %1\n"
      "mov r1, %2\n"
      "bkpt 0xab\n"
      "mov %0, r0\n"
      : "=r"(result)
      : "r"(static_cast<std::uint32_t>(operation)), "r"(arguments)
      : "r0", "r1", "memory");
  return result;
}

std::uint32_t address(const void* pointer) {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(pointer));
}

}  // namespace

bool command_line(char* buffer, std::size_t capacity) {
  const std::uint32_t block[2] = {address(buffer), static_cast<std::uint32_t>(capacity)};
  return call(kGetCommandLine, block) == 0 && buffer[0] != '\0';
}

int open(const char* path, bool for_writing) {
  const std::uint32_t block[3] = {address(path), for_writing ? kWriteBinary : kReadBinary,
                                  static_cast<std::uint32_t>(std::strlen(path))};
  return call(kOpen, block);
}

bool write(int handle, const std::uint8_t* data, std::size_t size) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(handle), address(data),
                                  static_cast<std::uint32_t>(size)};
  return call(kWrite, block) == 0;  // the number of bytes not written
}

bool read(int handle, std::uint8_t* data, std::size_t size) {
  // A read returns what one host read() gave; the plant writes each reply whole, but a short
  // read is still completed rather than taken for a reply.
  std::size_t done = 0;
  while (done < size) {
    const std::uint32_t block[3] = {static_cast<std::uint32_t>(handle), address(data + done),
                                    static_cast<std::uint32_t>(size - done)};
    const std::int32_t not_read = call(kRead, block);
    if (not_read < 0 || static_cast<std::size_t>(not_read) >= size - done) {
      return false;  // an error, or end of file: the plant closed its end
    }
    done += (size - done) - static_cast<std::size_t>(not_read);
  }
  return true;
}

void report(const char* message) { call(kWrite0, message); }

void exit(int status) {
  // On a 32-bit target r1 holds the reason itself, not a pointer to a block.
  call(kExit, reinterpret_cast<const void*>(status == 0 ? kApplicationExit : kRunTimeError));
  for (;;) {
  }
}

}  // namespace hil::stm32::pil::semihosting
