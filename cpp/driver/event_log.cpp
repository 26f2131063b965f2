#include "driver/event_log.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "core/errors.h"

namespace vgrasp {

namespace {
double wall_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

std::string json_escape(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        o += "\\\"";
        break;
      case '\\':
        o += "\\\\";
        break;
      case '\n':
        o += "\\n";
        break;
      case '\t':
        o += "\\t";
        break;
      case '\r':
        o += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

JsonObject& JsonObject::add(const std::string& key, double v) {
  if (!std::isfinite(v)) return raw(key, "null");
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return raw(key, b);
}
JsonObject& JsonObject::add(const std::string& key, const std::string& v) { return raw(key, json_escape(v)); }
JsonObject& JsonObject::raw(const std::string& key, const std::string& json) {
  s_ += s_.empty() ? "{" : ", ";
  s_ += json_escape(key) + ": " + json;
  return *this;
}

std::string link_counters_json(const wire::LinkCounters& c) {
  return JsonObject()
      .add("received", c.received)
      .add("accepted", c.accepted)
      .add("corrupt", c.corrupt)
      .add("bad_version", c.bad_version)
      .add("wrong_type", c.wrong_type)
      .add("duplicate", c.duplicate)
      .add("reordered", c.reordered)
      .add("late", c.late)
      .add("unauthenticated", c.unauthenticated)
      .add("seq_jump", c.seq_jump)
      .add("off_clock", c.off_clock)
      .add("clock_steps", c.clock_steps)
      .str();
}

EventLog::EventLog(const std::string& path) : t0_(wall_now()) {
  if (path.empty()) return;
  if (path == "-") {
    f_ = stderr;
    return;
  }
  f_ = std::fopen(path.c_str(), "w");
  if (f_ == nullptr) throw InputError("event log: cannot write " + path + ": " + std::strerror(errno));
  owned_ = true;
}

EventLog::~EventLog() {
  if (owned_ && f_ != nullptr) std::fclose(f_);
}

void EventLog::write(JsonObject line) {
  if (f_ == nullptr) return;
  std::ostringstream t;
  t.precision(6);
  t << std::fixed << wall_now() - t0_;
  line.raw("t", t.str());
  const std::string s = line.str();
  std::lock_guard<std::mutex> lock(m_);
  std::fputs(s.c_str(), f_);
  std::fputc('\n', f_);
  std::fflush(f_);
}

}  // namespace vgrasp
