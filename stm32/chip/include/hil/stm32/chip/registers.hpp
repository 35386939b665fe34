#pragma once
// The STM32F4 registers this port touches, by address, from the reference manual (RM0090) and
// the Cortex-M4 generic user guide. Only what the drivers use is named; a register is reached
// through reg(), which is the one place an address becomes a volatile reference.
#include <cstdint>

namespace hil::stm32::chip {

inline volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

// Cortex-M4 system control space.
namespace scb {
inline constexpr std::uintptr_t kCpacr = 0xE000ED88;  // coprocessor access (FPU: CP10, CP11)
inline constexpr std::uintptr_t kAircr = 0xE000ED0C;
}  // namespace scb
namespace nvic {
inline constexpr std::uintptr_t kIser = 0xE000E100;  // set-enable, one bit per IRQ
inline constexpr std::uintptr_t kIpr = 0xE000E400;   // one priority byte per IRQ
}  // namespace nvic
namespace systick {
inline constexpr std::uintptr_t kCtrl = 0xE000E010;
inline constexpr std::uintptr_t kLoad = 0xE000E014;
inline constexpr std::uintptr_t kVal = 0xE000E018;
inline constexpr std::uint32_t kEnable = 1U << 0U;
inline constexpr std::uint32_t kTickInt = 1U << 1U;
inline constexpr std::uint32_t kProcessorClock = 1U << 2U;
inline constexpr std::uint32_t kMaxReload = 0x00FFFFFF;
}  // namespace systick

// Interrupt numbers of the STM32F405/F407 vector table used here.
namespace irq {
inline constexpr std::uint8_t kCan1Rx0 = 20;
inline constexpr std::uint8_t kTim2 = 28;
inline constexpr std::uint8_t kUsart1 = 37;
inline constexpr std::uint8_t kCount = 82;
}  // namespace irq

namespace rcc {
inline constexpr std::uintptr_t kBase = 0x40023800;
inline constexpr std::uintptr_t kCr = kBase + 0x00;
inline constexpr std::uintptr_t kPllcfgr = kBase + 0x04;
inline constexpr std::uintptr_t kCfgr = kBase + 0x08;
inline constexpr std::uintptr_t kAhb1enr = kBase + 0x30;
inline constexpr std::uintptr_t kApb1enr = kBase + 0x40;
inline constexpr std::uintptr_t kApb2enr = kBase + 0x44;
inline constexpr std::uint32_t kCrHseOn = 1U << 16U;
inline constexpr std::uint32_t kCrHseRdy = 1U << 17U;
inline constexpr std::uint32_t kCrPllOn = 1U << 24U;
inline constexpr std::uint32_t kCrPllRdy = 1U << 25U;
inline constexpr std::uint32_t kApb1Tim2 = 1U << 0U;
inline constexpr std::uint32_t kApb1Spi2 = 1U << 14U;
inline constexpr std::uint32_t kApb1Can1 = 1U << 25U;
inline constexpr std::uint32_t kApb2Tim1 = 1U << 0U;
inline constexpr std::uint32_t kApb2Usart1 = 1U << 4U;
inline constexpr std::uint32_t kApb2Adc1 = 1U << 8U;
inline constexpr std::uint32_t kApb2Adc3 = 1U << 10U;
}  // namespace rcc

namespace flash {
inline constexpr std::uintptr_t kAcr = 0x40023C00;
inline constexpr std::uint32_t kPrefetch = 1U << 8U;
inline constexpr std::uint32_t kInstructionCache = 1U << 9U;
inline constexpr std::uint32_t kDataCache = 1U << 10U;
}  // namespace flash

namespace gpio {
inline constexpr std::uintptr_t kBase = 0x40020000;  // port A; each next port 0x400 further
inline constexpr std::uintptr_t kStride = 0x400;
inline constexpr std::uintptr_t kModer = 0x00;
inline constexpr std::uintptr_t kPupdr = 0x0C;
inline constexpr std::uintptr_t kIdr = 0x10;
inline constexpr std::uintptr_t kBsrr = 0x18;
inline constexpr std::uintptr_t kAfrl = 0x20;
inline constexpr std::uintptr_t kOspeedr = 0x08;
}  // namespace gpio

namespace usart {
inline constexpr std::uintptr_t kUsart1 = 0x40011000;
inline constexpr std::uintptr_t kSr = 0x00;
inline constexpr std::uintptr_t kDr = 0x04;
inline constexpr std::uintptr_t kBrr = 0x08;
inline constexpr std::uintptr_t kCr1 = 0x0C;
inline constexpr std::uint32_t kSrOverrun = 1U << 3U;
inline constexpr std::uint32_t kSrRxNotEmpty = 1U << 5U;
inline constexpr std::uint32_t kSrTxEmpty = 1U << 7U;
inline constexpr std::uint32_t kCr1ReceiverEnable = 1U << 2U;
inline constexpr std::uint32_t kCr1TransmitterEnable = 1U << 3U;
inline constexpr std::uint32_t kCr1RxInterrupt = 1U << 5U;
inline constexpr std::uint32_t kCr1TxEmptyInterrupt = 1U << 7U;
inline constexpr std::uint32_t kCr1Enable = 1U << 13U;
}  // namespace usart

// General-purpose and advanced timers share the register layout used here.
namespace tim {
inline constexpr std::uintptr_t kTim1 = 0x40010000;
inline constexpr std::uintptr_t kTim2 = 0x40000000;
inline constexpr std::uintptr_t kCr1 = 0x00;
inline constexpr std::uintptr_t kDier = 0x0C;
inline constexpr std::uintptr_t kSr = 0x10;
inline constexpr std::uintptr_t kEgr = 0x14;
inline constexpr std::uintptr_t kCcmr1 = 0x18;
inline constexpr std::uintptr_t kCcmr2 = 0x1C;
inline constexpr std::uintptr_t kCcer = 0x20;
inline constexpr std::uintptr_t kCnt = 0x24;
inline constexpr std::uintptr_t kPsc = 0x28;
inline constexpr std::uintptr_t kArr = 0x2C;
inline constexpr std::uintptr_t kCcr1 = 0x34;  // CCR2..CCR4 follow, 4 bytes apart
inline constexpr std::uintptr_t kBdtr = 0x44;
inline constexpr std::uint32_t kCr1Enable = 1U << 0U;
inline constexpr std::uint32_t kCr1AutoReloadPreload = 1U << 7U;
inline constexpr std::uint32_t kCc1Interrupt = 1U << 1U;
inline constexpr std::uint32_t kEgrUpdate = 1U << 0U;
inline constexpr std::uint32_t kBdtrMainOutputEnable = 1U << 15U;
}  // namespace tim

namespace adc {
inline constexpr std::uintptr_t kAdc1 = 0x40012000;
inline constexpr std::uintptr_t kAdc3 = 0x40012200;
inline constexpr std::uintptr_t kCommonCcr = 0x40012304;
inline constexpr std::uintptr_t kSr = 0x00;
inline constexpr std::uintptr_t kCr2 = 0x08;
inline constexpr std::uintptr_t kSmpr1 = 0x0C;
inline constexpr std::uintptr_t kSmpr2 = 0x10;
inline constexpr std::uintptr_t kSqr1 = 0x2C;
inline constexpr std::uintptr_t kSqr3 = 0x34;
inline constexpr std::uintptr_t kDr = 0x4C;
inline constexpr std::uint32_t kSrEndOfConversion = 1U << 1U;
inline constexpr std::uint32_t kCr2On = 1U << 0U;
inline constexpr std::uint32_t kCr2Start = 1U << 30U;
}  // namespace adc

namespace spi {
inline constexpr std::uintptr_t kSpi2 = 0x40003800;
inline constexpr std::uintptr_t kCr1 = 0x00;
inline constexpr std::uintptr_t kSr = 0x08;
inline constexpr std::uintptr_t kDr = 0x0C;
inline constexpr std::uint32_t kSrRxNotEmpty = 1U << 0U;
inline constexpr std::uint32_t kSrTxEmpty = 1U << 1U;
}  // namespace spi

namespace can {
inline constexpr std::uintptr_t kCan1 = 0x40006400;
inline constexpr std::uintptr_t kMcr = 0x000;
inline constexpr std::uintptr_t kMsr = 0x004;
inline constexpr std::uintptr_t kTsr = 0x008;
inline constexpr std::uintptr_t kRf0r = 0x00C;
inline constexpr std::uintptr_t kIer = 0x014;
inline constexpr std::uintptr_t kBtr = 0x01C;
inline constexpr std::uintptr_t kTxMailbox = 0x180;  // three mailboxes, 0x10 apart: TIR TDTR TDLR TDHR
inline constexpr std::uintptr_t kRxFifo0 = 0x1B0;    // RIR RDTR RDLR RDHR
inline constexpr std::uintptr_t kFmr = 0x200;
inline constexpr std::uintptr_t kFm1r = 0x204;
inline constexpr std::uintptr_t kFs1r = 0x20C;
inline constexpr std::uintptr_t kFfa1r = 0x214;
inline constexpr std::uintptr_t kFa1r = 0x21C;
inline constexpr std::uintptr_t kFilter0 = 0x240;  // F0R1, F0R2
inline constexpr std::uint32_t kMcrInitRequest = 1U << 0U;
inline constexpr std::uint32_t kMcrSleep = 1U << 1U;
inline constexpr std::uint32_t kMsrInitAck = 1U << 0U;
inline constexpr std::uint32_t kTsrMailboxEmpty0 = 1U << 26U;
inline constexpr std::uint32_t kRf0rPending = 3U << 0U;
inline constexpr std::uint32_t kRf0rRelease = 1U << 5U;
inline constexpr std::uint32_t kIerFifo0Pending = 1U << 1U;
inline constexpr std::uint32_t kTirTransmitRequest = 1U << 0U;
inline constexpr std::uint32_t kFmrInit = 1U << 0U;
}  // namespace can

}  // namespace hil::stm32::chip
