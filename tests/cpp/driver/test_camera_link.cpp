// The camera channel over loopback: a 640 x 480 frame arrives bit for bit (and so do
// twenty in a row); a frame with a lost or corrupt chunk is dropped whole within the
// timeout and the next request succeeds; chunks of an earlier request are ignored.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <random>
#include <thread>

#include "core/errors.h"
#include "driver/camera_link.h"
#include "driver/fault.h"

using namespace vgrasp;

namespace {

constexpr std::int64_t kMs = 1'000'000;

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
  CameraClient client("127.0.0.1", server.port());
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
  CameraClient client("localhost", server.port());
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
  const cv::Mat tiny = random_frame(3, 2, 3);  // one chunk of 6 bytes
  const cv::Mat exact = random_frame(8192, 2, 4);  // exactly two full chunks
  const cv::Mat* frames[] = {&roi, &tiny, &exact};
  ServerThread server(3, [&](CameraServer& s, int i, std::uint32_t id, const sockaddr_in& from) {
    s.send_frame(*frames[i], id, 0, from);
  });
  CameraClient client("127.0.0.1", server.port());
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
  CameraClient client("127.0.0.1", server.port());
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
  CameraClient client("127.0.0.1", server.port());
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
  CameraClient client("127.0.0.1", server.port());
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
  CameraClient client("127.0.0.1", dead_port);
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

TEST(CameraLink, MonotonicClockAdvances) {
  const std::int64_t a = monotonic_ns();
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const std::int64_t b = monotonic_ns();
  EXPECT_GE(b - a, 2 * kMs);
}
