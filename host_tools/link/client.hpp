// Request/reply over a Transport: frames a request with a fresh sequence number, waits for
// the reply with that number (stale replies are discarded), retries on timeout where the
// caller says it is safe, and hands every telemetry frame that arrives meanwhile to a
// handler while counting sequence gaps.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "link/transport.hpp"
#include "protocol/frame.hpp"
#include "protocol/messages.hpp"
#include "protocol/telemetry_record.hpp"

namespace runbot::link {

enum class Result { ok, timeout, io_error, bad_reply };
const char* result_name(Result r);

struct Reply {
  protocol::Status status = protocol::Status::internal_error;
  std::vector<std::uint8_t> body;   // payload after the status byte
};

struct TelemetryStats {
  std::uint64_t records = 0;
  std::uint64_t gaps = 0;           // times the sequence number jumped
  std::uint64_t lost = 0;           // records missing in those jumps
  std::uint64_t malformed = 0;      // telemetry frames with a good CRC but a bad payload
  std::uint32_t first_seq = 0, last_seq = 0;
  bool have_last = false;
};

using TelemetryHandler =
    std::function<void(std::uint16_t groups, const protocol::TelemetryRecord& record)>;

class Client {
 public:
  explicit Client(Transport& transport) : t_(transport) {}

  void set_verbose(bool v) { verbose_ = v; }
  void set_telemetry_handler(TelemetryHandler h) { on_telemetry_ = std::move(h); }

  // Sends one request; waits up to timeout_s for its reply; resends up to retries times.
  Result request(protocol::MsgType type, const std::vector<std::uint8_t>& payload, Reply& reply,
                 double timeout_s, int retries);

  // Reads for up to timeout_ms, delivering telemetry. False on an i/o error.
  bool poll(int timeout_ms);

  void reset_telemetry_stats() { tel_ = TelemetryStats{}; }
  const TelemetryStats& telemetry_stats() const { return tel_; }
  const protocol::DecoderStats& decoder_stats() const { return decoder_.stats(); }
  const std::string& error() const { return error_; }

 private:
  bool send_frame(std::uint8_t type, std::uint8_t seq, const std::vector<std::uint8_t>& payload);
  void on_frame(const protocol::Frame& f);
  // Reads and decodes until the awaited reply arrives or timeout_ms passes.
  Result pump(int timeout_ms);

  Transport& t_;
  protocol::FrameDecoder decoder_;
  std::uint8_t next_seq_ = 1;
  bool verbose_ = false;
  TelemetryHandler on_telemetry_;
  TelemetryStats tel_;
  std::string error_;
  // The reply being waited for.
  bool waiting_ = false;
  std::uint8_t want_type_ = 0, want_seq_ = 0;
  bool got_reply_ = false;
  Reply* reply_ = nullptr;
};

}  // namespace runbot::link
