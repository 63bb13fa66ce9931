// The parameter store (issue 5 item 7): (id, value) pairs in two flash sectors.
//
// A record, at word 0 of a sector:
//   magic 'RBPS' | format version | sequence | pair count n |
//   n x (id | ~id << 16, value bits) | CRC-32 | commit word
// The CRC (core/crc.hpp) covers everything before it and is seeded with the format
// version, so a record of another layout never validates as this one. The commit word is
// programmed last: a record is valid only when it was written whole. A save goes to the
// sector that does NOT hold the newest valid record (erase, program, commit), so a power
// cut at any step leaves the previous record intact: the next boot loads the complete old
// set or the complete new set. The highest valid sequence number wins.
//
// No valid record: nothing is applied and defaults_in_use is set. A record of another
// format version is ignored (not migrated: there is no older layout yet) with the flag set
// and the version reported. Pairs let a newer firmware load an older set: unknown ids are
// skipped (the sink refuses them), missing ids keep their defaults.
// Erase/program stall the CPU (and so the control tick): refused while the motors are armed.
// Wear: every save erases one sector, alternately; at the datasheet's 10 000 cycles per
// sector that is ~20 000 saves. The store saves only when asked (never periodically).
#pragma once

#include <cstddef>
#include <cstdint>

#include "drivers/flash.hpp"

namespace runbot::drivers {

inline constexpr std::uint32_t kParamFormatVersion = 1u;
inline constexpr std::uint32_t kParamRecordMagic = 0x53504252u;  // "RBPS" little-endian
inline constexpr std::uint32_t kParamCommitWord = 0x600DC0DEu;
inline constexpr std::uint32_t kParamHeaderWords = 4u;
inline constexpr std::uint32_t kParamMaxPairs = 512u;

struct ParamPair {
  std::uint16_t id;
  std::uint32_t value_bits;  // the float's bits (core::ParamSet values)
};

// Receives the pairs of a validated record (after the whole record checked out).
class ParamSink {
 public:
  virtual bool apply(std::uint16_t id, std::uint32_t value_bits) = 0;  // false = skipped
  virtual void finish() {}

 protected:
  ~ParamSink() = default;
};

enum class LoadOrigin : std::uint8_t {
  flash_record = 0,           // a valid record was applied
  defaults_no_record = 1,     // empty or only invalid/torn records
  defaults_other_format = 2,  // the only complete record has another format version
};

struct LoadReport {
  bool defaults_in_use = true;  // the visible flag: nothing was loaded
  bool ram_backed = false;      // the store lives in RAM (QEMU): lost at power-off
  LoadOrigin origin = LoadOrigin::defaults_no_record;
  std::uint32_t sequence = 0;
  std::uint32_t other_format_version = 0;  // nonzero: a record of this version was ignored
  std::uint16_t applied = 0;
  std::uint16_t skipped = 0;
  std::uint8_t invalid_sectors = 0;  // sectors with a started but invalid record
};

enum class SaveStatus : std::uint8_t {
  ok = 0,
  refused_motors_armed = 1,  // nothing was erased or written
  too_many_pairs = 2,        // nothing was erased or written
  flash_error = 3,           // see last_flash_status(); the previous record is intact
};

const char* save_status_name(SaveStatus s);
const char* load_origin_name(LoadOrigin o);

class ParamStore {
 public:
  explicit ParamStore(Flash& flash, bool ram_backed = false,
                      std::uint32_t format_version = kParamFormatVersion);

  // Finds the newest valid record and hands its pairs to the sink.
  LoadReport load(ParamSink& sink);

  SaveStatus save(const ParamPair* pairs, std::size_t count, bool motors_armed);

  FlashStatus last_flash_status() const { return last_flash_status_; }
  const LoadReport& last_load() const { return report_; }
  std::uint32_t saves() const { return saves_; }

  // Words a record of n pairs occupies (header, pairs, CRC, commit).
  static constexpr std::uint32_t record_words(std::uint32_t n) {
    return kParamHeaderWords + 2u * n + 2u;
  }

 private:
  struct Scan {
    bool valid = false;
    bool started = false;       // not an erased sector
    std::uint32_t version = 0;  // format version of a complete record (valid or not ours)
    bool other_version = false;
    std::uint32_t sequence = 0;
    std::uint32_t count = 0;
  };
  Scan scan(unsigned sector) const;
  void rescan();

  Flash& flash_;
  bool ram_backed_;
  std::uint32_t format_version_;
  int newest_sector_ = -1;
  std::uint32_t newest_sequence_ = 0;
  FlashStatus last_flash_status_ = FlashStatus::ok;
  LoadReport report_{};
  std::uint32_t saves_ = 0;
};

}  // namespace runbot::drivers
