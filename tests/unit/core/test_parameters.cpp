// The parameter table and ParamSet validation: every parameter, every refusal reason, and
// a refused set changes nothing.
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>

#include "check.hpp"
#include "core/parameters.hpp"

using namespace runbot::core;

namespace {
bool same_values(const ParamSet& a, const ParamSet& b) {
  return std::memcmp(a.values(), b.values(), sizeof(float) * static_cast<std::size_t>(kParamCount)) == 0;
}
// Checks that a refused set returns `expected` and leaves every value as it was.
void expect_refused(ParamSet& p, ParamId id, float value, bool armed, SetStatus expected, const char* what) {
  const ParamSet before = p;
  const SetStatus got = p.set(id, value, armed);
  if (got != expected) {
    runbot::check::record_failure(__FILE__, __LINE__,
                                  std::string(param_info(id).name) + " " + what + ": got '" +
                                      set_status_name(got) + "', expected '" + set_status_name(expected) + "'");
  }
  CHECK(same_values(before, p));
}
}  // namespace

TEST_CASE("table: unique dotted names, id = row, find_param round-trips, defaults valid") {
  std::set<std::string> names;
  for (int i = 0; i < kParamCount; ++i) {
    const ParamInfo& info = kParamTable[i];
    CHECK_EQ(static_cast<int>(info.id), i);
    CHECK(names.insert(info.name).second);
    CHECK(std::strchr(info.name, '.') != nullptr);
    const ParamInfo* found = find_param(info.name);
    REQUIRE(found != nullptr);
    CHECK_EQ(found, &info);
    CHECK_EQ(&param_info(info.id), &info);
    CHECK(info.min < info.max);
    CHECK(info.help != nullptr && std::strlen(info.help) > 0);
  }
  CHECK(find_param("no.such.parameter") == nullptr);
  CHECK(find_param("hip.theta_es") == nullptr);  // a prefix is not a match
  CHECK(find_param(nullptr) == nullptr);
}

TEST_CASE("table: the thesis's defaults and the G_M,hip cap") {
  const ParamSet p;
  CHECK_EQ(p.get(ParamId::hip_theta_fs_deg), 85.0f);
  CHECK_EQ(p.get(ParamId::knee_theta_fs_deg), 110.0f);
  CHECK_EQ(p.get(ParamId::knee_theta_es_deg), 175.0f);
  CHECK_EQ(p.get(ParamId::weight_w_sm), 30.0f);
  CHECK_EQ(p.get(ParamId::weight_w_am), 15.0f);
  CHECK_EQ(p.get(ParamId::weight_w_gm), 10.0f);
  CHECK_EQ(p.get(ParamId::motor_theta_m), 1.0f);
  CHECK_EQ(p.get(ParamId::motor_amplifier_m), 3.0f);
  CHECK_NEAR(p.get(ParamId::motor_tau_s), 0.010, 1e-9);
  CHECK_NEAR(p.get(ParamId::knee_gain_ratio), 0.9, 1e-7);
  CHECK_EQ(param_info(ParamId::hip_gain).max, 3.45f);
  ParamSet q;
  CHECK(q.set(ParamId::hip_gain, 3.45f, true) == SetStatus::ok);
  expect_refused(q, ParamId::hip_gain, 3.46f, true, SetStatus::out_of_range, "above the 3.45 cap");
  CHECK(q.set("hip.theta_es_deg", 100.0f, true) == SetStatus::ok);
  CHECK_EQ(q.get(ParamId::hip_theta_es_deg), 100.0f);
  CHECK(q.set("no.such", 1.0f, false) == SetStatus::unknown_id);
}

TEST_CASE("every parameter: below min, above max, NaN, inf, fraction, not-live-while-armed") {
  ParamSet p;
  int not_live = 0, whole = 0;
  for (int i = 0; i < kParamCount; ++i) {
    const ParamInfo& info = kParamTable[i];
    const float span = info.max - info.min;
    expect_refused(p, info.id, info.min - 0.01f * span - 1e-3f, false, SetStatus::out_of_range, "below min");
    expect_refused(p, info.id, info.max + 0.01f * span + 1e-3f, false, SetStatus::out_of_range, "above max");
    expect_refused(p, info.id, std::numeric_limits<float>::quiet_NaN(), false, SetStatus::not_finite, "NaN");
    expect_refused(p, info.id, std::numeric_limits<float>::infinity(), false, SetStatus::not_finite, "+inf");
    expect_refused(p, info.id, -std::numeric_limits<float>::infinity(), false, SetStatus::not_finite, "-inf");
    if (info.type != ParamType::real) {
      ++whole;
      expect_refused(p, info.id, info.min + 0.5f, false, SetStatus::not_integer, "fraction");
    }
    if (!info.live) {
      ++not_live;
      expect_refused(p, info.id, info.default_value, true, SetStatus::not_live_while_armed, "armed");
    }
    // the limits themselves are accepted unless a cross rule forbids them; then nothing changes
    for (float v : {info.min, info.max}) {
      const ParamSet before = p;
      const SetStatus s = p.set(info.id, v, false);
      CHECK(s == SetStatus::ok || s == SetStatus::cross_rule);
      if (s == SetStatus::ok) {
        CHECK_EQ(p.get(info.id), v);
      } else {
        CHECK(same_values(before, p));
      }
      p.reset_to_defaults();
    }
    // a live parameter may change while armed
    if (info.live) CHECK(p.set(info.id, info.default_value, true) == SetStatus::ok);
  }
  CHECK_GT(not_live, 10);
  CHECK_GT(whole, 10);
  expect_refused(p, static_cast<ParamId>(kParamCount), 1.0f, false, SetStatus::unknown_id, "unknown id");
  expect_refused(p, static_cast<ParamId>(0xFFFF), 1.0f, false, SetStatus::unknown_id, "unknown id");
  CHECK_EQ(p.get(static_cast<ParamId>(0xFFFF)), 0.0f);
}

TEST_CASE("cross rules: flexor threshold stays below extensor threshold, eq.4.1 included") {
  ParamSet p;
  REQUIRE(p.set(ParamId::hip_theta_es_deg, 110.0f, false) == SetStatus::ok);  // thesis value
  expect_refused(p, ParamId::hip_theta_fs_deg, 115.0f, false, SetStatus::cross_rule, "fs above es");
  expect_refused(p, ParamId::hip_theta_es_deg, 80.0f, false, SetStatus::cross_rule, "es below fs");
  expect_refused(p, ParamId::knee_theta_fs_deg, 176.0f, false, SetStatus::cross_rule, "knee");
  expect_refused(p, ParamId::early_hip_theta_fs_deg, 116.0f, false, SetStatus::cross_rule, "early hip");
  expect_refused(p, ParamId::early_knee_theta_es_deg, 99.0f, false, SetStatus::cross_rule, "early knee");
  expect_refused(p, ParamId::learn_eta_min, 6.0f, false, SetStatus::cross_rule, "eta_min > eta_max");
  // eq.4.1: Theta_FS,h = 180 - Theta_ES,h, so Theta_ES,h must stay above 90
  CHECK(p.set(ParamId::hip_eq41_symmetric, 1.0f, false) == SetStatus::ok);
  CHECK_EQ(effective_param(p, ParamId::hip_theta_fs_deg), 70.0f);
  expect_refused(p, ParamId::hip_theta_es_deg, 89.0f, true, SetStatus::cross_rule, "eq.4.1 crossing");
  CHECK(p.set(ParamId::hip_theta_es_deg, 95.0f, true) == SetStatus::ok);
  CHECK_EQ(effective_param(p, ParamId::hip_theta_fs_deg), 85.0f);
  CHECK_EQ(cross_rule_broken(ParamSet{}.values()), 0);
}

TEST_CASE("dictionary hash is a compile-time constant over the table") {
  constexpr std::uint32_t h = param_dictionary_hash();
  static_assert(h != 0, "hash computed at compile time");
  CHECK_EQ(param_dictionary_hash(), h);
  // different rows hash differently (the hash covers names and numbers)
  using namespace param_hash_detail;
  CHECK_NE(fnv1a_str(2166136261u, "hip.theta_es_deg"), fnv1a_str(2166136261u, "hip.theta_fs_deg"));
  CHECK_NE(fnv1a_real(2166136261u, 3.45f), fnv1a_real(2166136261u, 3.44f));
}

TEST_CASE("set_status_name names every status") {
  for (int s = 0; s <= 6; ++s) {
    const char* n = set_status_name(static_cast<SetStatus>(s));
    CHECK(n != nullptr && std::strcmp(n, "unknown status") != 0);
  }
}
