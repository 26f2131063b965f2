// The controller's event log: one JSON object per line, written as events happen (not
// from the real-time thread: its events come through the loop's event queue). Lines are
// whole and flushed one by one, so a log cut short by a crash is still readable.
#pragma once

#include <cstdio>
#include <mutex>
#include <string>

#include "driver/link.h"

namespace vgrasp {

/// One JSON object built field by field (non-finite numbers become null).
class JsonObject {
 public:
  JsonObject& add(const std::string& key, double v);
  JsonObject& add(const std::string& key, long long v) { return raw(key, std::to_string(v)); }
  JsonObject& add(const std::string& key, int v) { return add(key, static_cast<long long>(v)); }
  JsonObject& add(const std::string& key, unsigned long long v) { return raw(key, std::to_string(v)); }
  JsonObject& add(const std::string& key, unsigned long v) { return raw(key, std::to_string(v)); }
  JsonObject& add(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
  JsonObject& add(const std::string& key, const std::string& v);
  JsonObject& add(const std::string& key, const char* v) { return add(key, std::string(v)); }
  /// `json` is inserted as it is (an object or array already formatted).
  JsonObject& raw(const std::string& key, const std::string& json);
  std::string str() const { return s_.empty() ? "{}" : s_ + "}"; }

 private:
  std::string s_;
};

/// An event of the log: {"event": name, key: value, ...}.
class JsonLine : public JsonObject {
 public:
  explicit JsonLine(const std::string& event) { add("event", event); }
};

/// The counters of a link (docs/protocol.md) as a JSON object.
std::string link_counters_json(const wire::LinkCounters& c);

std::string json_escape(const std::string& s);

class EventLog {
 public:
  /// "" : no log; "-" : standard error; otherwise a file (truncated). Throws Error when it cannot be opened.
  explicit EventLog(const std::string& path);
  ~EventLog();
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;
  /// Adds "t" (seconds since the log opened) and writes the line.
  void write(JsonObject line);

 private:
  std::FILE* f_ = nullptr;
  bool owned_ = false;
  std::mutex m_;
  double t0_ = 0;
};

}  // namespace vgrasp
