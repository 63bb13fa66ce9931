// A byte pipe to the firmware: a serial device (termios, any baud), a pty (the same code,
// the baud is ignored by the kernel) or tcp:HOST:PORT (QEMU's chardev, TCP_NODELAY on).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace runbot::link {

class Transport {
 public:
  Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;
  ~Transport();

  // Opens PORT ("/dev/ttyUSB0", "/dev/pts/3", "tcp:127.0.0.1:5555"). On failure returns
  // false and error() says why.
  bool open(const std::string& port, int baud);
  // Takes an already open descriptor (a socketpair end in tests). Sets it non-blocking.
  void adopt(int fd, const std::string& description);
  void close();
  bool is_open() const { return fd_ >= 0; }

  // Writes everything (waits while the kernel buffer is full, up to timeout_ms).
  bool write_all(const std::uint8_t* data, std::size_t len, int timeout_ms = 1000);
  // Waits up to timeout_ms for bytes; returns count (0 on timeout), -1 on error/EOF.
  long read_some(std::uint8_t* buf, std::size_t cap, int timeout_ms);

  const std::string& error() const { return error_; }
  const std::string& description() const { return description_; }

 private:
  bool open_tcp(const std::string& host, const std::string& port);
  bool open_serial(const std::string& path, int baud);

  int fd_ = -1;
  std::string error_;
  std::string description_;
};

// serial_baud_linux.cpp: a rate outside the Bxxx table (termios2 / BOTHER on Linux).
bool set_custom_baud(int fd, int baud);

}  // namespace runbot::link
