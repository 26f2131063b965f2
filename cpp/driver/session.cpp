#include "driver/session.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/errors.h"

namespace vgrasp {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string octal_mode(mode_t m) {
  char b[8];
  std::snprintf(b, sizeof b, "%04o", static_cast<unsigned>(m & 07777));
  return b;
}

}  // namespace

wire::MacKey load_key_file(const std::string& path) {
  const std::string what = "key file " + path;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(what + ": cannot open it: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(what + ": not a regular file");
  }
  if ((st.st_mode & 077) != 0) {
    ::close(fd);
    throw InputError(what + ": its mode " + octal_mode(st.st_mode) +
                     " lets group or others read or change it; run chmod 600 " + path);
  }
  char text[2 * wire::kKeyBytes + 4] = {};
  const ssize_t n = ::read(fd, text, sizeof text);
  ::close(fd);
  std::size_t len = n > 0 ? static_cast<std::size_t>(n) : 0;
  while (len > 0 && (text[len - 1] == '\n' || text[len - 1] == '\r')) --len;
  if (len != 2 * wire::kKeyBytes)
    throw InputError(what + ": expected 64 hexadecimal digits (vgrasp-hand-emulator --keygen FILE makes one)");
  wire::MacKey key;
  for (std::size_t i = 0; i < wire::kKeyBytes; ++i) {
    const int hi = hex_digit(text[2 * i]), lo = hex_digit(text[2 * i + 1]);
    if (hi < 0 || lo < 0)
      throw InputError(what + ": expected 64 hexadecimal digits (vgrasp-hand-emulator --keygen FILE makes one)");
    key.bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return key;
}

void write_key_file(const std::string& path) {
  wire::crypto_init();
  wire::MacKey key;
  static_assert(wire::kKeyBytes == 2 * wire::kNonceBytes, "a key is two nonces' worth of random bytes");
  wire::Nonce a, b;
  wire::random_nonce(a);
  wire::random_nonce(b);
  std::memcpy(key.bytes.data(), a.data(), a.size());
  std::memcpy(key.bytes.data() + a.size(), b.data(), b.size());
  char text[2 * wire::kKeyBytes + 1];
  static const char* const kHex = "0123456789abcdef";
  for (std::size_t i = 0; i < wire::kKeyBytes; ++i) {
    text[2 * i] = kHex[key.bytes[i] >> 4];
    text[2 * i + 1] = kHex[key.bytes[i] & 15];
  }
  text[2 * wire::kKeyBytes] = '\n';
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw InputError("key file " + path + ": cannot create it: " + std::strerror(errno));
  const ssize_t w = ::write(fd, text, sizeof text);
  const bool ok = w == static_cast<ssize_t>(sizeof text) && ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) {
    ::unlink(path.c_str());
    throw InputError("key file " + path + ": cannot write it");
  }
}

wire::MacKey resolve_link_key(const std::string& key_file, bool insecure, const char* who_) {
  wire::crypto_init();
  const std::string who = *who_ ? std::string(who_) + ": " : std::string();
  if (insecure && !key_file.empty()) throw InputError(who + "give a key file or --insecure, not both");
  if (insecure) return wire::insecure_key();
  if (key_file.empty())
    throw InputError(who +
                     "the UDP link needs a shared key: --key FILE or driver.key_file (make one with "
                     "vgrasp-hand-emulator --keygen FILE), or --insecure for lab debugging");
  return load_key_file(key_file);
}

}  // namespace vgrasp
