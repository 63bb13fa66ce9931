// The parameter store with the real parameter table: a changed ParamSet survives a save
// and a boot, unknown ids are skipped, missing ids keep their defaults, refused values
// keep their defaults, cross-rule pairs load in any order.
#include <cstdint>
#include <cstring>
#include <vector>

#include "check.hpp"
#include "core/parameters.hpp"
#include "drivers/fake/power_cut_flash.hpp"
#include "drivers/param_set_store.hpp"

using namespace runbot;
using namespace runbot::drivers;

namespace {
std::uint32_t bits(float f) {
  std::uint32_t b = 0;
  std::memcpy(&b, &f, sizeof b);
  return b;
}
}  // namespace

TEST_CASE("param set: save a changed set, boot, get it back; the flag clears") {
  fake::PowerCutFlash flash;
  ParamStore store(flash);
  core::ParamSet set;
  const LoadReport first = load_param_set(store, set);
  CHECK(first.defaults_in_use);
  REQUIRE(set.set(core::ParamId::boom_length_m, 1.25f, false) == core::SetStatus::ok);
  REQUIRE(set.set(core::ParamId::hip_theta_es_deg, 120.0f, false) == core::SetStatus::ok);
  REQUIRE(save_param_set(store, set, false) == SaveStatus::ok);
  CHECK(save_param_set(store, set, true) == SaveStatus::refused_motors_armed);

  ParamStore after_boot(flash);
  core::ParamSet loaded;
  const LoadReport r = load_param_set(after_boot, loaded);
  CHECK(!r.defaults_in_use);
  CHECK_EQ(r.applied, core::kParamCount);
  CHECK_EQ(r.skipped, 0);
  CHECK_EQ(loaded.get(core::ParamId::boom_length_m), 1.25f);
  CHECK_EQ(loaded.get(core::ParamId::hip_theta_es_deg), 120.0f);
  for (int i = 0; i < core::kParamCount; ++i) CHECK_EQ(loaded.values()[i], set.values()[i]);
}

TEST_CASE("param set: an older set (fewer ids) and a newer one (unknown ids) both load") {
  fake::PowerCutFlash flash;
  ParamStore store(flash);
  const auto unknown = static_cast<std::uint16_t>(core::kParamCount + 5);
  const ParamPair pairs[] = {
      {static_cast<std::uint16_t>(core::ParamId::boom_length_m), bits(2.0f)},
      {unknown, bits(1.0f)},  // a parameter of a newer firmware
      {static_cast<std::uint16_t>(core::ParamId::boom_counts_per_rev), bits(1e9f)},  // out of range
  };
  REQUIRE(store.save(pairs, 3, false) == SaveStatus::ok);
  core::ParamSet loaded;
  ParamStore boot(flash);
  const LoadReport r = load_param_set(boot, loaded);
  CHECK(!r.defaults_in_use);
  CHECK_EQ(r.applied, 1);
  CHECK_EQ(r.skipped, 2);
  CHECK_EQ(loaded.get(core::ParamId::boom_length_m), 2.0f);
  const core::ParamSet defaults;
  CHECK_EQ(loaded.get(core::ParamId::boom_counts_per_rev), defaults.get(core::ParamId::boom_counts_per_rev));
  CHECK_EQ(loaded.get(core::ParamId::hip_theta_es_deg), defaults.get(core::ParamId::hip_theta_es_deg));
}

TEST_CASE("param set: pairs that only fit together load in any order (cross rules)") {
  // Theta_FS < Theta_ES (hip): moving both up past the old Theta_ES needs ES first; the
  // record has FS first, so FS is refused at first and retried after ES is in.
  fake::PowerCutFlash flash;
  ParamStore store(flash);
  const ParamPair pairs[] = {
      {static_cast<std::uint16_t>(core::ParamId::hip_theta_fs_deg), bits(115.0f)},
      {static_cast<std::uint16_t>(core::ParamId::hip_theta_es_deg), bits(140.0f)},
  };
  REQUIRE(store.save(pairs, 2, false) == SaveStatus::ok);
  core::ParamSet loaded;
  ParamStore boot(flash);
  const LoadReport r = load_param_set(boot, loaded);
  CHECK_EQ(r.skipped, 0);
  CHECK_EQ(loaded.get(core::ParamId::hip_theta_es_deg), 140.0f);
  CHECK_EQ(loaded.get(core::ParamId::hip_theta_fs_deg), 115.0f);
}
