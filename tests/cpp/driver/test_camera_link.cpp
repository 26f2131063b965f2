// The camera channel over loopback: a 640 x 480 frame arrives bit for bit (and so do
// twenty in a row); a frame with a lost or corrupt chunk is dropped whole within the
// timeout and the next request succeeds; chunks of an earlier request are ignored. The
// server answers only authenticated, new requests of the session's host (nothing else
// gets a byte back); oversized, overlapping and duplicate chunks are rejected with the
// client's memory fixed; a flood of stale chunks cannot hold capture() past its timeout.
#include <arpa/inet.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <random>
#include <thread>

#include "core/errors.h"
#include "driver/camera_link.h"
#include "driver/fault.h"
#include "wire_support.h"

using namespace vgrasp;

namespace {

constexpr std::int64_t kMs = 1'000'000;
const wire::MacKey kSession = wiretest::test_key();

sockaddr_in loopback(int port = 0) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(0x7F000001u);
  return a;
}

cv::Mat random_frame(int w, int h, std::uint64_t seed) {
  cv::Mat m(h, w, CV_8UC1);
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < m.total(); ++i) m.data[i] = static_cast<std::uint8_t>(rng());
  return m;
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() && cv::countNonZero(a != b) == 0;
}

/// Runs the server side in a thread: `serve` is called for each of `requests` requests
/// (with the request's id and sender); the thread gives up after 3 s without one.
class ServerThread {
 public:
  using Serve = std::function<void(CameraServer&, int index, std::uint32_t id, const sockaddr_in& from)>;
  ServerThread(int requests, Serve serve) : server_("127.0.0.1", 0) {
    server_.set_session(kSession, loopback());
    thread_ = std::thread([this, requests, serve] {
      for (int i = 0; i < requests; ++i) {
        std::uint32_t id = 0;
        sockaddr_in from{};
        if (!server_.wait_request(3000 * kMs, id, from)) return;
        serve(server_, i, id, from);
      }
    });
  }
  ~ServerThread() { thread_.join(); }
  int port() const { return server_.port(); }

 private:
  CameraServer server_;
  std::thread thread_;
};

}  // namespace

TEST(CameraLink, A640x480FrameArrivesBitExact) {
  const cv::Mat frame = random_frame(640, 480, 1);
  ServerThread server(1, [&](CameraServer& s, int, std::uint32_t id, const sockaddr_in& from) {
    s.send_frame(frame, id, 123456789, from);
  });
  CameraClient client("127.0.0.1", server.port(), kSession, 8192, 480);
  const auto t0 = std::chrono::steady_clock::now();
  const std::optional<cv::Mat> got = client.capture(1000 * kMs);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(got.has_value());
  EXPECT_TRUE(identical(*got, frame));
  EXPECT_EQ(client.last_hand_time_ns(), 123456789);
  EXPECT_EQ(client.counters().frames, 1u);
  EXPECT_EQ(client.counters().bad_chunks, 0u);
  std::printf("[          ] 640x480 frame (38 chunks) request to last chunk: %.2f ms\n", ms);
}

TEST(CameraLink, TwentyFramesInARowArriveWhole) {
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 20; ++i) frames.push_back(random_frame(640, 480, 100 + i));
  ServerThread server(20, [&](CameraServer& s, int i, std::uint32_t id, const sockaddr_in& from) {
    s.send_frame(frames[i], id, i, from);
  });
  CameraClient client("localhost", server.port(), kSession, 8192, 480);
  double worst = 0, total = 0;
  for (int i = 0; i < 20; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::optional<cv::Mat> got = client.capture(1000 * kMs);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    worst = std::max(worst, ms);
    total += ms;
    ASSERT_TRUE(got.has_value()) << "frame " << i;
    EXPECT_TRUE(identical(*got, frames[i])) << "frame " << i;
    EXPECT_EQ(client.last_hand_time_ns(), i);
  }
  EXPECT_EQ(client.counters().frames, 20u);
  EXPECT_EQ(client.counters().stale_chunks, 0u);
  std::printf("[          ] 640x480 frames: mean %.2f ms, worst %.2f ms\n", total / 20, worst);
}

TEST(CameraLink, OddSizesAndNonContinuousImages) {
  const cv::Mat big = random_frame(300, 200, 2);
  const cv::Mat roi = big(cv::Rect(7, 5, 123, 77));  // not continuous
  ASSERT_FALSE(roi.isContinuous());
  const cv::Mat tiny = random_frame(3, 2, 3);      // one chunk of 6 bytes
  const cv::Mat exact = random_frame(8192, 2, 4);  // exactly two full chunks
  const cv::Mat* frames[] = {&roi, &tiny, &exact};
  ServerThread server(3, [&](CameraServer& s, int i, std::uint32_t id, const sockaddr_in& from) {
    s.send_frame(*frames[i], id, 0, from);
  });
  CameraClient client("127.0.0.1", server.port(), kSession, 8192, 480);
  for (const cv::Mat* f : frames) {
    const std::optional<cv::Mat> got = client.capture(1000 * kMs);
    ASSERT_TRUE(got.has_value());
    EXPECT_TRUE(identical(*got, *f)) << f->cols << "x" << f->rows;
  }
}

TEST(CameraLink, AFrameWithALostChunkIsDroppedAndTheNextComes) {
  const cv::Mat frame = random_frame(640, 480, 5);
  FaultRates rates;
  rates.loss = 0.1;
  std::uint64_t dropped = 0;
  ServerThread server(2, [&](CameraServer& s, int i, std::uint32_t id, const sockaddr_in& from) {
    if (i == 0) {
      FaultyLink faults(s.socket(), rates, 42);
      s.send_frame(frame, id, 0, from, &faults, 0);
      dropped = faults.counters().dropped;
    } else {
      s.send_frame(frame, id, 0, from);
    }
  });
  CameraClient client("127.0.0.1", server.port(), kSession, 8192, 480);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(client.capture(100 * kMs).has_value());
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(ms, 99.0);
  EXPECT_LT(ms, 400.0);
  EXPECT_EQ(client.counters().incomplete, 1u);
  const std::optional<cv::Mat> next = client.capture(1000 * kMs);
  ASSERT_TRUE(next.has_value());
  EXPECT_TRUE(identical(*next, frame));
  EXPECT_GT(dropped, 0u);  // the seed does lose chunks of 38
  EXPECT_EQ(client.counters().frames, 1u);
}

TEST(CameraLink, AFrameWithACorruptChunkIsDropped) {
  const cv::Mat frame = random_frame(640, 480, 6);
  FaultRates rates;
  rates.corrupt = 0.1;
  ServerThread server(2, [&](CameraServer& s, int i, std::uint32_t id, const sockaddr_in& from) {
    if (i == 0) {
      FaultyLink faults(s.socket(), rates, 43);
      s.send_frame(frame, id, 0, from, &faults, 0);
    } else {
      s.send_frame(frame, id, 0, from);
    }
  });
  CameraClient client("127.0.0.1", server.port(), kSession, 8192, 480);
  EXPECT_FALSE(client.capture(60 * kMs).has_value());
  EXPECT_GT(client.counters().bad_chunks, 0u);
  EXPECT_EQ(client.counters().incomplete, 1u);
  const std::optional<cv::Mat> next = client.capture(1000 * kMs);
  ASSERT_TRUE(next.has_value());
  EXPECT_TRUE(identical(*next, frame));
}

TEST(CameraLink, ChunksOfAnEarlierRequestAreIgnored) {
  // The server answers the first request only after the client gave up on it and asked
  // again: that answer comes first, and must not be taken for the second frame.
  const cv::Mat old_frame = random_frame(640, 480, 7);
  const cv::Mat new_frame = random_frame(640, 480, 8);
  std::uint32_t first_id = 0;
  sockaddr_in first_from{};
  ServerThread server(2, [&](CameraServer& s, int i, std::uint32_t id, const sockaddr_in& from) {
    if (i == 0) {
      first_id = id;
      first_from = from;
      return;
    }
    s.send_frame(old_frame, first_id, 1, first_from);
    s.send_frame(new_frame, id, 2, from);
  });
  CameraClient client("127.0.0.1", server.port(), kSession, 8192, 480);
  EXPECT_FALSE(client.capture(30 * kMs).has_value());
  EXPECT_EQ(client.counters().timeouts, 1u);
  const std::optional<cv::Mat> got = client.capture(1000 * kMs);
  ASSERT_TRUE(got.has_value());
  EXPECT_TRUE(identical(*got, new_frame));
  EXPECT_EQ(client.last_hand_time_ns(), 2);
  EXPECT_EQ(client.counters().stale_chunks, 38u);
  EXPECT_EQ(client.counters().requests, 2u);
}

TEST(CameraLink, NoServerIsATimeoutNotAnError) {
  int dead_port = 0;
  {
    UdpSocket gone;
    gone.bind("127.0.0.1", 0);
    dead_port = gone.local_port();
  }
  CameraClient client("127.0.0.1", dead_port, kSession, 8192, 480);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(client.capture(10 * kMs).has_value());
  EXPECT_EQ(client.counters().timeouts, 3u);
  EXPECT_EQ(client.counters().frames, 0u);
}

TEST(CameraLink, ServerRefusesImagesItCannotSend) {
  CameraServer server("127.0.0.1", 0);
  sockaddr_in to{};
  EXPECT_THROW(server.send_frame(cv::Mat(), 1, 0, to), InputError);
  EXPECT_THROW(server.send_frame(cv::Mat(4, 4, CV_8UC3), 1, 0, to), InputError);
  EXPECT_THROW(server.send_frame(cv::Mat(4, 4, CV_16UC1), 1, 0, to), InputError);
  std::uint32_t id = 0;
  sockaddr_in from{};
  EXPECT_FALSE(server.wait_request(1 * kMs, id, from));
}

TEST(CameraLink, TheServerAnswersOnlyAuthenticNewRequestsOfTheSession) {
  CameraServer server("127.0.0.1", 0);
  std::uint32_t id = 0;
  sockaddr_in from{};
  UdpSocket client;
  client.connect("127.0.0.1", server.port());
  std::uint8_t buf[wire::kFrameRequestBytes];
  wire::FrameRequest r;
  r.h.seq = 1;
  r.request_id = 1;
  // No session yet: even an authentic request gets nothing.
  client.send(buf, wire::encode(r, kSession, buf));
  EXPECT_FALSE(server.wait_request(20 * kMs, id, from));
  server.set_session(kSession, loopback());
  // Another key: nothing.
  wire::MacKey other = kSession;
  other.bytes[5] ^= 1;
  client.send(buf, wire::encode(r, other, buf));
  EXPECT_FALSE(server.wait_request(20 * kMs, id, from));
  // The session's key: answered (the camera's pin is this socket now).
  const std::size_t n = wire::encode(r, kSession, buf);
  client.send(buf, n);
  ASSERT_TRUE(server.wait_request(200 * kMs, id, from));
  EXPECT_EQ(id, 1u);
  // The same datagram again (a replay), from the same socket or another: nothing.
  client.send(buf, n);
  UdpSocket attacker;
  attacker.connect("127.0.0.1", server.port());
  attacker.send(buf, n);
  EXPECT_FALSE(server.wait_request(20 * kMs, id, from));
  // A new authentic request from another port (not the pinned camera client): nothing.
  r.h.seq = 2;
  r.request_id = 2;
  attacker.send(buf, wire::encode(r, kSession, buf));
  EXPECT_FALSE(server.wait_request(20 * kMs, id, from));
  // From the pinned socket: answered.
  client.send(buf, wire::encode(r, kSession, buf));
  ASSERT_TRUE(server.wait_request(200 * kMs, id, from));
  EXPECT_EQ(id, 2u);
  EXPECT_EQ(server.counters().requests, 2u);
  EXPECT_EQ(server.counters().ignored, 5u);
  // Nothing ever went back to the attacker (nor to the client: the test never sent a frame).
  EXPECT_FALSE(attacker.wait_readable(20 * kMs));
  std::uint8_t sink[64];
  EXPECT_LT(attacker.receive(sink, sizeof sink), 0);
}

/// A hostile camera server that holds the session key: answers the request with `bad`
/// chunks first, then the true frame.
void hostile_answer(UdpSocket& srv, const cv::Mat& frame,
                    const std::function<void(std::uint32_t id, const sockaddr_in& to, std::uint8_t* buf)>& bad) {
  ASSERT_TRUE(srv.wait_readable(2000 * kMs));
  std::uint8_t req[256];
  sockaddr_in from{};
  const long n = srv.receive(req, sizeof req, &from);
  wire::FrameRequest r;
  ASSERT_EQ(wire::decode(req, static_cast<std::size_t>(n), kSession, r), wire::DecodeError::Ok);
  std::vector<std::uint8_t> buf(wire::kChunkMaxBytes);
  bad(r.request_id, from, buf.data());
  const std::size_t total = frame.total();
  wire::FrameChunkHeader ch;
  ch.request_id = r.request_id;
  ch.frame_id = 1;
  ch.width = static_cast<std::uint16_t>(frame.cols);
  ch.height = static_cast<std::uint16_t>(frame.rows);
  ch.chunk_count = static_cast<std::uint16_t>((total + wire::kChunkPayloadMax - 1) / wire::kChunkPayloadMax);
  for (std::uint16_t i = 0; i < ch.chunk_count; ++i) {
    ch.h.seq = 100 + i;
    ch.chunk_index = i;
    ch.offset = static_cast<std::uint32_t>(i * wire::kChunkPayloadMax);
    ch.length = static_cast<std::uint32_t>(std::min<std::size_t>(wire::kChunkPayloadMax, total - ch.offset));
    srv.send_to(buf.data(), wire::encode(ch, frame.data + ch.offset, kSession, buf.data()), from);
  }
}

TEST(CameraLink, OversizedOverlappingAndDuplicateChunksAreRejectedAndMemoryStaysFixed) {
  const cv::Mat frame = random_frame(640, 480, 9);
  UdpSocket srv;
  srv.bind("127.0.0.1", 0);
  std::uint64_t sent_bad = 0;
  std::thread t([&] {
    hostile_answer(srv, frame, [&](std::uint32_t id, const sockaddr_in& to, std::uint8_t* buf) {
      std::vector<std::uint8_t> junk(wire::kChunkPayloadMax, 0xEE);
      wire::FrameChunkHeader ch;
      ch.request_id = id;
      ch.frame_id = 1;
      auto send = [&](const wire::FrameChunkHeader& c) {
        srv.send_to(buf, wire::encode(c, junk.data(), kSession, buf), to);
        ++sent_bad;
      };
      // A frame of 65535 x 65535 (4 GiB): larger than the configured camera.
      ch.width = 65535;
      ch.height = 65535;
      ch.chunk_count = 65535;
      ch.chunk_index = 0;
      ch.offset = 0;
      ch.length = 8192;
      send(ch);
      // The true frame's geometry, but overlapping chunks: offset 100 into chunk 0, a
      // short chunk, and a chunk whose offset is not its index's.
      ch.width = 640;
      ch.height = 480;
      ch.chunk_count = 38;
      ch.offset = 100;
      send(ch);
      ch.offset = 0;
      ch.length = 4000;
      send(ch);
      ch.chunk_index = 2;
      ch.offset = 8192;
      ch.length = 8192;
      send(ch);
      // A chunk count that does not match the size.
      ch.chunk_index = 0;
      ch.offset = 0;
      ch.chunk_count = 39;
      send(ch);
    });
  });
  CameraClient client("127.0.0.1", srv.local_port(), kSession, 640, 480);
  const std::size_t bytes_before = client.buffer_bytes();
  const std::optional<cv::Mat> got = client.capture(2000 * kMs);
  t.join();
  ASSERT_TRUE(got.has_value());
  EXPECT_TRUE(identical(*got, frame));
  EXPECT_EQ(sent_bad, 5u);
  EXPECT_EQ(client.counters().bad_chunks, 5u);
  EXPECT_EQ(client.buffer_bytes(), bytes_before);
  EXPECT_LE(client.buffer_bytes(), 4u * 640u * 480u);  // three frame buffers and a datagram
}

TEST(CameraLink, AFloodOfStaleChunksCannotHoldCapturePastItsTimeout) {
  UdpSocket srv;
  srv.bind("127.0.0.1", 0);
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> flood{0};
  std::thread t([&] {
    ASSERT_TRUE(srv.wait_readable(2000 * kMs));
    std::uint8_t req[256];
    sockaddr_in from{};
    (void)srv.receive(req, sizeof req, &from);
    std::vector<std::uint8_t> buf(wire::kChunkMaxBytes), px(100, 1);
    wire::FrameChunkHeader ch;
    ch.request_id = 999;  // never asked for
    ch.width = 10;
    ch.height = 10;
    ch.chunk_count = 1;
    ch.length = 100;
    const std::size_t n = wire::encode(ch, px.data(), kSession, buf.data());
    while (!stop.load()) {
      srv.send_to(buf.data(), n, from);
      ++flood;
    }
  });
  CameraClient client("127.0.0.1", srv.local_port(), kSession, 640, 480);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(client.capture(50 * kMs).has_value());
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  stop = true;
  t.join();
  EXPECT_GT(flood.load(), 100u);
  EXPECT_GT(client.counters().stale_chunks, 0u);
  EXPECT_LT(ms, 300.0);  // the deadline is checked on every chunk (generous: this machine stalls)
  std::printf("[          ] capture(50 ms) under a flood of %llu stale chunks returned after %.1f ms\n",
              static_cast<unsigned long long>(flood.load()), ms);
}

TEST(CameraLink, MonotonicClockAdvances) {
  const std::int64_t a = monotonic_ns();
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const std::int64_t b = monotonic_ns();
  EXPECT_GE(b - a, 2 * kMs);
}
