#include "link/transport.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

namespace runbot::link {

namespace {

speed_t standard_speed(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 576000: return B576000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 1500000: return B1500000;
    case 2000000: return B2000000;
    default: return 0;
  }
}

}  // namespace

Transport::~Transport() { close(); }

void Transport::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void Transport::adopt(int fd, const std::string& description) {
  close();
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  fd_ = fd;
  description_ = description;
}

bool Transport::open(const std::string& port, int baud) {
  close();
  error_.clear();
  if (port.empty()) {
    error_ = "no port given (use --port DEVICE, a pty path, or tcp:HOST:PORT)";
    return false;
  }
  if (port.rfind("tcp:", 0) == 0) {
    const std::string rest = port.substr(4);
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 >= rest.size()) {
      error_ = "bad tcp port '" + port + "' (expected tcp:HOST:PORT)";
      return false;
    }
    return open_tcp(rest.substr(0, colon), rest.substr(colon + 1));
  }
  return open_serial(port, baud);
}

bool Transport::open_tcp(const std::string& host, const std::string& port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), port.c_str(), &hints, &res);
  if (rc != 0) {
    error_ = "cannot resolve " + host + ":" + port + ": " + ::gai_strerror(rc);
    return false;
  }
  for (addrinfo* a = res; a != nullptr; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (fd < 0) continue;
    if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
      // Without TCP_NODELAY every small request waits for Nagle: ~46 ms instead of ~3 ms.
      int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
      fd_ = fd;
      break;
    }
    error_ = "cannot connect to " + host + ":" + port + ": " + std::strerror(errno);
    ::close(fd);
  }
  ::freeaddrinfo(res);
  if (fd_ < 0) {
    if (error_.empty()) error_ = "cannot connect to " + host + ":" + port;
    return false;
  }
  description_ = "tcp " + host + ":" + port;
  return true;
}

bool Transport::open_serial(const std::string& path, int baud) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    error_ = "cannot open " + path + ": " + std::strerror(errno);
    return false;
  }
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    error_ = path + " is not a serial port or pty: " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  const speed_t sp = standard_speed(baud);
  if (sp != 0) {
    ::cfsetispeed(&t, sp);
    ::cfsetospeed(&t, sp);
  }
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    error_ = "cannot configure " + path + ": " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  if (sp == 0 && !set_custom_baud(fd, baud)) {
    error_ = "cannot set " + std::to_string(baud) + " baud on " + path;
    ::close(fd);
    return false;
  }
  ::tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  description_ = path + " @ " + std::to_string(baud);
  return true;
}

bool Transport::write_all(const std::uint8_t* data, std::size_t len, int timeout_ms) {
  std::size_t done = 0;
  while (done < len) {
    const ssize_t n = ::write(fd_, data + done, len - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      error_ = std::string("write failed: ") + std::strerror(errno);
      return false;
    }
    pollfd p{fd_, POLLOUT, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) {
      error_ = "write timed out";
      return false;
    }
  }
  return true;
}

long Transport::read_some(std::uint8_t* buf, std::size_t cap, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms < 0 ? 0 : timeout_ms);
  if (r < 0) {
    if (errno == EINTR) return 0;
    error_ = std::string("poll failed: ") + std::strerror(errno);
    return -1;
  }
  if (r == 0) return 0;
  const ssize_t n = ::read(fd_, buf, cap);
  if (n > 0) return static_cast<long>(n);
  if (n == 0) {
    error_ = "connection closed by the other end";
    return -1;
  }
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
  error_ = std::string("read failed: ") + std::strerror(errno);
  return -1;
}

}  // namespace runbot::link
