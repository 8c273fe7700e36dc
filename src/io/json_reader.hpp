#pragma once
// Typed, path-aware access to one JSON object of a scenario. Every error
// names the JSON path; unknown keys are errors with a "did you mean".
#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "traj/io/error.hpp"
#include "traj/io/units.hpp"
#include "traj/vec.hpp"

namespace traj::io::detail {

using json = nlohmann::json;

std::string join_path(std::string_view parent, std::string_view key);
std::string describe(const json& j);  // "a string", "an array", ...
// io::closest over a list written in place.
inline std::string closest(std::string_view word, std::initializer_list<std::string_view> candidates) {
  return io::closest(word, std::span<const std::string_view>(candidates.begin(), candidates.size()));
}

class Reader {
 public:
  // `j` must be an object (else InputError naming `path`).
  Reader(const json& j, std::string path, UnitSystem units);

  // Rejects keys not in `keys`, suggesting the closest one.
  void allow(std::span<const std::string_view> keys) const;
  void allow(std::initializer_list<std::string_view> keys) const {
    allow(std::span<const std::string_view>(keys.begin(), keys.size()));
  }

  bool has(std::string_view key) const;
  std::string path(std::string_view key) const { return join_path(path_, key); }
  const std::string& path() const { return path_; }
  UnitSystem units() const { return units_; }
  const json& at(std::string_view key) const;

  // A number in the unit system, or a string with a unit; SI result, finite.
  double quantity(std::string_view key, Dim d) const;
  std::optional<double> opt_quantity(std::string_view key, Dim d) const;
  double quantity_or(std::string_view key, Dim d, double fallback_si) const;
  Vec3 vec3(std::string_view key, Dim d) const;
  std::string string(std::string_view key) const;
  std::optional<std::string> opt_string(std::string_view key) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  long integer_or(std::string_view key, long fallback) const;
  Reader object(std::string_view key) const;

  [[noreturn]] void fail(std::string_view key, std::string_view what) const;

 private:
  const json* find(std::string_view key) const;  // the value at key, nullptr when absent; throws for null

  const json& j_;
  const json::object_t* object_ = nullptr;
  // A small object's keys and values side by side: a scenario asks for many
  // keys an object does not have, and a short scan answers faster than the map.
  static constexpr std::size_t kFlat = 8;
  struct Entry {
    std::string_view key;
    const json* value;
  };
  std::array<Entry, kFlat> flat_{};
  std::size_t flat_size_ = 0;  // kFlat + 1: the object is larger, ask the map
  std::string path_;
  UnitSystem units_;
};

// An SI value in the unit system, for messages: "3 ft/s", "0.5".
std::string show_quantity(double si, Dim d, UnitSystem u);

// A value (number or string with unit) at `path`, SI.
double quantity_value(const json& v, Dim d, UnitSystem u, const std::string& path);

}  // namespace traj::io::detail
