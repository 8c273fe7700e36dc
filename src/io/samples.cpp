// Monte Carlo records as field tables: a sample (kSample: its JSON line and
// its CSV row) and the statistics (kStatistics).
#include "traj/io/samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include <fmt/format.h>

#include "fields.hpp"
#include "sight_fields.hpp"
#include "scenario_detail.hpp"
#include "traj/io/error.hpp"
#include "traj/io/writers.hpp"
#include "traj/sensitivity.hpp"

namespace traj::io {

using detail::json;

namespace {

using detail::Field;
using detail::FieldValue;
using detail::Omitted;

struct SampleView {
  const SampleRecord& r;
  const std::vector<std::string>& paths;
  const RunIdentity* id = nullptr;  // null only for the CSV header
  std::string shard = {};           // "K/M"
};

SampleView view_of(const SampleRecord& r, const std::vector<std::string>& paths, const RunIdentity& id) {
  return SampleView{r, paths, &id, fmt::format("{}/{}", id.shard_k, id.shard_m)};
}

// A figure of the run: left out of an error record.
template <double SampleRecord::*M>
FieldValue figure(const SampleView& v) {
  if (!v.r.status) return Omitted{};
  return v.r.*M;
}
// A figure of the hit on the target plane: left out also without a target plane.
template <double SampleRecord::*M>
FieldValue target_figure(const SampleView& v) {
  if (!v.r.status || !v.r.has_target) return Omitted{};
  return v.r.*M;
}

// The figures, in their order in the record (and the names --merge reads back).
constexpr Field<SampleView> kSample[] = {
    {.name = "sample", .get = [](const SampleView& v) -> FieldValue { return v.r.sample; }},
    {.name = "units", .get = [](const SampleView& v) -> FieldValue { return to_string(v.r.units); }},
    // The run's identity (RunIdentity), the same in every record of a run.
    {.name = "name", .get = [](const SampleView& v) -> FieldValue { return std::string_view(v.id->name); }},
    {.name = "digest", .get = [](const SampleView& v) -> FieldValue { return std::string_view(v.id->digest); }},
    {.name = "seed", .get = [](const SampleView& v) -> FieldValue { return v.id->seed; }},
    {.name = "vary", .get = [](const SampleView& v) -> FieldValue { return std::string_view(v.id->vary); }},
    {.name = "run_samples", .get = [](const SampleView& v) -> FieldValue { return v.id->samples; }},
    {.name = "shard", .get = [](const SampleView& v) -> FieldValue { return std::string_view(v.shard); }},
    // The drawn values, one field per --vary-normal/--vary-uniform path.
    {.name = "",
     .count = [](const SampleView& v) { return v.paths.size(); },
     .key_at = [](const SampleView& v, std::size_t i) -> std::string_view { return v.paths[i]; },
     .number_at = [](const SampleView& v, std::size_t i) { return i < v.r.values.size() ? v.r.values[i] : kUndefined; }},
    {.name = "status",
     .get = [](const SampleView& v) -> FieldValue { return v.r.status ? to_string(*v.r.status) : "error"; }},
    {.name = "range", .get = figure<&SampleRecord::range>},
    {.name = "lateral", .get = figure<&SampleRecord::lateral>},
    {.name = "apex", .get = figure<&SampleRecord::apex>},
    {.name = "time_of_flight", .get = figure<&SampleRecord::time_of_flight>},
    {.name = "impact_speed", .get = figure<&SampleRecord::impact_speed>},
    {.name = "impact_x", .get = figure<&SampleRecord::impact_x>},
    {.name = "impact_z", .get = figure<&SampleRecord::impact_z>},
    {.name = "target_time", .get = target_figure<&SampleRecord::target_time>},
    {.name = "target_speed", .get = target_figure<&SampleRecord::target_speed>},
    {.name = "target_drop", .get = target_figure<&SampleRecord::target_drop>},
    {.name = "target_windage", .get = target_figure<&SampleRecord::target_windage>},
    {.name = "target_drop_moa", .get = target_figure<&SampleRecord::target_drop_moa>},
    {.name = "target_windage_moa", .get = target_figure<&SampleRecord::target_windage_moa>},
    {.name = "error",
     .get = [](const SampleView& v) -> FieldValue {
       if (v.r.status) return Omitted{};
       return std::string_view(v.r.error);
     }},
};

// The figures --merge reads back, and where they go.
struct Figure {
  std::string_view name;
  double SampleRecord::*member;
};
constexpr std::array kFigures{
    Figure{"range", &SampleRecord::range},   Figure{"lateral", &SampleRecord::lateral},
    Figure{"apex", &SampleRecord::apex},     Figure{"time_of_flight", &SampleRecord::time_of_flight},
    Figure{"impact_speed", &SampleRecord::impact_speed}, Figure{"impact_x", &SampleRecord::impact_x},
    Figure{"impact_z", &SampleRecord::impact_z},
};
// Those of the target plane: in a record of a scenario with one (all of them, or none).
constexpr std::array kTargetFigures{
    Figure{"target_time", &SampleRecord::target_time},       Figure{"target_speed", &SampleRecord::target_speed},
    Figure{"target_drop", &SampleRecord::target_drop},       Figure{"target_windage", &SampleRecord::target_windage},
    Figure{"target_drop_moa", &SampleRecord::target_drop_moa},
    Figure{"target_windage_moa", &SampleRecord::target_windage_moa},
};

// Every status a run can end with, for reading a record back.
constexpr std::array kStatuses{Status::impact,         Status::ground,     Status::max_time,
                               Status::max_steps,      Status::step_underflow, Status::non_finite,
                               Status::no_liftoff,     Status::downrange,      Status::target};

}  // namespace

void set_sample_result(SampleRecord& r, const Scenario& s, const Summary& sum) {
  const auto len = [&](double m) { return from_si(m, Dim::length, s.units); };
  r.status = sum.status;
  r.range = r.lateral = r.apex = r.time_of_flight = r.impact_speed = r.impact_x = r.impact_z = kUndefined;
  if (sum.apex) r.apex = len(position(sum.apex->x).y());
  if (sum.impact) {  // only a sample that reached the target plane has the impact's figures
    const Vec3 off = position(sum.impact->x) - s.problem.launch.position;
    r.range = len(sum.range.value_or(kUndefined));
    r.lateral = len(off.z());
    r.time_of_flight = sum.time_of_flight.value_or(kUndefined);
    r.impact_speed = from_si(speed_of(sum.impact->x), Dim::speed, s.units);
    r.impact_x = len(off.x());
    r.impact_z = len(off.z());
  }
  r.has_target = s.problem.target.distance.has_value();
  r.target_time = r.target_speed = r.target_drop = r.target_windage = kUndefined;
  r.target_drop_moa = r.target_windage_moa = kUndefined;
  if (sum.target) {  // only a sample that reached the target plane has its figures
    const SightPoint& t = *sum.target;
    r.target_time = t.t;
    r.target_speed = from_si(t.speed, Dim::speed, s.units);
    r.target_drop = detail::in_small(t.drop, s.units);
    r.target_windage = detail::in_small(t.windage, s.units);
    r.target_drop_moa = t.drop_angle * detail::kMoaPerRad;
    r.target_windage_moa = t.windage_angle * detail::kMoaPerRad;
  }
}

void append_sample_json(std::string& out, const SampleRecord& r, const std::vector<std::string>& paths,
                        const RunIdentity& id) {
  JsonWriter j(out, true);  // exact whatever --precision says: --merge reads these back
  detail::write_json_object<SampleView>(j, kSample, view_of(r, paths, id), r.units);
  out += '\n';
}

void append_vary_identity(std::string& out, const std::string& path, bool normal, double a, double b) {
  if (!out.empty()) out += ';';
  out += path;
  out += normal ? "~normal(" : "~uniform(";
  append_number(out, a, "", 0);
  out += ' ';
  append_number(out, b, "", 0);
  out += ')';
}

std::string sample_csv_header(const std::vector<std::string>& paths) {
  const SampleRecord none;
  const SampleView v{none, paths};
  std::string h;
  detail::append_csv_names<SampleView>(h, kSample, std::nullopt, &v);
  return h + '\n';
}

void append_sample_csv(std::string& out, const SampleRecord& r, const std::vector<std::string>& paths,
                       const RunIdentity& id) {
  detail::append_csv_row<SampleView>(out, kSample, view_of(r, paths, id), r.units, 0);
}

namespace {

// "K/M" with 0 <= K < M, as a record's shard field; false for anything else.
bool read_shard(const std::string& text, RunIdentity& id) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) return false;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (i != slash && (text[i] < '0' || text[i] > '9')) return false;
  if (slash > 19 || text.size() - slash - 1 > 19) return false;  // within uint64
  id.shard_k = std::stoull(text.substr(0, slash));
  id.shard_m = std::stoull(text.substr(slash + 1));
  return id.shard_k < id.shard_m;
}

// The record's identity; nullopt for a record written before records carried it (no digest).
std::optional<RunIdentity> read_identity(const json& j, const std::string& where) {
  if (!j.contains("digest")) return std::nullopt;
  RunIdentity id;
  auto text = [&](const char* key) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_string()) {
      throw InputError(fmt::format("{}: {}: expected a string (the run's identity)", where, key));
    }
    return it->get<std::string>();
  };
  auto count = [&](const char* key) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_number_unsigned()) {
      throw InputError(fmt::format("{}: {}: expected a non-negative integer (the run's identity)", where, key));
    }
    return it->get<std::uint64_t>();
  };
  id.name = text("name");
  id.digest = text("digest");
  id.seed = count("seed");
  id.vary = text("vary");
  id.samples = count("run_samples");
  const std::string shard = text("shard");
  if (!read_shard(shard, id)) {
    throw InputError(fmt::format("{}: shard: expected K/M with K < M, got \"{}\"", where, one_line(shard)));
  }
  return id;
}

}  // namespace

SampleRecord parse_sample_json(std::string_view line, const std::string& where, std::optional<RunIdentity>& id) {
  const json j = detail::parse_document(line, where);
  if (!j.is_object()) throw InputError(fmt::format("{}: expected a sample record object", where));
  SampleRecord r;
  auto find = [&](std::string_view key) -> const json* {
    auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  };
  auto field = [&](std::string_view key) -> const json& {
    const json* v = find(key);
    if (!v) throw InputError(fmt::format("{}: {}: required in a sample record", where, key));
    return *v;
  };
  const json& s = field("sample");
  if (!s.is_number_unsigned()) throw InputError(fmt::format("{}: sample: expected a non-negative integer", where));
  r.sample = s.get<std::uint64_t>();
  const json& st = field("status");
  const json& u = field("units");
  if (!st.is_string() || !u.is_string()) throw InputError(fmt::format("{}: status and units must be strings", where));
  const std::string units = u.get<std::string>();
  if (units != "si" && units != "english") {
    throw InputError(fmt::format("{}: units: expected \"si\" or \"english\", got \"{}\"", where, one_line(units)));
  }
  r.units = units == "si" ? UnitSystem::si : UnitSystem::english;
  id = read_identity(j, where);
  const std::string status = st.get<std::string>();
  if (status == "error") return r;
  for (Status k : kStatuses)
    if (to_string(k) == status) r.status = k;
  if (!r.status) throw InputError(fmt::format("{}: status: unknown \"{}\"", where, one_line(status)));
  r.has_target = find(kTargetFigures[0].name) != nullptr;
  const auto read = [&](const Figure& f) {
    const json* v = find(f.name);
    if (!v && f.name == "lateral") v = find("drift");  // written before the rename
    if (!v) throw InputError(fmt::format("{}: {}: required in a sample record", where, f.name));
    if (v->is_null()) {  // absent: no impact (or no apex)
      r.*f.member = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    if (!v->is_number()) throw InputError(fmt::format("{}: {}: expected a number or null", where, f.name));
    r.*f.member = v->get<double>();
  };
  for (const Figure& f : kFigures) read(f);
  if (r.has_target) {
    for (const Figure& f : kTargetFigures) read(f);
  }
  return r;
}

// ---- the statistics

namespace {

struct StatisticsRecord {
  const SampleStatistics::Head& head;
  std::string shard;  // "K/M"
  std::uint64_t samples, impacts, not_impact, failed;
  Spread range, lateral, apex, tof, speed;
  long dispersion_count;
  Ellipse e;
  EllipseIntervals ei;
  bool has_target;
  std::uint64_t on_target;
  Spread target_time, target_speed, target_drop, target_windage, target_drop_moa, target_windage_moa;
  long target_count;
  Ellipse te;  // of (windage, drop) on the target plane
  EllipseIntervals tei;
  const std::vector<HitZone>& zones;
  const std::vector<std::uint64_t>& hits;
  std::uint64_t valid;  // the samples that were valid draws: the hits' denominator
};

// The zones' fractions hit, each with its Wilson score interval at the record's confidence.
void write_hits(JsonWriter& j, const StatisticsRecord& r) {
  const double z = std::sqrt(chi_square_quantile(r.head.confidence, 1.0));  // the normal quantile (1 + c) / 2
  j.begin_array();
  for (std::size_t i = 0; i < r.zones.size(); ++i) {
    const double n = static_cast<double>(r.valid), k = static_cast<double>(r.hits[i]);
    j.begin_object();
    j.key("zone").value(r.zones[i].text);
    j.key("hits").value(r.hits[i]);
    j.key("samples").value(r.valid);
    if (r.valid == 0) {
      j.key("fraction").value(nullptr).key("fraction_lo").value(nullptr).key("fraction_hi").value(nullptr);
    } else {
      const double p = k / n, z2 = z * z;
      const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
      const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
      j.key("fraction").value(p);
      j.key("fraction_lo").value(std::max(0.0, centre - half));
      j.key("fraction_hi").value(std::min(1.0, centre + half));
    }
    j.end_object();
  }
  j.end_array();
}

// An end of an ellipse axis' interval (ellipse_intervals: normal theory, chi-square).
template <EllipseIntervals StatisticsRecord::*E, Interval EllipseIntervals::*A, double Interval::*End>
FieldValue axis_end(const StatisticsRecord& r) {
  return (r.*E).*A.*End;
}

// {count, mean, stddev, min, p05, p50, p95, max} of one figure.
template <Spread StatisticsRecord::*M>
constexpr Field<StatisticsRecord> kSpread[] = {
    {.name = "count", .get = [](const StatisticsRecord& r) { return detail::integer((r.*M).count); }},
    {.name = "mean", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).mean; }},
    {.name = "stddev", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).stddev; }},
    {.name = "min", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).min; }},
    {.name = "p05", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).p05; }},
    {.name = "p50", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).p50; }},
    {.name = "p95", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).p95; }},
    {.name = "max", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).max; }},
    // The intervals at the record's `confidence`, after the figures (so a reader of the
    // figures before them sees the same line as before the intervals).
    {.name = "mean_lo", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).mean_lo; }},
    {.name = "mean_hi", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).mean_hi; }},
    {.name = "stddev_lo", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).stddev_lo; }},
    {.name = "stddev_hi", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).stddev_hi; }},
    {.name = "p05_lo", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).p05_lo; }},
    {.name = "p05_hi", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).p05_hi; }},
    {.name = "p50_lo", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).p50_lo; }},
    {.name = "p50_hi", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).p50_hi; }},
    {.name = "p95_lo", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).p95_lo; }},
    {.name = "p95_hi", .get = [](const StatisticsRecord& r) -> FieldValue { return (r.*M).p95_hi; }},
};

// The impact points' ellipse (a rocket's landing ellipse): centre, covariance, 1-sigma
// semi-axes and the 95 % ellipse of a bivariate normal with that covariance.
template <double Ellipse::*M>
FieldValue ellipse(const StatisticsRecord& r) {
  return r.e.*M;
}
constexpr Field<StatisticsRecord> kDispersion[] = {
    {.name = "count", .get = [](const StatisticsRecord& r) { return detail::integer(r.dispersion_count); }},
    {.name = "mean_x", .get = ellipse<&Ellipse::mean_a>},
    {.name = "mean_z", .get = ellipse<&Ellipse::mean_b>},
    {.name = "cov_xx", .get = ellipse<&Ellipse::cov_aa>},
    {.name = "cov_zz", .get = ellipse<&Ellipse::cov_bb>},
    {.name = "cov_xz", .get = ellipse<&Ellipse::cov_ab>},
    {.name = "major", .get = ellipse<&Ellipse::major>},
    {.name = "minor", .get = ellipse<&Ellipse::minor>},
    {.name = "angle_deg", .get = [](const StatisticsRecord& r) -> FieldValue { return r.e.angle * 180.0 / std::numbers::pi; }},
    {.name = "major_95", .get = [](const StatisticsRecord& r) -> FieldValue { return kEllipse95 * r.e.major; }},
    {.name = "minor_95", .get = [](const StatisticsRecord& r) -> FieldValue { return kEllipse95 * r.e.minor; }},
    {.name = "major_lo", .get = axis_end<&StatisticsRecord::ei, &EllipseIntervals::major, &Interval::lo>},
    {.name = "major_hi", .get = axis_end<&StatisticsRecord::ei, &EllipseIntervals::major, &Interval::hi>},
    {.name = "minor_lo", .get = axis_end<&StatisticsRecord::ei, &EllipseIntervals::minor, &Interval::lo>},
    {.name = "minor_hi", .get = axis_end<&StatisticsRecord::ei, &EllipseIntervals::minor, &Interval::hi>},
};

// The hits on the target plane: the ellipse of (windage, drop), in in (English) or cm (SI).
template <double Ellipse::*M>
FieldValue target_ellipse(const StatisticsRecord& r) {
  return r.te.*M;
}
constexpr Field<StatisticsRecord> kTargetDispersion[] = {
    {.name = "count", .get = [](const StatisticsRecord& r) { return detail::integer(r.target_count); }},
    {.name = "mean_windage", .get = target_ellipse<&Ellipse::mean_a>},
    {.name = "mean_drop", .get = target_ellipse<&Ellipse::mean_b>},
    {.name = "cov_windage", .get = target_ellipse<&Ellipse::cov_aa>},
    {.name = "cov_drop", .get = target_ellipse<&Ellipse::cov_bb>},
    {.name = "cov_windage_drop", .get = target_ellipse<&Ellipse::cov_ab>},
    {.name = "major", .get = target_ellipse<&Ellipse::major>},
    {.name = "minor", .get = target_ellipse<&Ellipse::minor>},
    {.name = "angle_deg", .get = [](const StatisticsRecord& r) -> FieldValue { return r.te.angle * 180.0 / std::numbers::pi; }},
    {.name = "major_95", .get = [](const StatisticsRecord& r) -> FieldValue { return kEllipse95 * r.te.major; }},
    {.name = "minor_95", .get = [](const StatisticsRecord& r) -> FieldValue { return kEllipse95 * r.te.minor; }},
    {.name = "major_lo", .get = axis_end<&StatisticsRecord::tei, &EllipseIntervals::major, &Interval::lo>},
    {.name = "major_hi", .get = axis_end<&StatisticsRecord::tei, &EllipseIntervals::major, &Interval::hi>},
    {.name = "minor_lo", .get = axis_end<&StatisticsRecord::tei, &EllipseIntervals::minor, &Interval::lo>},
    {.name = "minor_hi", .get = axis_end<&StatisticsRecord::tei, &EllipseIntervals::minor, &Interval::hi>},
};

FieldValue present(const StatisticsRecord&) { return true; }
FieldValue with_target(const StatisticsRecord& r) {
  if (!r.has_target) return Omitted{};
  return true;
}
template <class T>
FieldValue if_given(const std::optional<T>& v) {
  if (!v) return Omitted{};
  return *v;
}
// A field of the run's identity: left out when the records carried none.
template <auto M>  // a member pointer of RunIdentity
FieldValue identity(const StatisticsRecord& r) {
  if (!r.head.id) return Omitted{};
  const auto& v = (*r.head.id).*M;
  if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, std::string>) {
    return std::string_view(v);
  } else {
    return v;
  }
}

// The spreads of the statistics, in StopRule::figure's order (SampleStatistics::spread): each
// name written once, for the statistics' fields (kStatistics) and --until, with the unit the
// statistics print the figure in (--until's half-width).
enum class FigureUnit { length, time, speed, small_length, moa };
struct StopFigure {
  std::string_view name;
  FigureUnit unit;
};
constexpr StopFigure kSpreadFigures[] = {
    {"range", FigureUnit::length},          {"lateral", FigureUnit::length},
    {"apex", FigureUnit::length},           {"time_of_flight", FigureUnit::time},
    {"impact_speed", FigureUnit::speed},    {"target_time", FigureUnit::time},
    {"target_speed", FigureUnit::speed},    {"target_drop", FigureUnit::small_length},
    {"target_windage", FigureUnit::small_length}, {"target_drop_moa", FigureUnit::moa},
    {"target_windage_moa", FigureUnit::moa},
};
// Figures are already in the scenario's units (the samples'): no dimension converts them.
constexpr Field<StatisticsRecord> kStatistics[] = {
    {.name = "name", .get = identity<&RunIdentity::name>},
    {.name = "merged", .get = [](const StatisticsRecord& r) { return if_given(r.head.merged); }},
    {.name = "units", .get = [](const StatisticsRecord& r) -> FieldValue { return to_string(r.head.units); }},
    {.name = "seed", .get = identity<&RunIdentity::seed>},
    {.name = "shard",
     .get = [](const StatisticsRecord& r) -> FieldValue {
       if (!r.head.id || !r.head.shard) return Omitted{};
       return std::string_view(r.shard);
     }},
    {.name = "digest", .get = identity<&RunIdentity::digest>},
    {.name = "vary", .get = identity<&RunIdentity::vary>},
    {.name = "run_samples", .get = identity<&RunIdentity::samples>},
    {.name = "max_samples", .get = [](const StatisticsRecord& r) { return if_given(r.head.max_samples); }},
    {.name = "samples", .get = [](const StatisticsRecord& r) -> FieldValue { return r.samples; }},
    {.name = "impacts", .get = [](const StatisticsRecord& r) -> FieldValue { return r.impacts; }},
    {.name = "not_impact", .get = [](const StatisticsRecord& r) -> FieldValue { return r.not_impact; }},
    {.name = "failed", .get = [](const StatisticsRecord& r) -> FieldValue { return r.failed; }},
    {.name = "confidence", .get = [](const StatisticsRecord& r) -> FieldValue { return r.head.confidence; }},
    {.name = kSpreadFigures[0].name, .get = present, .group = kSpread<&StatisticsRecord::range>},
    {.name = kSpreadFigures[1].name, .get = present, .group = kSpread<&StatisticsRecord::lateral>},
    {.name = kSpreadFigures[2].name, .get = present, .group = kSpread<&StatisticsRecord::apex>},
    {.name = kSpreadFigures[3].name, .get = present, .group = kSpread<&StatisticsRecord::tof>},
    {.name = kSpreadFigures[4].name, .get = present, .group = kSpread<&StatisticsRecord::speed>},
    {.name = "dispersion", .get = present, .group = kDispersion},
    // A target plane (target.distance): the hits on it.
    {.name = "on_target",
     .get = [](const StatisticsRecord& r) -> FieldValue {
       if (!r.has_target) return Omitted{};
       return r.on_target;
     }},
    {.name = kSpreadFigures[5].name, .get = with_target, .group = kSpread<&StatisticsRecord::target_time>},
    {.name = kSpreadFigures[6].name, .get = with_target, .group = kSpread<&StatisticsRecord::target_speed>},
    {.name = kSpreadFigures[7].name, .get = with_target, .group = kSpread<&StatisticsRecord::target_drop>},
    {.name = kSpreadFigures[8].name, .get = with_target, .group = kSpread<&StatisticsRecord::target_windage>},
    {.name = kSpreadFigures[9].name, .get = with_target, .group = kSpread<&StatisticsRecord::target_drop_moa>},
    {.name = kSpreadFigures[10].name, .get = with_target, .group = kSpread<&StatisticsRecord::target_windage_moa>},
    {.name = "target_dispersion", .get = with_target, .group = kTargetDispersion},
    // --hit: the fraction of the samples in each zone.
    {.name = "hits",
     .get = [](const StatisticsRecord& r) -> FieldValue {
       if (r.zones.empty()) return Omitted{};
       return true;
     },
     .list = write_hits},
};

// The unit the statistics print a figure of that kind in.
std::string unit_of(FigureUnit k, UnitSystem u) {
  switch (k) {
    case FigureUnit::length: return std::string(unit_symbol(Dim::length, u));
    case FigureUnit::time: return std::string(unit_symbol(Dim::time, u));
    case FigureUnit::speed: return std::string(unit_symbol(Dim::speed, u));
    case FigureUnit::small_length: return std::string(detail::small_length(u));
    case FigureUnit::moa: return "MOA";
  }
  return {};
}

constexpr std::string_view kStopStats[] = {"mean", "stddev", "p05", "p50", "p95"};

}  // namespace

StopRule parse_stop_rule(const std::string& text, UnitSystem u) {
  const auto fail = [&](const std::string& why) {
    return InputError(fmt::format("--until {}: {}", text, why));
  };
  const std::size_t eq = text.find('=');
  const std::size_t dot = text.rfind('.', eq);
  if (eq == std::string::npos || dot == std::string::npos || dot == 0) {
    throw fail("expected FIGURE.STAT=HALFWIDTH, e.g. range.p50=\"0.5 m\"");
  }
  StopRule r;
  r.text = text;
  const std::string figure = text.substr(0, dot), stat = text.substr(dot + 1, eq - dot - 1);
  std::string figures, stats;
  bool found_figure = false, found_stat = false;
  for (std::size_t i = 0; i < std::size(kSpreadFigures); ++i) {
    figures += fmt::format("{}{}", i ? ", " : "", kSpreadFigures[i].name);
    if (kSpreadFigures[i].name == figure) {
      r.figure = i;
      found_figure = true;
    }
  }
  for (std::size_t i = 0; i < std::size(kStopStats); ++i) {
    stats += fmt::format("{}{}", i ? ", " : "", kStopStats[i]);
    if (kStopStats[i] == stat) {
      r.stat = i;
      found_stat = true;
    }
  }
  if (!found_figure) throw fail(fmt::format("unknown figure \"{}\" (one of {})", one_line(figure), figures));
  if (!found_stat) throw fail(fmt::format("unknown statistic \"{}\" (one of {})", one_line(stat), stats));
  const std::string value = text.substr(eq + 1);
  const std::string where = fmt::format("--until {}", text);
  const auto q = split_quantity(value);
  if (!q || !(q->number > 0.0) || !std::isfinite(q->number)) throw fail("the half-width must be a number > 0");
  switch (kSpreadFigures[r.figure].unit) {
    case FigureUnit::length:
      r.halfwidth = from_si(parse_quantity(value, Dim::length, u, where), Dim::length, u);
      break;
    case FigureUnit::time:
      r.halfwidth = parse_quantity(value, Dim::time, u, where);
      break;
    case FigureUnit::speed:
      r.halfwidth = from_si(parse_quantity(value, Dim::speed, u, where), Dim::speed, u);
      break;
    case FigureUnit::small_length:  // in (English) or cm (SI): a bare number is in those
      r.halfwidth = q->unit.empty() ? q->number : detail::in_small(parse_quantity(value, Dim::length, u, where), u);
      break;
    case FigureUnit::moa:
      if (!q->unit.empty() && q->unit != "MOA" && q->unit != "moa") throw fail("the half-width is in MOA");
      r.halfwidth = q->number;
      break;
  }
  r.unit = unit_of(kSpreadFigures[r.figure].unit, u);
  return r;
}

HitZone parse_hit_zone(const std::string& text, UnitSystem u) {
  const auto fail = [&](const std::string& why) { return InputError(fmt::format("--hit {}: {}", text, why)); };
  const std::size_t eq = text.find('=');
  const std::string kind = text.substr(0, eq == std::string::npos ? text.size() : eq);
  HitZone z;
  z.text = text;
  if (kind == "target.circle" || kind == "target.rect") {
    z.target = true;
  } else if (kind != "ground.circle" && kind != "ground.polygon") {
    throw fail("expected target.circle=R, target.rect=W,H, ground.circle=R[@X,Z] or ground.polygon=X,Z;X,Z;X,Z...");
  }
  if (eq == std::string::npos) throw fail("expected its size after '='");
  const std::string where = fmt::format("--hit {}", text);
  // A length: bare in in or cm on the target plane, in the scenario's unit on the ground.
  const auto length = [&](std::string v) {
    while (!v.empty() && v.front() == ' ') v.erase(v.begin());
    const auto q = split_quantity(v);
    if (!q) throw fail(fmt::format("\"{}\": expected a length", one_line(v)));
    if (z.target) return q->unit.empty() ? q->number : detail::in_small(parse_quantity(v, Dim::length, u, where), u);
    return from_si(parse_quantity(v, Dim::length, u, where), Dim::length, u);
  };
  const auto positive = [&](double v, const char* what) {
    if (!(v > 0.0)) throw fail(fmt::format("the {} must be > 0", what));
    return v;
  };
  const auto pair = [&](const std::string& v, double& a, double& b) {
    const std::size_t comma = v.find(',');
    if (comma == std::string::npos) throw fail(fmt::format("\"{}\": expected two values A,B", one_line(v)));
    a = length(v.substr(0, comma));
    b = length(v.substr(comma + 1));
  };
  const std::string value = text.substr(eq + 1);
  if (kind == "target.circle") {
    z.radius = positive(length(value), "radius");
  } else if (kind == "target.rect") {
    z.shape = HitZone::Shape::rect;
    pair(value, z.width, z.height);
    positive(z.width, "width");
    positive(z.height, "height");
  } else if (kind == "ground.circle") {
    const std::size_t at = value.find('@');
    z.radius = positive(length(value.substr(0, at)), "radius");
    if (at != std::string::npos) pair(value.substr(at + 1), z.cx, z.cz);
  } else {
    z.shape = HitZone::Shape::polygon;
    std::size_t from = 0;
    for (;;) {
      const std::size_t semi = value.find(';', from);
      double x = 0.0, zz = 0.0;
      pair(value.substr(from, semi == std::string::npos ? std::string::npos : semi - from), x, zz);
      z.vertices.emplace_back(x, zz);
      if (semi == std::string::npos) break;
      from = semi + 1;
    }
    if (z.vertices.size() < 3) throw fail("a polygon needs at least 3 vertices X,Z separated by ';'");
  }
  return z;
}

bool in_zone(const HitZone& zone, const SampleRecord& r) {
  if (!r.status) return false;
  if (zone.target) {
    if (*r.status != Status::target) return false;
    const double w = r.target_windage, d = r.target_drop;  // from the point of aim
    if (!std::isfinite(w) || !std::isfinite(d)) return false;
    if (zone.shape == HitZone::Shape::circle) return w * w + d * d <= zone.radius * zone.radius;
    return std::fabs(w) <= 0.5 * zone.width && std::fabs(d) <= 0.5 * zone.height;
  }
  if (*r.status != Status::impact) return false;
  const double x = r.impact_x, z = r.impact_z;
  if (!std::isfinite(x) || !std::isfinite(z)) return false;
  if (zone.shape == HitZone::Shape::circle) {
    return (x - zone.cx) * (x - zone.cx) + (z - zone.cz) * (z - zone.cz) <= zone.radius * zone.radius;
  }
  // Even-odd rule: a ray from (x, z) toward +x crosses the polygon's edges an odd number of times.
  bool inside = false;
  const auto& v = zone.vertices;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const auto [xi, zi] = v[i];
    const auto [xj, zj] = v[j];
    if ((zi > z) != (zj > z) && x < xi + (z - zi) * (xj - xi) / (zj - zi)) inside = !inside;
  }
  return inside;
}

FigureValues figure_values(const std::vector<SampleRecord>& records, std::string_view name, UnitSystem u) {
  const auto target = std::find_if(kTargetFigures.begin(), kTargetFigures.end(), [&](const Figure& f) { return f.name == name; });
  const auto plain = std::find_if(kFigures.begin(), kFigures.end(), [&](const Figure& f) { return f.name == name; });
  if (target == kTargetFigures.end() && plain == kFigures.end()) {
    std::string names;
    for (const Figure& f : kFigures) names += fmt::format("{}{}", names.empty() ? "" : ", ", f.name);
    for (const Figure& f : kTargetFigures) names += fmt::format(", {}", f.name);
    throw InputError(fmt::format("--histogram {}: unknown figure (one of {})", one_line(name), names));
  }
  const bool on_target = target != kTargetFigures.end();
  const Figure& f = on_target ? *target : *plain;
  FigureValues out;
  // The spreads' units; impact_x and impact_z, the only figures that are no spread, are offsets (lengths).
  const auto spread = std::find_if(std::begin(kSpreadFigures), std::end(kSpreadFigures),
                                   [&](const StopFigure& s) { return s.name == name; });
  out.unit = unit_of(spread != std::end(kSpreadFigures) ? spread->unit : FigureUnit::length, u);
  // As SampleStatistics::add takes them: a target figure from the hits on the target plane, the others from the landings.
  for (const SampleRecord& r : records) {
    if (!r.status || *r.status != (on_target ? Status::target : Status::impact)) continue;
    if (std::isfinite(r.*f.member)) out.values.push_back(r.*f.member);
  }
  return out;
}

SpreadAccumulator* SampleStatistics::spread(std::size_t figure) {
  SpreadAccumulator* all[] = {&range_,          &lateral_,        &apex_,           &tof_,
                              &speed_,          &target_time_,    &target_speed_,   &target_drop_,
                              &target_windage_, &target_drop_moa_, &target_windage_moa_};
  static_assert(std::size(all) == std::size(kSpreadFigures));
  return all[figure];
}

double SampleStatistics::halfwidth(const StopRule& rule, double confidence) {
  SpreadAccumulator& a = *spread(rule.figure);
  constexpr double kQuantiles[] = {0.0, 0.0, 0.05, 0.50, 0.95};  // of p05, p50, p95 (kStopStats)
  const Interval i = rule.stat == 0   ? a.mean_interval(confidence)
                     : rule.stat == 1 ? a.stddev_interval(confidence)
                                      : a.quantile_interval(kQuantiles[rule.stat], confidence);
  return 0.5 * (i.hi - i.lo);  // NaN when an end is
}

SampleStatistics::SampleStatistics(std::uint64_t expected) {
  const auto n = static_cast<std::size_t>(std::min(expected, kMaxExactSamples));
  for (SpreadAccumulator* a : {&range_, &lateral_, &apex_, &tof_, &speed_}) a->reserve(n);
}

void SampleStatistics::set_zones(std::vector<HitZone> zones) {
  zones_ = std::move(zones);
  hits_.assign(zones_.size(), 0);
}

void SampleStatistics::add(const SampleRecord& r) {
  ++samples_;
  if (!r.status) {
    ++failed_;
    return;
  }
  for (std::size_t i = 0; i < zones_.size(); ++i) hits_[i] += in_zone(zones_[i], r);
  // Absent values (NaN: no apex for a shot that never rises) are left out of their statistic.
  const auto put = [](SpreadAccumulator& a, double v) {
    if (std::isfinite(v)) a.add(v);
  };
  has_target_ = has_target_ || r.has_target;
  if (*r.status == Status::target) {
    ++targets_;
    put(target_time_, r.target_time);
    put(target_speed_, r.target_speed);
    put(target_drop_, r.target_drop);
    put(target_windage_, r.target_windage);
    put(target_drop_moa_, r.target_drop_moa);
    put(target_windage_moa_, r.target_windage_moa);
    if (std::isfinite(r.target_windage) && std::isfinite(r.target_drop)) {
      target_dispersion_.add(r.target_windage, r.target_drop);
    }
    return;
  }
  if (*r.status != Status::impact) {
    ++other_;
    return;
  }
  ++impacts_;
  put(range_, r.range);
  put(lateral_, r.lateral);
  put(apex_, r.apex);
  put(tof_, r.time_of_flight);
  put(speed_, r.impact_speed);
  if (std::isfinite(r.impact_x) && std::isfinite(r.impact_z)) dispersion_.add(r.impact_x, r.impact_z);
}

void SampleStatistics::append_json(std::string& out, const Head& head) {
  const std::string shard = head.id ? fmt::format("{}/{}", head.id->shard_k, head.id->shard_m) : std::string();
  const double c = head.confidence;
  const Ellipse e = dispersion_.ellipse(), te = target_dispersion_.ellipse();
  const StatisticsRecord rec{head,
                             shard,
                             samples_,
                             impacts_,
                             other_,
                             failed_,
                             range_.result(c),
                             lateral_.result(c),
                             apex_.result(c),
                             tof_.result(c),
                             speed_.result(c),
                             dispersion_.count(),
                             e,
                             ellipse_intervals(e, dispersion_.count(), c),
                             has_target_,
                             targets_,
                             target_time_.result(c),
                             target_speed_.result(c),
                             target_drop_.result(c),
                             target_windage_.result(c),
                             target_drop_moa_.result(c),
                             target_windage_moa_.result(c),
                             target_dispersion_.count(),
                             te,
                             ellipse_intervals(te, target_dispersion_.count(), c),
                             zones_,
                             hits_,
                             samples_ - failed_};
  JsonWriter j(out);
  detail::write_json_object<StatisticsRecord>(j, kStatistics, rec, head.units);
  out += '\n';
}

}  // namespace traj::io

namespace traj::io {

namespace {

struct SensitivityRow {
  std::string_view output, input;
  std::uint64_t rows = 0;
  double variance = kUndefined;
  SensitivityIndex index;
};
struct SensitivityRecord {
  const RunIdentity& id;
  UnitSystem units;
  double confidence;
  std::uint64_t n, runs, failed;
  std::vector<SensitivityRow> rows;
};

void write_sensitivity(JsonWriter& j, const SensitivityRecord& r) {
  j.begin_array();
  for (const SensitivityRow& row : r.rows) {
    j.begin_object();
    j.key("output").value(row.output);
    j.key("input").value(row.input);
    j.key("rows").value(row.rows);
    j.key("variance").value(row.variance);
    j.key("first").value(row.index.first);
    j.key("first_lo").value(row.index.first_ci.lo);
    j.key("first_hi").value(row.index.first_ci.hi);
    j.key("total").value(row.index.total);
    j.key("total_lo").value(row.index.total_ci.lo);
    j.key("total_hi").value(row.index.total_ci.hi);
    j.end_object();
  }
  j.end_array();
}

constexpr Field<SensitivityRecord> kSensitivity[] = {
    {.name = "name", .get = [](const SensitivityRecord& r) -> FieldValue { return std::string_view(r.id.name); }},
    {.name = "units", .get = [](const SensitivityRecord& r) -> FieldValue { return to_string(r.units); }},
    {.name = "seed", .get = [](const SensitivityRecord& r) -> FieldValue { return r.id.seed; }},
    {.name = "digest", .get = [](const SensitivityRecord& r) -> FieldValue { return std::string_view(r.id.digest); }},
    {.name = "vary", .get = [](const SensitivityRecord& r) -> FieldValue { return std::string_view(r.id.vary); }},
    {.name = "samples", .get = [](const SensitivityRecord& r) -> FieldValue { return r.n; }},
    {.name = "runs", .get = [](const SensitivityRecord& r) -> FieldValue { return r.runs; }},
    {.name = "failed", .get = [](const SensitivityRecord& r) -> FieldValue { return r.failed; }},
    {.name = "confidence", .get = [](const SensitivityRecord& r) -> FieldValue { return r.confidence; }},
    {.name = "bootstrap", .get = [](const SensitivityRecord&) -> FieldValue { return std::int64_t{kBootstrapResamples}; }},
    {.name = "sensitivity", .list = write_sensitivity},
};

}  // namespace

void append_sensitivity_json(std::string& out, const RunIdentity& id, UnitSystem units, double confidence,
                             const std::vector<std::string>& paths, const std::vector<SampleRecord>& evaluations,
                             std::uint64_t n) {
  const std::size_t k = paths.size();
  SensitivityRecord rec{id, units, confidence, n, evaluations.size(), 0, {}};
  bool target = false;
  for (const SampleRecord& r : evaluations) {
    rec.failed += !r.status;
    target = target || r.has_target;
  }
  std::vector<Figure> figures(kFigures.begin(), kFigures.end());
  if (target) figures.insert(figures.end(), kTargetFigures.begin(), kTargetFigures.end());
  for (const Figure& f : figures) {
    // The rows whose k + 2 runs all have the figure.
    std::vector<double> fa, fb;
    std::vector<std::vector<double>> fab(k);
    for (std::uint64_t j = 0; j < n; ++j) {
      const auto at = [&](std::uint64_t m) {
        const SampleRecord& r = evaluations[static_cast<std::size_t>(m * n + j)];
        return r.status ? r.*f.member : kUndefined;
      };
      bool all = true;
      for (std::uint64_t m = 0; m < k + 2; ++m) all = all && std::isfinite(at(m));
      if (!all) continue;
      fa.push_back(at(0));
      fb.push_back(at(1));
      for (std::size_t i = 0; i < k; ++i) fab[i].push_back(at(2 + i));
    }
    Moments m;
    for (std::size_t j = 0; j < fa.size(); ++j) {
      m.add(fa[j]);
      m.add(fb[j]);
    }
    // A figure that does not vary (lateral of a shot in a plane) has no indices: null.
    const bool varies = m.variance() > 0.0;
    const std::vector<SensitivityIndex> s =
        varies ? sobol_indices(fa, fb, fab, confidence, id.seed) : std::vector<SensitivityIndex>(k);
    for (std::size_t i = 0; i < k; ++i) {
      rec.rows.push_back({f.name, paths[i], fa.size(), m.variance(), s[i]});
    }
  }
  JsonWriter j(out);
  detail::write_json_object<SensitivityRecord>(j, kSensitivity, rec, units);
  out += '\n';
}

}  // namespace traj::io
