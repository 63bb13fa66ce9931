// The few C library symbols GCC emits calls to even in freestanding code (struct copies,
// zero-initialisation), and the C++ ABI hooks a no-exception, no-heap image still needs.
// No newlib is linked: an accidental malloc or printf fails at link time, by design.
#include <cstddef>
#include <cstdint>

extern "C" {

void* memcpy(void* dst, const void* src, std::size_t n) {
  auto* d = static_cast<unsigned char*>(dst);
  const auto* s = static_cast<const unsigned char*>(src);
  while (n--) *d++ = *s++;
  return dst;
}

void* memmove(void* dst, const void* src, std::size_t n) {
  auto* d = static_cast<unsigned char*>(dst);
  const auto* s = static_cast<const unsigned char*>(src);
  if (d < s) {
    while (n--) *d++ = *s++;
  } else if (d > s) {
    d += n;
    s += n;
    while (n--) *--d = *--s;
  }
  return dst;
}

void* memset(void* dst, int value, std::size_t n) {
  auto* d = static_cast<unsigned char*>(dst);
  while (n--) *d++ = static_cast<unsigned char>(value);
  return dst;
}

int memcmp(const void* a, const void* b, std::size_t n) {
  const auto* x = static_cast<const unsigned char*>(a);
  const auto* y = static_cast<const unsigned char*>(b);
  for (; n != 0; --n, ++x, ++y) {
    if (*x != *y) return *x < *y ? -1 : 1;
  }
  return 0;
}

std::size_t strlen(const char* s) {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}

int strcmp(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return static_cast<unsigned char>(*a) - static_cast<unsigned char>(*b);
}

// A pure virtual call or a failed assertion in firmware: stop where a debugger sees it
// (the watchdog resets a running robot).
void __cxa_pure_virtual() {
  for (;;) {
  }
}

void abort() {
  for (;;) {
  }
}

// Static objects with destructors register nothing: firmware never exits.
void* __dso_handle = nullptr;

}  // extern "C"

extern "C" int atexit(void (*)()) { return 0; }  // -fno-use-cxa-atexit: never runs
