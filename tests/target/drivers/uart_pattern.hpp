// The byte stream the UART target test receives (and echoes): kLines lines of kLine,
// then the terminator. CMakeLists.txt writes the same bytes into the QEMU input file.
#pragma once

#include <cstdint>

namespace uart_pattern {
inline constexpr char kLine[] = "RunBot-UART-0123456789-abcdefghijklmnopqrstuvwxyz\n";
inline constexpr std::uint32_t kLineBytes = sizeof(kLine) - 1;  // 51
inline constexpr std::uint32_t kLines = 80;
inline constexpr std::uint32_t kTotal = kLineBytes * kLines;     // 4080 bytes
inline constexpr char kTerminator = '#';
inline constexpr char expected(std::uint32_t i) { return kLine[i % kLineBytes]; }
}  // namespace uart_pattern
