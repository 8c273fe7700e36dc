#pragma once
// Errors the io layer reports to the user, each mapped to a documented exit code.
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

// Messages are one line: control characters (a newline inside a quoted
// string or a file name) are shown as \n, \t, \xNN. Idempotent, so a message
// may be wrapped in another one.
inline std::string one_line(std::string_view s) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\r') {
      out += "\\r";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += ch;
    }
  }
  return out;
}

// A user's text for a message: at most 64 characters, longer ones cut with "...".
std::string clip(std::string_view text);

// The candidate closest to `word` within a small edit distance, for a "did
// you mean" (unknown keys, subcommands, options, names), or "" when none is close.
std::string closest(std::string_view word, std::span<const std::string_view> candidates);

// Invalid input: the message names the JSON path or the file and line. Exit 2.
struct InputError : std::runtime_error {
  explicit InputError(std::string_view what, bool unreadable = false)
      : std::runtime_error(one_line(what)), unreadable_file(unreadable) {}
  // The input names a file (a motor, a C_D table) that could not be read: exit 3, as for an
  // unreadable input file (README, Exit codes); in a batch it is that entry's error, as any.
  // A message that wraps this one keeps it (`InputError(text, e.unreadable_file)`).
  bool unreadable_file = false;
};

// A file could not be read or written. Exit 3.
struct IoError : std::runtime_error {
  explicit IoError(std::string_view what) : std::runtime_error(one_line(what)) {}
};

}  // namespace io
}  // namespace traj
