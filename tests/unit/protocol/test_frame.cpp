// Frame codec: COBS + CRC-16 framing, the per-byte decoder's recovery and drop counting.
#include <cstdint>
#include <random>
#include <vector>

#include "check.hpp"
#include "core/crc.hpp"
#include "protocol/frame.hpp"

using namespace runbot::protocol;

namespace {

std::vector<std::uint8_t> encode(std::uint8_t type, std::uint8_t seq,
                                 const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out(kMaxEncodedFrame);
  const std::size_t n = encode_frame(type, seq, payload.data(), payload.size(), out.data(), out.size());
  out.resize(n);
  return out;
}

struct Got {
  std::uint8_t type, seq;
  std::vector<std::uint8_t> payload;
};

std::vector<Got> feed(FrameDecoder& d, const std::vector<std::uint8_t>& bytes) {
  std::vector<Got> got;
  for (auto b : bytes) {
    if (d.push(b)) {
      const Frame& f = d.frame();
      got.push_back({f.type, f.seq, std::vector<std::uint8_t>(f.payload, f.payload + f.payload_len)});
    }
  }
  return got;
}

std::vector<std::uint8_t> random_payload(std::mt19937& rng, std::size_t max_len) {
  std::uniform_int_distribution<std::size_t> len(0, max_len);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> p(len(rng));
  // Zeros are what COBS must stuff: make them frequent.
  for (auto& b : p) b = (byte(rng) < 64) ? 0 : static_cast<std::uint8_t>(byte(rng));
  return p;
}

}  // namespace

TEST_CASE("crc16 check value from the catalogue is what framing uses") {
  const std::uint8_t s[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  CHECK_EQ(runbot::core::crc16_ccitt(s, sizeof s), 0x29B1);
}

TEST_CASE("known frame bytes: header, payload with zeros, CRC little-endian, one COBS code") {
  const auto f = encode(0x01, 0x00, {0x00, 0x11});
  // raw: 01 00 00 11 crcL crcH ; COBS: 02 01 01 03 11 crcL crcH? compute expectation
  const std::uint8_t raw[] = {0x01, 0x00, 0x00, 0x11};
  const std::uint16_t crc = runbot::core::crc16_ccitt(raw, 4);
  std::vector<std::uint8_t> expect = {0x02, 0x01, 0x01};
  std::vector<std::uint8_t> tail = {0x11, static_cast<std::uint8_t>(crc), static_cast<std::uint8_t>(crc >> 8)};
  // Block after the second zero: 0x11 crcL crcH (none of them zero for this input).
  REQUIRE(static_cast<std::uint8_t>(crc) != 0 && static_cast<std::uint8_t>(crc >> 8) != 0);
  expect.push_back(static_cast<std::uint8_t>(tail.size() + 1));
  expect.insert(expect.end(), tail.begin(), tail.end());
  expect.push_back(0x00);
  CHECK(f == expect);
}

TEST_CASE("encoded frames contain no zero except the delimiter, and fit kMaxEncodedFrame") {
  std::mt19937 rng(1);
  for (int i = 0; i < 500; ++i) {
    const auto p = random_payload(rng, kMaxPayload);
    const auto f = encode(static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i * 7), p);
    REQUIRE(!f.empty());
    CHECK_LE(f.size(), kMaxEncodedFrame);
    CHECK_EQ(f.back(), 0);
    std::size_t zeros = 0;
    for (auto b : f) zeros += (b == 0);
    CHECK_EQ(zeros, 1u);
  }
}

TEST_CASE("round trip of random frames, back to back in one stream") {
  std::mt19937 rng(2);
  FrameDecoder d;
  std::vector<std::uint8_t> stream;
  std::vector<Got> sent;
  for (int i = 0; i < 400; ++i) {
    Got g{static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), random_payload(rng, kMaxPayload)};
    const auto f = encode(g.type, g.seq, g.payload);
    stream.insert(stream.end(), f.begin(), f.end());
    sent.push_back(g);
  }
  const auto got = feed(d, stream);
  REQUIRE(got.size() == sent.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    CHECK_EQ(got[i].type, sent[i].type);
    CHECK_EQ(got[i].seq, sent[i].seq);
    CHECK(got[i].payload == sent[i].payload);
  }
  CHECK_EQ(d.stats().frames_ok, 400u);
  CHECK_EQ(d.stats().bytes_dropped, 0u);
  CHECK_EQ(d.stats().crc_errors + d.stats().malformed + d.stats().oversized, 0u);
}

TEST_CASE("payload over the length limit is refused by the encoder") {
  std::vector<std::uint8_t> big(kMaxPayload + 1, 0x55);
  std::uint8_t out[kMaxEncodedFrame + 8];
  CHECK_EQ(encode_frame(1, 1, big.data(), big.size(), out, sizeof out), 0u);
  std::vector<std::uint8_t> ok(kMaxPayload, 0x55);
  CHECK_GT(encode_frame(1, 1, ok.data(), ok.size(), out, sizeof out), 0u);
  CHECK_EQ(encode_frame(1, 1, ok.data(), ok.size(), out, 10), 0u);  // output too small
}

TEST_CASE("every single bit flip is caught: no corrupt frame is ever emitted") {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const auto p = random_payload(rng, 80);
    const auto f = encode(0x03, static_cast<std::uint8_t>(trial), p);
    for (std::size_t byte = 0; byte + 1 < f.size(); ++byte) {
      for (int bit = 0; bit < 8; ++bit) {
        auto bad = f;
        bad[byte] = static_cast<std::uint8_t>(bad[byte] ^ (1u << bit));
        FrameDecoder d;
        const auto got = feed(d, bad);
        // A flip may create a 0x00 (splitting the frame); either way nothing good comes out
        // except, at most, a frame identical to the original (impossible after a flip).
        for (const auto& g : got) {
          CHECK(!(g.type == 0x03 && g.payload == p && g.seq == static_cast<std::uint8_t>(trial)));
        }
        CHECK(got.empty());
        const auto& s = d.stats();
        CHECK_GE(s.crc_errors + s.malformed + s.oversized, 1u);
        // The next good frame after the damage comes through.
        const auto again = feed(d, f);
        CHECK_EQ(again.size(), 1u);
      }
    }
  }
}

TEST_CASE("truncated frames are dropped and counted, the next frame survives") {
  std::mt19937 rng(4);
  for (int i = 0; i < 200; ++i) {
    const auto p = random_payload(rng, 100);
    const auto f = encode(0x04, 9, p);
    std::uniform_int_distribution<std::size_t> cut(1, f.size() - 2);
    std::vector<std::uint8_t> part(f.begin(), f.begin() + static_cast<long>(cut(rng)));
    part.push_back(0x00);  // the line went quiet, the next frame's delimiter arrives
    FrameDecoder d;
    CHECK(feed(d, part).empty());
    CHECK_EQ(d.stats().bytes_dropped, part.size() - 1);
    const auto got = feed(d, f);
    REQUIRE(got.size() == 1u);
    CHECK(got[0].payload == p);
  }
}

TEST_CASE("oversized garbage without delimiters is dropped, counted once, and resyncs") {
  FrameDecoder d;
  std::vector<std::uint8_t> junk(5000, 0x41);
  CHECK(feed(d, junk).empty());
  const auto f = encode(0x05, 1, {1, 2, 3});
  auto stream = f;  // first delimiter ends the junk
  stream.insert(stream.begin(), 0x00);
  const auto got = feed(d, stream);
  REQUIRE(got.size() == 1u);
  CHECK_EQ(d.stats().oversized, 1u);
  CHECK_EQ(d.stats().bytes_dropped, 5000u);
  CHECK(got[0].payload == std::vector<std::uint8_t>({1, 2, 3}));
}

TEST_CASE("garbage interleaved between frames: every good frame delivered, drops counted") {
  std::mt19937 rng(5);
  FrameDecoder d;
  std::vector<std::uint8_t> stream;
  std::vector<std::vector<std::uint8_t>> sent;
  std::size_t garbage = 0;
  for (int i = 0; i < 300; ++i) {
    // Garbage ends with a delimiter, as when a sender restarts; random bytes (no zeros).
    std::uniform_int_distribution<int> glen(0, 40);
    const int n = glen(rng);
    for (int k = 0; k < n; ++k) stream.push_back(static_cast<std::uint8_t>(1 + rng() % 255));
    if (n > 0) stream.push_back(0x00);
    garbage += static_cast<std::size_t>(n);
    auto p = random_payload(rng, 60);
    const auto f = encode(0x06, static_cast<std::uint8_t>(i), p);
    stream.insert(stream.end(), f.begin(), f.end());
    sent.push_back(p);
  }
  const auto got = feed(d, stream);
  // A garbage run can, with probability 2^-16, pass the CRC; the seeds here never do.
  REQUIRE(got.size() == sent.size());
  for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i].payload == sent[i]);
  CHECK_EQ(d.stats().bytes_dropped, garbage);
}

TEST_CASE("frame shorter than header + CRC is malformed, empty frames are ignored") {
  FrameDecoder d;
  CHECK(feed(d, {0x00, 0x00, 0x00}).empty());
  CHECK_EQ(d.stats().bytes_dropped, 0u);
  CHECK(feed(d, {0x02, 0x07, 0x00}).empty());
  CHECK_EQ(d.stats().malformed, 1u);
  CHECK_EQ(d.stats().bytes_dropped, 2u);
  // A code byte that promises more bytes than arrive before the delimiter.
  CHECK(feed(d, {0x09, 0x01, 0x02, 0x00}).empty());
  CHECK_EQ(d.stats().malformed, 2u);
}
