// Any baud rate on Linux: termios2 with BOTHER. Kept in its own file because
// <asm/termbits.h> and <termios.h> cannot be included together.
#include <cstddef>

#if defined(__linux__)
#include <asm/termbits.h>
#include <sys/ioctl.h>
#endif

namespace runbot::link {

bool set_custom_baud(int fd, int baud) {
#if defined(__linux__)
  struct termios2 t {};
  if (::ioctl(fd, TCGETS2, &t) != 0) return false;
  t.c_cflag &= ~static_cast<unsigned>(CBAUD);
  t.c_cflag |= BOTHER;
  t.c_ispeed = static_cast<unsigned>(baud);
  t.c_ospeed = static_cast<unsigned>(baud);
  return ::ioctl(fd, TCSETS2, &t) == 0;
#else
  (void)fd;
  (void)baud;
  return false;
#endif
}

}  // namespace runbot::link
