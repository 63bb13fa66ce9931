// Parameter store record logic over any drivers::Flash (see drivers/param_store.hpp).
#include "drivers/param_store.hpp"

#include "core/crc.hpp"

namespace runbot::drivers {

namespace {

std::uint32_t crc_word(std::uint32_t state, std::uint32_t w) {
  const std::uint8_t b[4] = {static_cast<std::uint8_t>(w), static_cast<std::uint8_t>(w >> 8),
                             static_cast<std::uint8_t>(w >> 16), static_cast<std::uint8_t>(w >> 24)};
  return core::crc32_update(state, b, 4);
}

std::uint32_t pair_id_word(std::uint16_t id) {
  return static_cast<std::uint32_t>(id) | (static_cast<std::uint32_t>(static_cast<std::uint16_t>(~id)) << 16);
}

// Sequence numbers compare as serial numbers, so the wrap at 2^32 keeps the order.
bool newer(std::uint32_t a, std::uint32_t b) { return static_cast<std::int32_t>(a - b) > 0; }

}  // namespace

const char* flash_status_name(FlashStatus s) {
  switch (s) {
    case FlashStatus::ok: return "ok";
    case FlashStatus::out_of_range: return "out_of_range";
    case FlashStatus::not_erased: return "not_erased";
    case FlashStatus::timeout: return "timeout";
    case FlashStatus::hardware_error: return "hardware_error";
    case FlashStatus::verify_failed: return "verify_failed";
    case FlashStatus::power_lost: return "power_lost";
  }
  return "?";
}

const char* save_status_name(SaveStatus s) {
  switch (s) {
    case SaveStatus::ok: return "ok";
    case SaveStatus::refused_motors_armed: return "refused_motors_armed";
    case SaveStatus::too_many_pairs: return "too_many_pairs";
    case SaveStatus::flash_error: return "flash_error";
  }
  return "?";
}

const char* load_origin_name(LoadOrigin o) {
  switch (o) {
    case LoadOrigin::flash_record: return "flash_record";
    case LoadOrigin::defaults_no_record: return "defaults_no_record";
    case LoadOrigin::defaults_other_format: return "defaults_other_format";
  }
  return "?";
}

ParamStore::ParamStore(Flash& flash, bool ram_backed, std::uint32_t format_version)
    : flash_(flash), ram_backed_(ram_backed), format_version_(format_version) {}

ParamStore::Scan ParamStore::scan(unsigned sector) const {
  Scan r;
  const std::uint32_t magic = flash_.read(sector, 0);
  if (magic == kFlashErased) return r;  // empty sector
  r.started = true;
  if (magic != kParamRecordMagic) return r;
  const std::uint32_t version = flash_.read(sector, 1);
  const std::uint32_t sequence = flash_.read(sector, 2);
  const std::uint32_t n = flash_.read(sector, 3);
  if (n > kParamMaxPairs || record_words(n) > flash_.sector_words()) return r;
  const std::uint32_t crc_at = kParamHeaderWords + 2u * n;
  if (flash_.read(sector, crc_at + 1u) != kParamCommitWord) return r;  // torn: never committed
  std::uint32_t state = core::crc32_begin(version);
  for (std::uint32_t w = 0; w < crc_at; ++w) state = crc_word(state, flash_.read(sector, w));
  if (core::crc32_finish(state) != flash_.read(sector, crc_at)) return r;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t idw = flash_.read(sector, kParamHeaderWords + 2u * i);
    if (pair_id_word(static_cast<std::uint16_t>(idw)) != idw) return r;
  }
  r.version = version;
  r.sequence = sequence;
  r.count = n;
  if (version != format_version_) {
    r.other_version = true;
    return r;
  }
  r.valid = true;
  return r;
}

void ParamStore::rescan() {
  newest_sector_ = -1;
  newest_sequence_ = 0;
  report_ = LoadReport{};
  report_.ram_backed = ram_backed_;
  for (unsigned s = 0; s < flash_.sector_count(); ++s) {
    const Scan r = scan(s);
    if (r.valid) {
      if (newest_sector_ < 0 || newer(r.sequence, newest_sequence_)) {
        newest_sector_ = static_cast<int>(s);
        newest_sequence_ = r.sequence;
      }
    } else if (r.other_version) {
      report_.other_format_version = r.version;
    } else if (r.started) {
      ++report_.invalid_sectors;
    }
  }
  if (newest_sector_ >= 0) {
    report_.defaults_in_use = false;
    report_.origin = LoadOrigin::flash_record;
    report_.sequence = newest_sequence_;
  } else {
    report_.defaults_in_use = true;
    report_.origin = report_.other_format_version != 0 ? LoadOrigin::defaults_other_format
                                                       : LoadOrigin::defaults_no_record;
  }
}

LoadReport ParamStore::load(ParamSink& sink) {
  rescan();
  if (newest_sector_ >= 0) {
    const auto s = static_cast<unsigned>(newest_sector_);
    const std::uint32_t n = flash_.read(s, 3);
    for (std::uint32_t i = 0; i < n; ++i) {
      const auto id = static_cast<std::uint16_t>(flash_.read(s, kParamHeaderWords + 2u * i));
      const std::uint32_t bits = flash_.read(s, kParamHeaderWords + 2u * i + 1u);
      if (sink.apply(id, bits)) {
        ++report_.applied;
      } else {
        ++report_.skipped;
      }
    }
    sink.finish();
  }
  return report_;
}

SaveStatus ParamStore::save(const ParamPair* pairs, std::size_t count, bool motors_armed) {
  if (motors_armed) return SaveStatus::refused_motors_armed;
  if (count > kParamMaxPairs || record_words(static_cast<std::uint32_t>(count)) > flash_.sector_words())
    return SaveStatus::too_many_pairs;
  const LoadReport kept = report_;
  rescan();
  report_ = kept;  // the last load's report stays what the last load saw

  const unsigned sectors = flash_.sector_count();
  const unsigned target =
      newest_sector_ < 0 ? 0u : (static_cast<unsigned>(newest_sector_) + 1u) % sectors;
  const std::uint32_t sequence = newest_sector_ < 0 ? 1u : newest_sequence_ + 1u;
  const auto n = static_cast<std::uint32_t>(count);

  auto fail = [&](FlashStatus st) {
    last_flash_status_ = st;
    return SaveStatus::flash_error;
  };
  FlashStatus st = flash_.erase(target);
  if (st != FlashStatus::ok) return fail(st);
  for (std::uint32_t w = 0; w < record_words(n); ++w) {
    if (flash_.read(target, w) != kFlashErased) return fail(FlashStatus::verify_failed);
  }

  std::uint32_t word = 0;
  std::uint32_t state = core::crc32_begin(format_version_);
  auto put = [&](std::uint32_t value) {
    FlashStatus s = flash_.program(target, word, value);
    if (s == FlashStatus::ok && flash_.read(target, word) != value) s = FlashStatus::verify_failed;
    ++word;
    return s;
  };
  auto put_crc = [&](std::uint32_t value) {
    state = crc_word(state, value);
    return put(value);
  };
  const std::uint32_t header[kParamHeaderWords] = {kParamRecordMagic, format_version_, sequence, n};
  for (std::uint32_t h : header) {
    if ((st = put_crc(h)) != FlashStatus::ok) return fail(st);
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    if ((st = put_crc(pair_id_word(pairs[i].id))) != FlashStatus::ok) return fail(st);
    if ((st = put_crc(pairs[i].value_bits)) != FlashStatus::ok) return fail(st);
  }
  if ((st = put(core::crc32_finish(state))) != FlashStatus::ok) return fail(st);
  if ((st = put(kParamCommitWord)) != FlashStatus::ok) return fail(st);  // last: now valid

  newest_sector_ = static_cast<int>(target);
  newest_sequence_ = sequence;
  last_flash_status_ = FlashStatus::ok;
  ++saves_;
  return SaveStatus::ok;
}

}  // namespace runbot::drivers
