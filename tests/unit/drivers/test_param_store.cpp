// Parameter store: round trip, highest sequence wins, power cut at every step of a save
// (and inside the erase), every single flipped bit of a record, other format versions,
// refusal while armed, unknown ids skipped.
#include <cstdint>
#include <cstring>
#include <vector>

#include "check.hpp"
#include "drivers/fake/power_cut_flash.hpp"
#include "drivers/param_store.hpp"
#include "core/crc.hpp"
#include <cstdio>

using namespace runbot::drivers;
using fake::PowerCutFlash;

namespace {

// Records what a load applied, so a test can compare against a whole set.
struct RecordingSink : ParamSink {
  std::vector<ParamPair> got;
  std::uint16_t refuse_id = 0xFFFFu;  // pretend this id is unknown to the firmware
  bool finished = false;
  bool apply(std::uint16_t id, std::uint32_t bits) override {
    if (id == refuse_id) return false;
    got.push_back({id, bits});
    return true;
  }
  void finish() override { finished = true; }
};

std::vector<ParamPair> make_set(std::uint32_t salt, int n) {
  std::vector<ParamPair> v;
  for (int i = 0; i < n; ++i) {
    float value = static_cast<float>(salt) * 10.0f + static_cast<float>(i) * 0.25f;
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    v.push_back({static_cast<std::uint16_t>(i), bits});
  }
  return v;
}

bool same(const std::vector<ParamPair>& a, const std::vector<ParamPair>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].id != b[i].id || a[i].value_bits != b[i].value_bits) return false;
  return true;
}

// A "boot": a fresh store object over the same flash, loading into a fresh sink.
LoadReport boot(PowerCutFlash& flash, RecordingSink& sink) {
  flash.power_on();
  ParamStore store(flash);
  return store.load(sink);
}

}  // namespace

TEST_CASE("param store: empty flash gives defaults and the visible flag") {
  PowerCutFlash flash;
  RecordingSink sink;
  const LoadReport r = boot(flash, sink);
  CHECK(r.defaults_in_use);
  CHECK(r.origin == LoadOrigin::defaults_no_record);
  CHECK_EQ(r.applied, 0);
  CHECK(sink.got.empty());
}

TEST_CASE("param store: save then load round trip, sequence grows, sectors alternate") {
  PowerCutFlash flash;
  ParamStore store(flash);
  const auto a = make_set(1, 40);
  const auto b = make_set(2, 40);
  REQUIRE(store.save(a.data(), a.size(), false) == SaveStatus::ok);
  RecordingSink s1;
  LoadReport r = boot(flash, s1);
  CHECK(!r.defaults_in_use);
  CHECK_EQ(r.sequence, 1u);
  CHECK(same(s1.got, a));
  CHECK(s1.finished);

  ParamStore store2(flash);
  RecordingSink ignore;
  store2.load(ignore);
  REQUIRE(store2.save(b.data(), b.size(), false) == SaveStatus::ok);
  RecordingSink s2;
  r = boot(flash, s2);
  CHECK_EQ(r.sequence, 2u);
  CHECK(same(s2.got, b));
  // Both sectors now hold a valid record: the older one is the previous set.
  CHECK_EQ(flash.read(0, 0), kParamRecordMagic);
  CHECK_EQ(flash.read(1, 0), kParamRecordMagic);
  CHECK_EQ(flash.read(0, 2), 1u);
  CHECK_EQ(flash.read(1, 2), 2u);
}

TEST_CASE("param store: refused while armed, nothing erased or written") {
  PowerCutFlash flash;
  ParamStore store(flash);
  const auto a = make_set(1, 10);
  REQUIRE(store.save(a.data(), a.size(), false) == SaveStatus::ok);
  const std::uint32_t erases = flash.erases();
  const std::uint32_t steps_before = flash.steps();
  const auto b = make_set(2, 10);
  CHECK(store.save(b.data(), b.size(), true) == SaveStatus::refused_motors_armed);
  CHECK_EQ(flash.erases(), erases);
  CHECK_EQ(flash.steps(), steps_before);
  RecordingSink s;
  boot(flash, s);
  CHECK(same(s.got, a));
}

TEST_CASE("param store: too many pairs refused before touching flash") {
  PowerCutFlash flash;
  ParamStore store(flash);
  std::vector<ParamPair> big(kParamMaxPairs + 1, ParamPair{1, 2});
  CHECK(store.save(big.data(), big.size(), false) == SaveStatus::too_many_pairs);
  CHECK_EQ(flash.erases(), 0u);
}

TEST_CASE("param store: unknown ids skipped, counted; missing ids untouched") {
  PowerCutFlash flash;
  ParamStore store(flash);
  const auto a = make_set(3, 12);
  REQUIRE(store.save(a.data(), a.size(), false) == SaveStatus::ok);
  RecordingSink s;
  s.refuse_id = 5;
  const LoadReport r = boot(flash, s);
  CHECK_EQ(r.applied, 11);
  CHECK_EQ(r.skipped, 1);
  CHECK_EQ(s.got.size(), 11u);
}

// The heart of issue 5's storage test: for every step k of a save (1 erase + every word
// program), cut the power inside step k; the next boot must load exactly the old set or
// exactly the new set. Three starting states: flash with one old record, with two (the
// save then overwrites the older), and empty (then: defaults or the new set).
TEST_CASE("param store: power cut at every step of a save never mixes or corrupts") {
  const int n = 40;
  const std::uint32_t steps_per_save = 1u + ParamStore::record_words(n);
  int loads_old = 0, loads_new = 0, loads_defaults = 0, cases = 0;
  for (int start = 0; start < 3; ++start) {
    for (std::uint32_t k = 1; k <= steps_per_save + 1; ++k) {
      for (std::uint32_t seed = 1; seed <= 3; ++seed) {
        for (int mode = 0; mode < 2; ++mode) {
          PowerCutFlash flash;
          std::vector<ParamPair> old_set;
          {
            ParamStore prep(flash);
            if (start >= 1) {
              const auto first = make_set(10, n);
              REQUIRE(prep.save(first.data(), first.size(), false) == SaveStatus::ok);
              old_set = first;
            }
            if (start == 2) {
              const auto second = make_set(11, n);
              REQUIRE(prep.save(second.data(), second.size(), false) == SaveStatus::ok);
              old_set = second;
            }
          }
          const auto new_set = make_set(20 + k, n);
          {
            ParamStore writer(flash);
            RecordingSink boot_sink;
            writer.load(boot_sink);
            flash.cut_at_step(k, seed * 7919u + k,
                              mode == 0 ? PowerCutFlash::TornErase::prefix
                                        : PowerCutFlash::TornErase::garbage);
            const SaveStatus st = writer.save(new_set.data(), new_set.size(), false);
            if (k <= steps_per_save) {
              CHECK(st == SaveStatus::flash_error);
            } else {
              CHECK(st == SaveStatus::ok);
            }
          }
          RecordingSink s;
          const LoadReport r = boot(flash, s);
          ++cases;
          const bool is_old = !old_set.empty() && same(s.got, old_set);
          const bool is_new = same(s.got, new_set);
          if (r.defaults_in_use) {
            CHECK(s.got.empty());
            CHECK(old_set.empty());  // with an old record present, defaults would be a loss
            ++loads_defaults;
          } else {
            CHECK(is_old || is_new);
            if (is_old) ++loads_old;
            if (is_new) ++loads_new;
          }
          // A completed save is always what the next boot sees.
          if (k > steps_per_save) CHECK(is_new);
          // After the cut, the board saves again and that set wins.
          ParamStore again(flash);
          RecordingSink tmp;
          again.load(tmp);
          const auto third = make_set(99, n);
          REQUIRE(again.save(third.data(), third.size(), false) == SaveStatus::ok);
          RecordingSink s3;
          boot(flash, s3);
          CHECK(same(s3.got, third));
        }
      }
    }
  }
  CHECK_GT(loads_old, 0);
  CHECK_GT(loads_new, 0);
  CHECK_GT(loads_defaults, 0);
  std::printf("  power-cut cases %d: old %d, new %d, defaults %d\n", cases, loads_old, loads_new,
              loads_defaults);
}

TEST_CASE("param store: a flipped bit anywhere in the newest record is detected") {
  const int n = 24;
  const auto old_set = make_set(1, n);
  const auto new_set = make_set(2, n);
  const std::uint32_t words = ParamStore::record_words(n);
  int detected = 0;
  for (std::uint32_t w = 0; w < words; ++w) {
    for (int bit = 0; bit < 32; ++bit) {
      PowerCutFlash flash;
      {
        ParamStore st(flash);
        REQUIRE(st.save(old_set.data(), old_set.size(), false) == SaveStatus::ok);
        REQUIRE(st.save(new_set.data(), new_set.size(), false) == SaveStatus::ok);
      }
      flash.cell(1, w) ^= (1u << bit);  // the newest record is in sector 1
      RecordingSink s;
      const LoadReport r = boot(flash, s);
      // The corrupted record must not be used: the older complete set is loaded instead.
      CHECK(!r.defaults_in_use);
      CHECK(same(s.got, old_set));
      CHECK_EQ(r.sequence, 1u);
      if (same(s.got, old_set)) ++detected;
    }
  }
  CHECK_EQ(detected, static_cast<int>(words * 32));
}

TEST_CASE("param store: a record of another format version is ignored with the flag set") {
  PowerCutFlash flash;
  const auto a = make_set(5, 16);
  {
    ParamStore older_firmware(flash, false, kParamFormatVersion);
    REQUIRE(older_firmware.save(a.data(), a.size(), false) == SaveStatus::ok);
  }
  flash.power_on();
  ParamStore newer_firmware(flash, false, kParamFormatVersion + 1u);
  RecordingSink s;
  const LoadReport r = newer_firmware.load(s);
  CHECK(r.defaults_in_use);
  CHECK(r.origin == LoadOrigin::defaults_other_format);
  CHECK_EQ(r.other_format_version, kParamFormatVersion);
  CHECK(s.got.empty());
  // The newer firmware saves its own record; then it loads it (the old one is left alone
  // or overwritten, never mixed in).
  const auto b = make_set(6, 16);
  REQUIRE(newer_firmware.save(b.data(), b.size(), false) == SaveStatus::ok);
  RecordingSink s2;
  ParamStore reboot(flash, false, kParamFormatVersion + 1u);
  const LoadReport r2 = reboot.load(s2);
  CHECK(!r2.defaults_in_use);
  CHECK(same(s2.got, b));
}

TEST_CASE("param store: sequence numbers compare across the 2^32 wrap") {
  PowerCutFlash flash;
  const auto a = make_set(7, 4);
  {
    ParamStore st(flash);
    REQUIRE(st.save(a.data(), a.size(), false) == SaveStatus::ok);
  }
  // Re-seal sector 0's record with sequence 0xFFFFFFFF (new CRC), as if after 2^32 - 1 saves.
  const std::uint32_t crc_at = kParamHeaderWords + 2u * 4u;
  flash.cell(0, 2) = 0xFFFFFFFFu;
  std::uint32_t state = runbot::core::crc32_begin(kParamFormatVersion);
  for (std::uint32_t w = 0; w < crc_at; ++w) {
    const std::uint32_t v = flash.cell(0, w);
    const std::uint8_t b[4] = {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8),
                               static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 24)};
    state = runbot::core::crc32_update(state, b, 4);
  }
  flash.cell(0, crc_at) = runbot::core::crc32_finish(state);
  ParamStore st(flash);
  RecordingSink s;
  REQUIRE(!st.load(s).defaults_in_use);
  CHECK_EQ(st.last_load().sequence, 0xFFFFFFFFu);
  const auto b = make_set(8, 4);
  REQUIRE(st.save(b.data(), b.size(), false) == SaveStatus::ok);  // sequence wraps to 0
  RecordingSink s2;
  const LoadReport r = boot(flash, s2);
  CHECK_EQ(r.sequence, 0u);
  CHECK(same(s2.got, b));
}
