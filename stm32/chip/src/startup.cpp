// Reset: the FPU on, .data copied from flash, .bss zeroed, static constructors run, then the
// image's firmware_main().
// Also the C++ runtime hooks the image needs without a heap or an exit: nothing is ever deleted
// or destroyed, so these trap rather than pull in the library's allocator.
#include <cstddef>
#include <cstdint>

#include "hil/stm32/chip/registers.hpp"

extern "C" {
extern std::uint32_t _sidata;
extern std::uint32_t _sdata;
extern std::uint32_t _edata;
extern std::uint32_t _sbss;
extern std::uint32_t _ebss;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
void* __dso_handle = nullptr;
}

// Each image defines its entry; C++ does not allow calling main().
extern "C" [[noreturn]] void firmware_main();

namespace {

[[noreturn]] void trap() {
  for (;;) {
    __asm__ volatile("bkpt 0");
  }
}

}  // namespace

extern "C" [[noreturn]] void Reset_Handler() {
  // Full access to CP10 and CP11 before the first floating-point instruction.
  hil::stm32::chip::reg(hil::stm32::chip::scb::kCpacr) |= 0xFU << 20U;
  __asm__ volatile("dsb\n isb" ::: "memory");
  const std::uint32_t* from = &_sidata;
  for (std::uint32_t* to = &_sdata; to < &_edata;) {
    *to++ = *from++;
  }
  for (std::uint32_t* to = &_sbss; to < &_ebss;) {
    *to++ = 0;
  }
  for (auto* constructor = __init_array_start; constructor < __init_array_end; ++constructor) {
    (*constructor)();
  }
  firmware_main();
}

// firmware_main() never returns, so destructors registered for static objects never run.
extern "C" int __aeabi_atexit(void*, void (*)(void*), void*) { return 0; }
extern "C" void __cxa_pure_virtual() { trap(); }
void operator delete(void*) noexcept { trap(); }
void operator delete(void*, std::size_t) noexcept { trap(); }
