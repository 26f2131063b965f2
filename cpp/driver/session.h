// The long-term key of the authenticated link (docs/protocol.md, "Keys"): a key file holds
// 32 random bytes as 64 hexadecimal digits and a newline, readable by its owner only.
// Both ends load the same file; `vgrasp-hand-emulator --keygen FILE` makes one. Not for the
// real-time path (file I/O, exceptions).
#pragma once

#include <string>

#include "driver/protocol.h"

namespace vgrasp {

/// Reads a key file. Throws InputError (missing, unreadable, not 64 hex digits, or
/// readable or writable by group or others: "chmod 600 FILE").
wire::MacKey load_key_file(const std::string& path);

/// Writes a fresh random key to `path` (created with mode 0600; an existing file is never
/// overwritten). Throws InputError.
void write_key_file(const std::string& path);

/// Where a link's key comes from: a key file, or --insecure (the all-zero key everyone
/// knows). Exactly one of them; throws InputError naming the fix otherwise, its message
/// prefixed with "who: " (nothing for an empty `who`).
wire::MacKey resolve_link_key(const std::string& key_file, bool insecure, const char* who);

}  // namespace vgrasp
