// The standard drag functions (data/g1.csv, ...), built into the program by
// CMake and read by the one Cd-table parser, each on its first use.
#include <array>
#include <cctype>
#include <mutex>

#include "traj/io/tables.hpp"

namespace traj::io {

namespace {

struct Embedded {
  std::string_view name;  // "G7"
  std::string_view file;  // "data/g7.csv", for messages
  std::string_view text;
};

constexpr Embedded kEmbedded[] = {
#include "traj_drag_functions.inc"
};
constexpr std::size_t kCount = std::size(kEmbedded);

constexpr std::array<std::string_view, kCount> names() {
  std::array<std::string_view, kCount> out{};
  for (std::size_t i = 0; i < kCount; ++i) out[i] = kEmbedded[i].name;
  return out;
}
constexpr std::array kNames = names();

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}

}  // namespace

std::span<const std::string_view> standard_drag_function_names() { return kNames; }

std::string_view standard_drag_function_name(std::string_view name) {
  for (const Embedded& e : kEmbedded)
    if (same_name(name, e.name)) return e.name;
  return {};
}

const TableCd* standard_drag_function(std::string_view name) {
  // Each table is parsed on its own first use: a G7 scenario reads data/g7.csv alone.
  static std::array<std::once_flag, kCount> once;
  static std::array<TableCd, kCount> tables;
  for (std::size_t i = 0; i < kCount; ++i) {
    if (!same_name(name, kEmbedded[i].name)) continue;
    std::call_once(once[i], [i] { tables[i] = parse_cd_table(kEmbedded[i].text, std::string(kEmbedded[i].file)); });
    return &tables[i];
  }
  return nullptr;
}

}  // namespace traj::io
