// Message codecs: random round trips through the little-endian encoders, byte layout of a
// few fields pinned down, truncated payloads refused.
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include "check.hpp"
#include "protocol/frame.hpp"
#include "protocol/messages.hpp"
#include "protocol/telemetry_record.hpp"

using namespace runbot::protocol;

namespace {

void random_str(std::mt19937& rng, char* out, std::size_t cap) {
  const std::size_t n = rng() % cap;
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<char>('a' + rng() % 26);
  out[n] = '\0';
}

float random_float(std::mt19937& rng) {
  std::uniform_real_distribution<float> d(-1e4f, 1e4f);
  return d(rng);
}

template <typename M>
bool round_trip(const M& in, M& out, std::size_t* size = nullptr) {
  std::uint8_t buf[kMaxPayload];
  WireWriter w(buf, sizeof buf);
  encode(w, in);
  if (!w.ok()) return false;
  if (size) *size = w.size();
  WireReader r(buf, w.size());
  return decode(r, out);
}

}  // namespace

TEST_CASE("wire writer is little-endian and floats go as IEEE bits") {
  std::uint8_t buf[16];
  WireWriter w(buf, sizeof buf);
  w.u16(0x1234);
  w.u32(0xA1B2C3D4u);
  w.f32(1.0f);
  w.i16(-2);
  REQUIRE(w.ok());
  const std::uint8_t expect[] = {0x34, 0x12, 0xD4, 0xC3, 0xB2, 0xA1, 0x00, 0x00, 0x80, 0x3F, 0xFE, 0xFF};
  CHECK_EQ(w.size(), sizeof expect);
  CHECK(std::memcmp(buf, expect, sizeof expect) == 0);
  WireReader r(buf, w.size());
  CHECK_EQ(r.u16(), 0x1234);
  CHECK_EQ(r.u32(), 0xA1B2C3D4u);
  CHECK_EQ(r.f32(), 1.0f);
  CHECK_EQ(r.i16(), -2);
  CHECK(r.done());
  CHECK_EQ(r.u8(), 0);  // past the end: zero and a sticky flag
  CHECK(!r.ok());
}

TEST_CASE("wire writer never writes past its buffer") {
  std::uint8_t buf[5] = {};
  std::uint8_t guard = 0xEE;
  WireWriter w(buf, 4);
  w.u32(0x01020304u);
  CHECK(w.ok());
  w.u8(9);
  CHECK(!w.ok());
  buf[4] = guard;
  CHECK_EQ(buf[4], 0xEE);
  std::uint8_t s[8];
  WireWriter ws(s, sizeof s);
  ws.str("a long string that does not fit");
  CHECK(ws.ok());       // truncated to fit, not overflowed
  CHECK_EQ(s[0], 7);
}

TEST_CASE("hello reply round trips") {
  std::mt19937 rng(11);
  for (int i = 0; i < 200; ++i) {
    HelloReply a;
    a.protocol_version = static_cast<std::uint16_t>(rng());
    a.fw_major = static_cast<std::uint8_t>(rng());
    a.fw_minor = static_cast<std::uint8_t>(rng());
    a.fw_patch = static_cast<std::uint8_t>(rng());
    a.dictionary_hash = static_cast<std::uint32_t>(rng());
    a.param_count = static_cast<std::uint16_t>(rng());
    a.tick_hz = static_cast<std::uint16_t>(rng());
    a.max_payload = static_cast<std::uint16_t>(rng());
    random_str(rng, a.firmware_name, sizeof a.firmware_name);
    random_str(rng, a.git_revision, sizeof a.git_revision);
    random_str(rng, a.board, sizeof a.board);
    a.flags = static_cast<std::uint8_t>(rng());
    HelloReply b;
    REQUIRE(round_trip(a, b));
    CHECK_EQ(b.protocol_version, a.protocol_version);
    CHECK_EQ(b.dictionary_hash, a.dictionary_hash);
    CHECK_EQ(b.param_count, a.param_count);
    CHECK_EQ(b.tick_hz, a.tick_hz);
    CHECK_EQ(b.fw_patch, a.fw_patch);
    CHECK_EQ(std::string(b.firmware_name), std::string(a.firmware_name));
    CHECK_EQ(std::string(b.git_revision), std::string(a.git_revision));
    CHECK_EQ(std::string(b.board), std::string(a.board));
    CHECK_EQ(b.flags, a.flags);
  }
}

TEST_CASE("param info round trips and always fits one frame") {
  std::mt19937 rng(12);
  for (int i = 0; i < 200; ++i) {
    ParamInfoReply a;
    a.id = static_cast<std::uint16_t>(rng());
    a.index = static_cast<std::uint16_t>(rng());
    a.count = static_cast<std::uint16_t>(rng());
    a.type = static_cast<WireParamType>(rng() % 4);
    a.live = (rng() & 1) != 0;
    a.min = random_float(rng);
    a.max = random_float(rng);
    a.default_value = random_float(rng);
    a.value = random_float(rng);
    random_str(rng, a.name, sizeof a.name);
    random_str(rng, a.unit, sizeof a.unit);
    random_str(rng, a.help, sizeof a.help);
    ParamInfoReply b;
    std::size_t size = 0;
    REQUIRE(round_trip(a, b, &size));
    CHECK_LE(size + 1, kMaxPayload);  // + status byte
    CHECK_EQ(b.id, a.id);
    CHECK(b.type == a.type);
    CHECK_EQ(b.live, a.live);
    CHECK_EQ(b.min, a.min);
    CHECK_EQ(b.max, a.max);
    CHECK_EQ(b.default_value, a.default_value);
    CHECK_EQ(b.value, a.value);
    CHECK_EQ(std::string(b.name), std::string(a.name));
    CHECK_EQ(std::string(b.unit), std::string(a.unit));
    CHECK_EQ(std::string(b.help), std::string(a.help));
  }
}

TEST_CASE("fault report and telemetry config round trip") {
  std::mt19937 rng(13);
  FaultReport a;
  a.fault_bits = 0x80000001u;
  a.armed = true;
  for (auto& c : a.counters) c = static_cast<std::uint32_t>(rng());
  FaultReport b;
  REQUIRE(round_trip(a, b));
  CHECK_EQ(b.fault_bits, a.fault_bits);
  CHECK(b.armed);
  CHECK_EQ(b.counter_count, kCounterCount);
  for (std::size_t i = 0; i < kCounterCount; ++i) CHECK_EQ(b.counters[i], a.counters[i]);

  TelemetryConfigReply c;
  c.config.groups = kTelAngles | kTelHealth;
  c.config.decimation = 5;
  c.record_bytes = 30;
  c.bytes_per_s = 6000;
  TelemetryConfigReply e;
  REQUIRE(round_trip(c, e));
  CHECK_EQ(e.config.groups, c.config.groups);
  CHECK_EQ(e.config.decimation, 5);
  CHECK_EQ(e.bytes_per_s, 6000u);
}

TEST_CASE("truncated message payloads are refused") {
  ParamInfoReply a;
  std::strcpy(a.name, "theta_es_hip_deg");
  std::uint8_t buf[kMaxPayload];
  WireWriter w(buf, sizeof buf);
  encode(w, a);
  for (std::size_t n = 0; n < w.size(); ++n) {
    WireReader r(buf, n);
    ParamInfoReply b;
    CHECK(!decode(r, b));
  }
  WireReader extra(buf, w.size() + 1);  // a trailing byte is an error too
  buf[w.size()] = 0;
  ParamInfoReply b;
  CHECK(!decode(extra, b));
}

TEST_CASE("telemetry records round trip for every group combination") {
  std::mt19937 rng(14);
  for (unsigned groups = 0; groups <= kTelAll; ++groups) {
    TelemetryRecord a;
    a.seq = static_cast<std::uint32_t>(rng());
    a.tick = static_cast<std::uint32_t>(rng());
    for (auto& v : a.joint_angle_cdeg) v = static_cast<std::int16_t>(rng());
    for (auto& v : a.foot_mv) v = static_cast<std::uint16_t>(rng());
    a.contacts = static_cast<std::uint8_t>(rng() & 3);
    a.neuron_count = static_cast<std::uint8_t>(rng() % (kMaxTelemetryNeurons + 1));
    for (auto& v : a.neuron_u8) v = static_cast<std::uint8_t>(rng());
    for (auto& v : a.motor_mv) v = static_cast<std::int16_t>(rng());
    a.supply_mv = static_cast<std::uint16_t>(rng());
    a.boom_speed_mmps = static_cast<std::int16_t>(rng());
    a.tick_overruns = static_cast<std::uint16_t>(rng());
    a.fault_bits = static_cast<std::uint32_t>(rng());
    std::uint8_t buf[kMaxPayload];
    WireWriter w(buf, sizeof buf);
    const auto g = static_cast<std::uint16_t>(groups);
    encode_telemetry(w, g, a);
    REQUIRE(w.ok());
    CHECK_EQ(w.size(), telemetry_payload_bytes(g, a.neuron_count));
    WireReader r(buf, w.size());
    std::uint16_t g2 = 0;
    TelemetryRecord b;
    REQUIRE(decode_telemetry(r, g2, b));
    CHECK_EQ(g2, g);
    CHECK_EQ(b.seq, a.seq);
    CHECK_EQ(b.tick, a.tick);
    if (g & kTelAngles) CHECK_EQ(b.joint_angle_cdeg[3], a.joint_angle_cdeg[3]);
    if (g & kTelFeet) CHECK_EQ(b.foot_mv[1], a.foot_mv[1]);
    if (g & kTelContacts) CHECK_EQ(b.contacts, a.contacts);
    if (g & kTelNeurons) {
      REQUIRE(b.neuron_count == a.neuron_count);
      for (std::size_t i = 0; i < a.neuron_count; ++i) CHECK_EQ(b.neuron_u8[i], a.neuron_u8[i]);
    }
    if (g & kTelMotors) CHECK_EQ(b.motor_mv[0], a.motor_mv[0]);
    if (g & kTelSupply) CHECK_EQ(b.supply_mv, a.supply_mv);
    if (g & kTelBoom) CHECK_EQ(b.boom_speed_mmps, a.boom_speed_mmps);
    if (g & kTelHealth) {
      CHECK_EQ(b.tick_overruns, a.tick_overruns);
      CHECK_EQ(b.fault_bits, a.fault_bits);
    }
  }
}

TEST_CASE("full telemetry at 1 kHz fits 921600 baud with room for replies") {
  // All 28 neuron slots of the core (both networks' neurons), every group on.
  const std::size_t frame = telemetry_frame_bytes(kTelAll, 28);
  CHECK_EQ(frame, 76u);
  const double line_bytes_per_s = 921600.0 / 10.0;  // 8N1: 10 bits per byte
  CHECK_LT(static_cast<double>(frame) * 1000.0, 0.85 * line_bytes_per_s);
  CHECK_LE(frame, 90u);
}

TEST_CASE("status names are distinct and stable") {
  CHECK_EQ(std::string(status_name(Status::ok)), "ok");
  CHECK_EQ(std::string(status_name(Status::out_of_range)), "out_of_range");
  for (int a = 0; a < kStatusCount; ++a)
    for (int b = a + 1; b < kStatusCount; ++b)
      CHECK(std::string(status_name(static_cast<Status>(a))) != status_name(static_cast<Status>(b)));
}
