#include "traj/io/parameters.hpp"

#include <cmath>
#include <cstdint>
#include <optional>

#include <fmt/format.h>

#include "scenario_detail.hpp"
#include "scenario_values.hpp"
#include "scenario_zero.hpp"
#include "traj/io/error.hpp"

namespace traj::io {

using detail::json;

struct Varier::Impl {
  json doc;  // after the user's overrides
  SourceInfo src;
  Scenario base;
  std::vector<std::string> paths;
  std::vector<std::optional<detail::ValueSetter>> setters;
  bool direct = true;  // every path has a setter
  // The rifle's zero: the base scenario's solved bore angle above the line of
  // sight (rad), which every point flies with, unless a path moves the zero
  // (detail::moves_zero): then each point solves its own.
  std::optional<double> zero_sight_angle;
  bool rezero = false;

  // A point derived (its bore along the line of sight, if it has a zero): zeroed as the rule says.
  void zero(Scenario& s) const { detail::zero_point(s, zero_sight_angle, rezero); }

  // --set's route: the values as overrides on the document, parsed again.
  Scenario reparse(const std::vector<double>& values) const {
    json d = doc;
    for (std::size_t i = 0; i < paths.size(); ++i) {
      detail::apply_scenario_override(d, Override{paths[i], fmt::format("{}", values[i])});
    }
    try {
      Scenario s = detail::build_scenario(d, "", src, 0, false);
      zero(s);
      return s;
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", src.name, e.what()), e.unreadable_file);
    }
  }
};

namespace {

// Whether the document has a value at the dotted path (an array index as a number).
bool has_path(const json& doc, const std::string& path) {
  const json* node = &doc;
  for (std::size_t start = 0; start <= path.size();) {
    std::size_t dot = path.find('.', start);
    if (dot == std::string::npos) dot = path.size();
    const std::string part = path.substr(start, dot - start);
    start = dot + 1;
    if (node->is_object()) {
      const auto it = node->find(part);
      if (it == node->end()) return false;
      node = &*it;
    } else if (node->is_array() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos) {
      const std::size_t k = std::stoul(part);
      if (k >= node->size()) return false;
      node = &(*node)[k];
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

Varier::Varier(const std::string& text, const SourceInfo& src, const std::vector<Override>& overrides,
               const std::vector<std::string>& paths, const std::vector<std::string>& what)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.src = src;
  m.paths = paths;
  m.doc = detail::parse_document(text, src.name);
  if (!m.doc.is_object()) {
    throw InputError(fmt::format("{}: expected one scenario object, got {}", src.name, detail::describe(m.doc)));
  }
  try {
    for (const Override& o : overrides) detail::apply_scenario_override(m.doc, o);
    m.base = detail::build_scenario(m.doc, "", src, 0, false);
    if (m.base.values->launch.zero) m.zero_sight_angle = detail::solve_zero(m.base);  // once, on the nominal scenario
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", src.name, e.what()), e.unreadable_file);
  }
  for (const std::string& path : paths) {
    m.setters.push_back(detail::value_setter(*m.base.values, path));
    m.direct = m.direct && m.setters.back().has_value();
    m.rezero = m.rezero || detail::moves_zero(path);
  }
  // A path no setter knows is tried once now, with a number, on the nominal
  // document: keys, types and forms are the parser's (read_values) and do
  // not depend on the number, so a path that fails here (wind.from with the
  // wind a vector, a key that takes no number) fails at every point. It is
  // one error before the first point, naming the option. What depends on the
  // value (a range, derive()'s checks) is each point's.
  // The same for what the path needs beside it (wind.speed needs wind.from): a
  // derivation with the number that fails on another key than the varied one
  // fails at every point too; one that fails on the varied key is the
  // number's own (a range), left to each point.
  for (std::size_t i = 0; i < paths.size(); ++i) {
    json d = m.doc;
    const std::string option = i < what.size() ? what[i] : fmt::format("--vary {}", paths[i]);
    try {
      detail::apply_scenario_override(d, Override{paths[i], "1"});
      if (!m.setters[i]) (void)detail::read_values(d, "", src, 0);
    } catch (const InputError& e) {
      std::string why = e.what();
      // apply_scenario_override's "--set PATH: ...": the option here is not --set.
      if (const std::string set = fmt::format("--set {}: ", paths[i]); why.starts_with(set)) why.erase(0, set.size());
      throw InputError(fmt::format("{}: {} cannot be varied in {}: {}", option, paths[i], src.name, why));
    }
    // Only a path the scenario lacks (the nominal derives with its own value), and only
    // when neither 1 nor 0 derive: a contradiction of one value ("dropped" with an
    // angle of 1) is that point's.
    if (has_path(m.doc, paths[i])) continue;
    std::optional<InputError> structural;
    for (const char* value : {"1", "0"}) {
      json dv = m.doc;
      detail::apply_scenario_override(dv, Override{paths[i], value});
      try {
        (void)detail::build_scenario(dv, "", SourceInfo{"", src.base_dir}, 0, false);
        structural.reset();
        break;
      } catch (const InputError& e) {
        std::string why = e.what();
        if (why.starts_with(":1: ")) why.erase(0, 4);  // the line of the empty source name
        if (why.starts_with(": ")) why.erase(0, 2);
        if (why.starts_with(paths[i] + ":") || why.starts_with(paths[i] + " ")) break;  // the number's own error
        structural.emplace(fmt::format("{}: {} cannot be varied in {}: {}", option, paths[i], src.name, why),
                           e.unreadable_file);
      }
    }
    if (structural) throw *structural;
  }
}

Varier::~Varier() = default;
Varier::Varier(Varier&&) noexcept = default;

const Scenario& Varier::base() const { return impl_->base; }

std::string Varier::digest() const {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a offset basis and prime (64-bit)
  for (const char c : impl_->doc.dump()) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", h);
}
const std::vector<std::string>& Varier::paths() const { return impl_->paths; }
bool Varier::direct(std::size_t i) const { return impl_->setters.at(i).has_value(); }

std::optional<Dim> Varier::dim(std::size_t i) const {
  const Impl& m = *impl_;
  return m.setters.at(i) ? std::optional<Dim>(m.setters[i]->dim) : detail::path_dimension(m.paths[i]);
}

double Varier::value(std::size_t i, std::string_view text, std::string_view what) const {
  const Impl& m = *impl_;
  const std::optional<QuantityText> q = split_quantity(text);
  const std::optional<Dim> d = dim(i);
  if (q && q->unit.empty() && std::isfinite(q->number)) return q->number;
  if (!d) {
    if (q && !q->unit.empty()) {
      throw InputError(
          fmt::format("{}: {} takes a bare number (no unit is known for it), got \"{}\"", what, m.paths[i], text));
    }
    return parse_quantity(text, Dim::none, m.base.units, what);  // its message for what is no number
  }
  (void)parse_quantity(text, *d, m.base.units, what);  // its messages: no number, a unit of another dimension
  // The number times its unit in the system's unit, so that "30 deg" is 30 exactly.
  const double per_unit =
      parse_quantity(fmt::format("1 {}", q->unit), *d, m.base.units, what) / system_factor(*d, m.base.units);
  const double v = q->number * per_unit;
  if (!std::isfinite(v)) throw InputError(fmt::format("{}: value out of range, got \"{}\"", what, text));
  return v;
}

void Varier::apply(const std::vector<double>& values, Scenario& out) const {
  const Impl& m = *impl_;
  if (!m.direct) {
    out = m.reparse(values);
    return;
  }
  auto v = std::make_shared<detail::ScenarioValues>(*m.base.values);
  for (std::size_t i = 0; i < m.paths.size(); ++i) {
    const double si = to_si(values[i], m.setters[i]->dim, v->units);
    if (!std::isfinite(si)) {
      out = m.reparse(values);  // the parser's message for a value out of range
      return;
    }
    (*m.setters[i])(*v, si);
  }
  try {
    out = detail::derive(*v);
    out.values = std::move(v);
    m.zero(out);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", m.src.name, e.what()), e.unreadable_file);
  }
}

LaunchFamily launch_family(const Scenario& s) {
  std::shared_ptr<const detail::ScenarioValues> base = s.values;
  return [base](const LaunchPolar& l, std::optional<double> target_height) -> std::optional<Problem> {
    detail::ScenarioValues v = *base;
    v.launch.present = true;
    v.launch.velocity.reset();
    v.launch.zero.reset();  // the candidate's elevation replaces a zero
    v.launch.speed = l.speed;
    v.launch.angle = l.angle;
    v.launch.azimuth = l.azimuth;
    if (target_height) {  // the impact plane there (a ground, for a shooter's scenario too)
      v.target_present = true;
      v.target_height = *target_height;
    }
    v.declared_case.reset();
    try {
      return detail::derive(v).problem;
    } catch (const InputError&) {
      return std::nullopt;
    }
  };
}

}  // namespace traj::io
