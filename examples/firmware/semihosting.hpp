#pragma once
// Output through Arm semihosting (the debugger or QEMU prints what the target writes):
// no UART driver, no printf (newlib's printf would pull in malloc), just a line buffer.
#include <cstdint>
#include <cstring>

namespace pardyn_fw {
namespace semihosting {

// Arm semihosting operations (Arm "Semihosting for AArch32 and AArch64", Sec. 6).
constexpr int kWrite0 = 0x04;                       // SYS_WRITE0: print a NUL-terminated string
constexpr int kExit = 0x18;                         // SYS_EXIT (angel_SWIreason_ReportException)
constexpr int kApplicationExit = 0x20026;           // ADP_Stopped_ApplicationExit: exit status 0
constexpr int kRunTimeErrorUnknown = 0x20023;       // ADP_Stopped_RunTimeErrorUnknown: status 1

inline int call(int op, const void* arg) noexcept {
  register int r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void write(const char* s) noexcept { (void)call(kWrite0, s); }

[[noreturn]] inline void exit(bool success) noexcept {
  (void)call(kExit, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(success ? kApplicationExit
                                                                                      : kRunTimeErrorUnknown)));
  for (;;) {
  }
}

// One output line, built in place and written with a single semihosting call.
class Line {
 public:
  Line& str(const char* s) noexcept {
    while (*s && n_ < kSize - 2) buf_[n_++] = *s++;
    return *this;
  }
  Line& i32(std::int32_t v) noexcept {
    char tmp[12];
    int k = 0;
    std::uint32_t u = v < 0 ? 0u - static_cast<std::uint32_t>(v) : static_cast<std::uint32_t>(v);
    do { tmp[k++] = static_cast<char>('0' + u % 10u); u /= 10u; } while (u != 0u);
    if (v < 0) tmp[k++] = '-';
    while (k > 0 && n_ < kSize - 2) buf_[n_++] = tmp[--k];
    return *this;
  }
  Line& hex(std::uint64_t v, int digits) noexcept {
    for (int d = digits - 1; d >= 0 && n_ < kSize - 2; --d)
      buf_[n_++] = "0123456789abcdef"[(v >> (4 * d)) & 0xFu];
    return *this;
  }
  // The exact IEEE-754 bits of a float (8 hex digits) or double (16 hex digits).
  Line& bits(float x) noexcept { std::uint32_t b; std::memcpy(&b, &x, sizeof b); return hex(b, 8); }
  Line& bits(double x) noexcept { std::uint64_t b; std::memcpy(&b, &x, sizeof b); return hex(b, 16); }
  Line& sp() noexcept { return str(" "); }
  void end() noexcept {
    buf_[n_++] = '\n';
    buf_[n_] = '\0';
    write(buf_);
    n_ = 0;
  }

 private:
  static constexpr int kSize = 160;
  char buf_[kSize];
  int n_ = 0;
};

}  // namespace semihosting
}  // namespace pardyn_fw
