#include "driver/fault.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <utility>

#include "core/errors.h"

namespace vgrasp {

namespace {

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

void FaultRates::validate() const {
  const std::pair<const char*, double> rates[] = {
      {"loss", loss}, {"delay", delay}, {"duplicate", duplicate}, {"reorder", reorder}, {"corrupt", corrupt}};
  for (const auto& [name, v] : rates)
    if (!(v >= 0 && v <= 1)) throw InputError(std::string("faults: ") + name + " must be within 0..1, got " + num(v));
  if (!(std::isfinite(delay_ms) && delay_ms >= 0))
    throw InputError("faults: delay_ms must be a non-negative number of milliseconds, got " + num(delay_ms));
}

FaultyLink::FaultyLink(UdpSocket& socket, const FaultRates& rates, std::uint64_t seed)
    : sock_(socket), rates_(rates), rng_(seed) {
  rates_.validate();
}

bool FaultyLink::chance(double p) noexcept {
  if (!(p > 0)) return false;  // no draw: a rate of 0 leaves the others' draws unchanged
  if (p >= 1) return true;
  return static_cast<double>(rng_() >> 11) * 0x1.0p-53 < p;
}

void FaultyLink::flip_bit(std::uint8_t* data, std::size_t n) noexcept {
  if (n == 0) return;
  const std::uint64_t bit = rng_() % (static_cast<std::uint64_t>(n) * 8);
  data[bit / 8] = static_cast<std::uint8_t>(data[bit / 8] ^ (1u << (bit % 8)));
}

FaultyLink::Held* FaultyLink::slot() noexcept {
  for (Held& h : held_)
    if (!h.used) return &h;
  return nullptr;
}

void FaultyLink::transmit(const std::uint8_t* data, std::size_t n, const sockaddr_in& to, int copies,
                          bool release) noexcept {
  for (int i = 0; i < copies; ++i)
    if (sock_.send_to(data, n, to)) ++c_.sent;
  if (release) release_reordered();
}

void FaultyLink::release_reordered() noexcept {
  for (;;) {
    Held* first = nullptr;
    for (Held& h : held_)
      if (h.used && h.reorder && (first == nullptr || h.order < first->order)) first = &h;
    if (first == nullptr) return;
    transmit(first->bytes.data(), first->n, first->to, first->copies, false);
    first->used = false;
  }
}

void FaultyLink::send_to(const std::uint8_t* data, std::size_t n, const sockaddr_in& to, std::int64_t now_ns) noexcept {
  ++c_.offered;
  if (n > wire::kChunkMaxBytes) {  // too large to hold or copy: passes unfaulted
    transmit(data, n, to, 1, true);
    return;
  }
  if (chance(rates_.loss)) {
    ++c_.dropped;
    return;
  }
  const std::uint8_t* bytes = data;
  if (chance(rates_.corrupt)) {
    std::memcpy(scratch_.data(), data, n);
    flip_bit(scratch_.data(), n);
    bytes = scratch_.data();
    ++c_.corrupted;
  }
  int copies = 1;
  if (chance(rates_.duplicate)) {
    copies = 2;
    ++c_.duplicated;
  }
  const bool delay = chance(rates_.delay);
  const bool reorder = !delay && chance(rates_.reorder);
  if (delay) ++c_.delayed;
  if (reorder) ++c_.reordered;
  if (delay || reorder) {
    if (Held* h = slot()) {
      std::memcpy(h->bytes.data(), bytes, n);
      h->n = n;
      h->to = to;
      h->due_ns = now_ns + static_cast<std::int64_t>(std::llround(rates_.delay_ms * 1e6));
      h->order = next_order_++;
      h->copies = copies;
      h->reorder = reorder;
      h->used = true;
      return;
    }
    // No room to hold it: it goes now (and was counted anyway).
  }
  transmit(bytes, n, to, copies, true);
}

void FaultyLink::flush(std::int64_t now_ns) noexcept {
  for (;;) {
    Held* first = nullptr;
    for (Held& h : held_)
      if (h.used && !h.reorder && h.due_ns <= now_ns &&
          (first == nullptr || h.due_ns < first->due_ns || (h.due_ns == first->due_ns && h.order < first->order)))
        first = &h;
    if (first == nullptr) return;
    first->used = false;  // its bytes stay valid: release_reordered only touches reorder slots
    transmit(first->bytes.data(), first->n, first->to, first->copies, true);
  }
}

bool FaultyLink::filter_received(std::uint8_t* data, std::size_t n) noexcept {
  ++c_.offered;
  if (chance(rates_.loss)) {
    ++c_.dropped;
    return false;
  }
  if (chance(rates_.corrupt)) {
    flip_bit(data, n);
    ++c_.corrupted;
  }
  return true;
}

}  // namespace vgrasp
