// The host's link client against an in-process "firmware" (frame decoder + dispatcher +
// the core's ParamSet) on the other end of a socketpair: typed requests, a lost request
// retried, a stale reply discarded, telemetry with a sequence gap counted.
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "check.hpp"
#include "core/parameter_table.hpp"
#include "core/parameters.hpp"
#include "link/client.hpp"
#include "link/device_client.hpp"
#include "link/telemetry_csv.hpp"
#include "protocol/dispatcher.hpp"
#include "protocol/frame.hpp"
#include "protocol/telemetry_record.hpp"

using namespace runbot;
using namespace runbot::protocol;

namespace {

struct Firmware : Device {
  int fd = -1;
  core::ParamSet params;
  Dispatcher dispatcher{params, *this};
  std::atomic<int> swallow_requests{0};   // the next N requests get no reply
  std::atomic<bool> stale_first{false};   // answer with a wrong seq first
  std::atomic<bool> stop{false};
  std::thread th;
  bool is_armed = false;

  bool armed() const override { return is_armed; }
  Status set_armed(bool on) override {
    is_armed = on;
    return Status::ok;
  }

  void send(std::uint8_t type, std::uint8_t seq, const std::uint8_t* p, std::size_t n) {
    std::uint8_t f[kMaxEncodedFrame];
    const std::size_t w = encode_frame(type, seq, p, n, f, sizeof f);
    (void)!::write(fd, f, w);
  }
  void telemetry(std::uint32_t seq) {
    TelemetryRecord r;
    r.seq = seq;
    r.tick = seq * 2;
    r.joint_angle_cdeg[0] = 9000;
    std::uint8_t buf[kMaxPayload];
    WireWriter w(buf, sizeof buf);
    encode_telemetry(w, kTelAngles, r);
    send(static_cast<std::uint8_t>(MsgType::telemetry), 0, buf, w.size());
  }
  void run() {
    FrameDecoder dec;
    std::uint8_t b[512];
    while (!stop) {
      const ssize_t n = ::read(fd, b, sizeof b);
      if (n <= 0) break;
      for (ssize_t i = 0; i < n; ++i) {
        if (!dec.push(b[i])) continue;
        const Frame& f = dec.frame();
        if (swallow_requests > 0) {
          --swallow_requests;
          continue;
        }
        std::uint8_t reply[kMaxPayload];
        std::uint8_t type = 0;
        const std::size_t len = dispatcher.handle(f, reply, sizeof reply, type);
        if (len == 0) continue;
        if (stale_first.exchange(false)) send(type, static_cast<std::uint8_t>(f.seq - 1), reply, len);
        // Telemetry interleaved with the reply, as while streaming.
        telemetry(100);
        send(type, f.seq, reply, len);
      }
    }
  }
};

struct Pair {
  Firmware fw;
  link::Transport transport;
  link::Client client{transport};
  link::DeviceClient device{client, 0.3, 2};
  Pair() {
    int sv[2];
    REQUIRE(::socketpair(AF_UNIX, SOCK_STREAM, 0, sv) == 0);
    fw.fd = sv[1];
    transport.adopt(sv[0], "socketpair");
    fw.th = std::thread([this] { fw.run(); });
  }
  ~Pair() {
    fw.stop = true;
    transport.close();
    fw.th.join();
    ::close(fw.fd);
  }
};

}  // namespace

TEST_CASE("hello and the whole dictionary over the link") {
  Pair p;
  HelloReply h;
  Status st = Status::internal_error;
  REQUIRE(p.device.hello(h, st) == link::Result::ok);
  CHECK(st == Status::ok);
  CHECK_EQ(h.param_count, core::kParamCount);
  std::vector<ParamInfoReply> dict;
  REQUIRE(p.device.dictionary(dict, st) == link::Result::ok);
  REQUIRE(dict.size() == static_cast<std::size_t>(core::kParamCount));
  CHECK_EQ(std::string(dict.back().name), std::string(core::kParamTable[core::kParamCount - 1].name));
}

TEST_CASE("set and get by id, refused set reports per item") {
  Pair p;
  Status st;
  std::vector<ParamValue> out;
  const auto gain = static_cast<std::uint16_t>(core::ParamId::hip_gain);
  REQUIRE(p.device.set({{gain, 3.1f}}, out, st) == link::Result::ok);
  CHECK(st == Status::ok);
  REQUIRE(p.device.get({gain}, out, st) == link::Result::ok);
  REQUIRE(out.size() == 1u);
  CHECK_NEAR(out[0].value, 3.1, 1e-6);
  REQUIRE(p.device.set({{gain, 9.0f}}, out, st) == link::Result::ok);
  CHECK(st == Status::out_of_range);
  REQUIRE(out.size() == 1u);
  CHECK_NEAR(out[0].value, 3.1, 1e-6);
}

TEST_CASE("a lost request is retried; a stale reply with another seq is ignored") {
  Pair p;
  p.fw.swallow_requests = 1;
  HelloReply h;
  Status st;
  CHECK(p.device.hello(h, st) == link::Result::ok);
  p.fw.stale_first = true;
  ParamInfoReply info;
  REQUIRE(p.device.param_info(std::string("hip.gain"), info, st) == link::Result::ok);
  CHECK_EQ(std::string(info.name), "hip.gain");
  // Reboot is never retried: one swallowed request is a timeout.
  p.fw.swallow_requests = 1;
  CHECK(p.device.simple(MsgType::reboot, st) == link::Result::timeout);
}

TEST_CASE("telemetry arriving between replies reaches the handler; gaps are counted") {
  Pair p;
  int seen = 0;
  p.client.set_telemetry_handler([&](std::uint16_t groups, const TelemetryRecord& r) {
    CHECK_EQ(groups, kTelAngles);
    CHECK_EQ(r.joint_angle_cdeg[0], 9000);
    ++seen;
  });
  HelloReply h;
  Status st;
  for (int i = 0; i < 3; ++i) REQUIRE(p.device.hello(h, st) == link::Result::ok);
  CHECK_EQ(seen, 3);
  // 100, 100, 100: each repeat is a jump backwards (counted as a gap, nothing lost).
  CHECK_EQ(p.client.telemetry_stats().gaps, 2u);
  p.client.reset_telemetry_stats();
  p.fw.telemetry(5);
  p.fw.telemetry(6);
  p.fw.telemetry(9);  // 7 and 8 lost
  p.client.poll(100);
  CHECK_EQ(p.client.telemetry_stats().records, 3u);
  CHECK_EQ(p.client.telemetry_stats().gaps, 1u);
  CHECK_EQ(p.client.telemetry_stats().lost, 2u);
}

TEST_CASE("telemetry CSV: header names and one row per record") {
  const std::string header = link::telemetry_csv_header(kTelAll);
  CHECK(header.rfind("t_s,seq,tick,hip_left_deg,knee_left_deg,hip_right_deg,knee_right_deg,", 0) == 0);
  CHECK(header.find("n_EM_hip_left") != std::string::npos);
  CHECK(header.find("n_G_right") != std::string::npos);
  TelemetryRecord r;
  r.seq = 7;
  r.tick = 1500;
  r.joint_angle_cdeg[0] = 11025;
  r.neuron_count = 28;
  const std::string row = link::telemetry_csv_row(kTelAll, r, 1000);
  CHECK(row.rfind("1.500000,7,1500,110.25,", 0) == 0);
  std::size_t commas_h = 0, commas_r = 0;
  for (char c : header) commas_h += (c == ',');
  for (char c : row) commas_r += (c == ',');
  CHECK_EQ(commas_h, commas_r);
}
