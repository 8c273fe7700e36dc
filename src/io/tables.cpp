#include "traj/io/tables.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"

namespace traj::io {

// The installed data directory (CMake: CMAKE_INSTALL_FULL_DATADIR/traj/data).
#ifndef TRAJ_INSTALL_DATADIR
#define TRAJ_INSTALL_DATADIR "/usr/local/share/traj/data"
#endif

std::vector<std::string> data_search_path() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("TRAJ_DATA_PATH")) {
    const std::string_view all(env);
    for (std::size_t start = 0; start <= all.size();) {
      std::size_t colon = all.find(':', start);
      if (colon == std::string_view::npos) colon = all.size();
      if (colon > start) dirs.emplace_back(all.substr(start, colon - start));
      start = colon + 1;
    }
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path().parent_path() / "share" / "traj" / "data").string());
  if (dirs.empty() || dirs.back() != TRAJ_INSTALL_DATADIR) dirs.emplace_back(TRAJ_INSTALL_DATADIR);
  return dirs;
}

std::string find_data_file(const std::string& name, const std::string& base_dir) {
  const std::filesystem::path p(name);
  if (name.empty() || p.is_absolute()) return name;
  const std::string first = base_dir.empty() ? name : (std::filesystem::path(base_dir) / p).string();
  std::error_code ec;
  if (std::filesystem::exists(first, ec)) return first;
  for (const std::string& dir : data_search_path()) {
    const std::filesystem::path c = std::filesystem::path(dir) / p;
    if (std::filesystem::is_regular_file(c, ec)) return c.string();
  }
  return first;
}

namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == ';' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && !(line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == ';' || line[i] == '\r')) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// A header as it appears in a message: at most 40 characters, or "" when it
// holds anything but printable ASCII (a binary file is not echoed).
std::string printable(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r' || s.back() == '\t')) s.remove_suffix(1);
  for (const char ch : s) {
    if (ch < 0x20 || ch > 0x7e) return "";
  }
  return s.size() <= 40 ? std::string(s) : std::string(s.substr(0, 37)) + "...";
}

bool parse_double(std::string_view s, double& out) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e;
}

}  // namespace

std::string read_file(const std::string& path) {
  // Bounded: a device or a runaway pipe ("/dev/zero") ends with an error, not an exhausted memory.
  auto read_all = [&](std::istream& in) {
    std::string text;
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
      text.append(buf, static_cast<std::size_t>(in.gcount()));
      if (text.size() > kMaxFileBytes) {
        throw IoError(fmt::format("{}: larger than {} MiB", path, kMaxFileBytes >> 20));
      }
    }
    if (in.bad()) throw IoError(fmt::format("{}: read error", path));
    return text;
  };
  if (path == "-") return read_all(std::cin);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError(fmt::format("{}: cannot read: is a directory", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  return read_all(in);
}

TableCd parse_cd_table(std::string_view text, const std::string& name) {
  TableCd t;
  t.source = name;
  std::size_t line_no = 0;
  bool seen_data = false;
  std::size_t pos = 0;
  // The header names the variable: "re,cd" (the default without a header) or "mach,cd".
  const auto lower = [](std::string_view f) {
    std::string out(f);
    for (char& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return out;
  };
  const char* var = "re";
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const auto fields = split_fields(line);
    if (fields.empty()) {
      if (nl == text.size()) break;
      continue;
    }
    double x = 0.0, cd = 0.0;
    const bool numeric = fields.size() >= 1 && parse_double(fields[0], x);
    if (!numeric && !seen_data && t.cd.empty()) {  // the header row
      seen_data = true;
      const std::string first = lower(fields[0]);
      if (fields.size() != 2 || (first != "re" && first != "mach") || lower(fields[1]) != "cd") {
        const std::string got = printable(line);
        throw InputError(fmt::format("{}:{}: expected the header \"re,cd\" or \"mach,cd\" (the variable, then Cd){}",
                                     name, line_no, got.empty() ? "" : fmt::format(", got \"{}\"", got)));
      }
      if (first == "mach") {
        t.variable = CdVariable::mach;
        var = "mach";
      }
      continue;
    }
    seen_data = true;
    if (fields.size() != 2 || !numeric || !parse_double(fields[1], cd)) {
      throw InputError(fmt::format("{}:{}: expected two numbers \"{},cd\"", name, line_no, var));
    }
    double abscissa = x;
    if (t.variable == CdVariable::re) {
      if (!std::isfinite(x) || !(x > 0.0)) throw InputError(fmt::format("{}:{}: Re must be finite and > 0", name, line_no));
      abscissa = std::log10(x);
    } else {
      if (!std::isfinite(x) || !(x >= 0.0)) {
        throw InputError(fmt::format("{}:{}: Mach must be finite and >= 0", name, line_no));
      }
      // A Reynolds-number table under a "mach" header: Mach numbers this large are not a flight.
      if (x > kMaxTableMach) {
        throw InputError(fmt::format("{}:{}: Mach {} is beyond {} (is this a table of Re under a \"mach,cd\" header?)",
                                     name, line_no, x, kMaxTableMach));
      }
    }
    if (!std::isfinite(cd) || !(cd > 0.0)) throw InputError(fmt::format("{}:{}: Cd must be finite and > 0", name, line_no));
    if (!t.x.empty() && !(abscissa > t.x.back())) {
      throw InputError(fmt::format("{}:{}: {} must increase strictly from row to row", name, line_no,
                                   t.variable == CdVariable::re ? "Re" : "Mach"));
    }
    t.x.push_back(abscissa);
    t.cd.push_back(cd);
    if (nl == text.size()) break;
  }
  if (t.cd.size() < 2) throw InputError(fmt::format("{}: a Cd table needs at least 2 rows", name));
  t.prepare();
  return t;
}

TableCd load_cd_table(const std::string& path) { return parse_cd_table(read_file(path), path); }

}  // namespace traj::io
