// The controller's event log: one JSON object per line, written as events happen (not
// from the real-time thread: its events come through the loop's event queue). Lines are
// whole and flushed one by one, so a log cut short by a crash is still readable.
#pragma once

#include <cstdio>
#include <mutex>
#include <string>

namespace vgrasp {

/// Builds one JSON object: {"event": name, key: value, ...}.
class JsonLine {
 public:
  explicit JsonLine(const std::string& event);
  JsonLine& add(const std::string& key, double v);
  JsonLine& add(const std::string& key, long long v);
  JsonLine& add(const std::string& key, int v) { return add(key, static_cast<long long>(v)); }
  JsonLine& add(const std::string& key, unsigned long long v) { return add(key, static_cast<long long>(v)); }
  JsonLine& add(const std::string& key, unsigned long v) { return add(key, static_cast<long long>(v)); }
  JsonLine& add(const std::string& key, bool v);
  JsonLine& add(const std::string& key, const std::string& v);
  JsonLine& add(const std::string& key, const char* v) { return add(key, std::string(v)); }
  /// `json` is inserted as it is (an object or array already formatted).
  JsonLine& raw(const std::string& key, const std::string& json);
  std::string str() const { return s_ + "}"; }

 private:
  std::string s_;
};

std::string json_escape(const std::string& s);

class EventLog {
 public:
  /// "" : no log; "-" : standard error; otherwise a file (truncated). Throws Error when it cannot be opened.
  explicit EventLog(const std::string& path);
  ~EventLog();
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;
  /// Adds "t" (seconds since the log opened) and writes the line.
  void write(JsonLine line);

 private:
  std::FILE* f_ = nullptr;
  bool owned_ = false;
  std::mutex m_;
  double t0_ = 0;
};

}  // namespace vgrasp
