#include "json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "traj/io/error.hpp"

namespace traj::io::detail {

std::string join_path(std::string_view parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  if (key.empty()) return std::string(parent);  // fail("", ...) names the object itself
  std::string out;
  out.reserve(parent.size() + 1 + key.size());
  out += parent;
  if (key.front() != '[') out += '.';
  out += key;
  return out;
}


std::string describe(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return fmt::format("the string \"{}\"", clip(j.get_ref<const std::string&>()));
    case json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return fmt::format("the number {}", j.dump());
    default: return "an unsupported value";
  }
}

namespace {
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

}  // namespace traj::io::detail

namespace traj::io {

std::string clip(std::string_view text) {
  constexpr std::size_t kMax = 64;
  if (text.size() <= kMax) return std::string(text);
  return fmt::format("{}... ({} characters)", text.substr(0, kMax), text.size());
}

std::string closest(std::string_view word, std::span<const std::string_view> candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (std::string_view c : candidates) {
    const std::size_t d = detail::edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = std::string(c);
    }
  }
  return best;
}

}  // namespace traj::io

namespace traj::io::detail {

namespace {
// quantity_value, with the path built only for a message: `path()` gives it.
template <class Path>
double quantity_at(const json& v, Dim d, UnitSystem u, const Path& path) {
  if (v.is_number()) {
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw InputError(fmt::format("{}: must be finite, got {}", path(), v.dump()));
    const double si = to_si(x, d, u);
    if (!std::isfinite(si)) throw InputError(fmt::format("{}: value out of range, got {}", path(), v.dump()));
    return si;
  }
  if (v.is_string()) return parse_quantity(v.get_ref<const std::string&>(), d, u, path());
  throw InputError(fmt::format("{}: expected a number or a string with a unit, got {}", path(), describe(v)));
}
}  // namespace

double quantity_value(const json& v, Dim d, UnitSystem u, const std::string& path) {
  return quantity_at(v, d, u, [&]() -> const std::string& { return path; });
}

Reader::Reader(const json& j, std::string path, UnitSystem units) : j_(j), path_(std::move(path)), units_(units) {
  if (!j_.is_object()) {
    throw InputError(fmt::format("{}: expected an object, got {}", path_.empty() ? "scenario" : path_, describe(j_)));
  }
  object_ = &j_.get_ref<const json::object_t&>();
  if (object_->size() > kFlat) {
    flat_size_ = kFlat + 1;
    return;
  }
  for (const auto& [k, v] : *object_) flat_[flat_size_++] = Entry{k, &v};
}

void Reader::allow(std::span<const std::string_view> keys) const {
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    const std::string& k = it.key();
    if (std::find(keys.begin(), keys.end(), k) != keys.end()) continue;
    const std::string hint = k.size() <= 64 ? io::closest(k, keys) : std::string();
    if (!hint.empty()) throw InputError(fmt::format("{}: unknown key (did you mean \"{}\"?)", path(k), hint));
    std::string list;
    for (std::string_view c : keys) list += fmt::format("{}{}", list.empty() ? "" : ", ", c);
    throw InputError(fmt::format("{}: unknown key (expected one of: {})", path(clip(k)), list));
  }
}

const json* Reader::find(std::string_view key) const {
  const json* v = nullptr;
  if (flat_size_ <= kFlat) {
    for (std::size_t i = 0; i < flat_size_; ++i) {
      const Entry& e = flat_[i];
      if (e.key.size() == key.size() && e.key == key) v = e.value;
    }
  } else {
    const auto it = object_->find(key);  // std::less<>: no std::string made for the key
    if (it != object_->end()) v = &it->second;
  }
  // null is no value of any key (the schema allows it nowhere): an error, not
  // the default, which is what leaving the key out means.
  if (v && v->is_null()) fail(key, "null is not a value (leave the key out for its default)");
  return v;
}

bool Reader::has(std::string_view key) const { return find(key) != nullptr; }

const json& Reader::at(std::string_view key) const {
  if (const json* v = find(key)) return *v;
  throw InputError(fmt::format("{}: required", path(key)));
}

double Reader::quantity(std::string_view key, Dim d) const {
  return quantity_at(at(key), d, units_, [&] { return path(key); });
}

std::optional<double> Reader::opt_quantity(std::string_view key, Dim d) const {
  const json* v = find(key);
  if (!v) return std::nullopt;
  return quantity_at(*v, d, units_, [&] { return path(key); });
}

double Reader::quantity_or(std::string_view key, Dim d, double fallback_si) const {
  return opt_quantity(key, d).value_or(fallback_si);
}

Vec3 Reader::vec3(std::string_view key, Dim d) const {
  const json& v = at(key);
  if (!v.is_array() || v.size() != 3) {
    throw InputError(fmt::format("{}: expected an array of 3 numbers [x, y, z], got {}", path(key), describe(v)));
  }
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    out[i] = quantity_at(v[static_cast<std::size_t>(i)], d, units_, [&] { return fmt::format("{}[{}]", path(key), i); });
  }
  return out;
}

std::string Reader::string(std::string_view key) const {
  const json& v = at(key);
  if (!v.is_string()) throw InputError(fmt::format("{}: expected a string, got {}", path(key), describe(v)));
  return v.get<std::string>();
}

std::optional<std::string> Reader::opt_string(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return string(key);
}

bool Reader::boolean_or(std::string_view key, bool fallback) const {
  const json* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) throw InputError(fmt::format("{}: expected true or false, got {}", path(key), describe(*v)));
  return v->get<bool>();
}

long Reader::integer_or(std::string_view key, long fallback) const {
  const json* found = find(key);
  if (!found) return fallback;
  const json& v = *found;
  if (v.is_number_integer() || v.is_number_unsigned()) {
    if (v.is_number_unsigned() && v.get<unsigned long long>() > 1'000'000'000'000ULL) fail(key, "too large");
    return v.get<long>();
  }
  if (v.is_number_float()) {
    const double x = v.get<double>();
    if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e12) return static_cast<long>(x);
  }
  throw InputError(fmt::format("{}: expected a whole number, got {}", path(key), describe(v)));
}

Reader Reader::object(std::string_view key) const { return Reader(at(key), path(key), units_); }

void Reader::fail(std::string_view key, std::string_view what) const {
  throw InputError(fmt::format("{}: {}", path(key), what));
}

std::string show_quantity(double si, Dim d, UnitSystem u) {
  const std::string_view sym = unit_symbol(d, u);
  const double v = from_si(si, d, u);
  return sym.empty() ? fmt::format("{:g}", v) : fmt::format("{:g} {}", v, sym);
}

}  // namespace traj::io::detail
