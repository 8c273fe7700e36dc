// The C interface (traj.h): the io layer's parser and writers behind
// traj_summary and traj_run, the core's solve() behind traj_solve. Nothing here
// is shared between calls (no static state but string literals), so every
// function is safe from any thread; every exception stops at this boundary.
#include "traj.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "traj/batch.hpp"
#include "traj/io/batch.hpp"
#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"
#include "traj/io/scenario.hpp"
#include "traj/io/writers.hpp"
#include "traj/problem.hpp"
#include "traj/solve.hpp"

namespace {

// The name a scenario passed as text goes by in messages (a file's is its name).
constexpr const char* kSource = "scenario";

char* copy_out(std::string_view s) {
  auto* p = static_cast<char*>(std::malloc(s.size() + 1));
  if (p == nullptr) return nullptr;
  std::memcpy(p, s.data(), s.size());
  p[s.size()] = '\0';
  return p;
}

void set_error(char** error, std::string_view message) {
  if (error != nullptr) *error = copy_out(message);
}

// Runs `body` (which returns the output text), turning every exception into *error.
template <class Body>
char* guarded(const char* json, char** error, Body&& body) {
  if (error != nullptr) *error = nullptr;
  try {
    if (json == nullptr) {
      set_error(error, "scenario: NULL instead of a JSON text");
      return nullptr;
    }
    const std::string_view text(json);
    if (text.size() > traj::io::kMaxFileBytes) {
      set_error(error, "scenario: larger than 64 MiB");
      return nullptr;
    }
    std::string out = body(text);
    char* p = copy_out(out);
    if (p == nullptr) set_error(error, "out of memory");
    return p;
  } catch (const std::bad_alloc&) {
    set_error(error, "out of memory");
  } catch (const std::exception& e) {
    set_error(error, traj::io::one_line(e.what()));
  } catch (...) {
    set_error(error, "unknown error");
  }
  return nullptr;
}

std::vector<traj::io::Scenario> parse(std::string_view text) {
  return traj::io::parse_scenarios(text, traj::io::SourceInfo{kSource, "."}, {});
}

// As traj summary: each scenario of each document parsed on its own, then solved
// together (in SIMD lanes where they allow); the first invalid one fails the call.
void append_summaries(const std::vector<traj::io::Document>& docs, std::string& out) {
  std::vector<traj::io::BatchEntry> entries;
  for (const auto& d : docs) traj::io::parse_document_entries(d, {}, entries);
  std::vector<const traj::Problem*> problems;
  for (const auto& e : entries) {
    if (!e.scenario) throw traj::io::InputError(e.error);
    problems.push_back(&e.scenario->problem);
  }
  std::vector<std::optional<traj::Summary>> sums(entries.size());
  traj::solve_batch(problems, sums);
  for (std::size_t i = 0; i < entries.size(); ++i) traj::io::append_summary_json(out, *entries[i].scenario, *sums[i]);
}

// As traj run --format json.
void append_runs(const std::vector<traj::io::Scenario>& scenarios, double interval, std::string& out) {
  for (const auto& s : scenarios) {
    traj::SolveOptions opt;
    opt.interval = interval > 0.0 ? interval : (s.interval > 0.0 ? s.interval : traj::io::default_interval(s));
    traj::io::check_row_count(s, opt.interval, interval > 0.0 ? "interval" : "output.interval");
    std::vector<traj::Sample> rows;
    const traj::Summary sum = traj::solve(s.problem, opt, [&](const traj::Sample& row) { rows.push_back(row); });
    traj::io::append_run_json(out, s, sum, rows);
  }
}

bool bad_interval(double interval, char** error) {
  if (interval >= 0.0 && std::isfinite(interval)) return false;  // NaN fails the first test
  if (error != nullptr) *error = copy_out("interval: expected a finite number >= 0 (seconds)");
  return true;
}

}  // namespace

extern "C" {

char* traj_summary(const char* scenario_json, char** error) {
  return guarded(scenario_json, error, [](std::string_view text) {
    std::string out;
    append_summaries({traj::io::Document{std::string(text), kSource, ".", 0, 0}}, out);
    return out;
  });
}

char* traj_summary_file(const char* path, char** error) {
  return guarded(path, error, [](std::string_view p) {
    if (p == "-") throw traj::io::InputError("traj_summary_file: \"-\" (stdin) is not a file here");
    traj::io::DocumentReader reader{std::string(p)};
    std::vector<traj::io::Document> docs;
    traj::io::Document d;
    while (reader.next(d)) docs.push_back(std::move(d));
    std::string out;
    append_summaries(docs, out);
    return out;
  });
}

char* traj_run(const char* scenario_json, double interval, char** error) {
  if (bad_interval(interval, error)) return nullptr;
  return guarded(scenario_json, error, [interval](std::string_view text) {
    std::string out;
    append_runs(parse(text), interval, out);
    return out;
  });
}

char* traj_run_file(const char* path, double interval, char** error) {
  if (bad_interval(interval, error)) return nullptr;
  return guarded(path, error, [interval](std::string_view p) {
    if (p == "-") throw traj::io::InputError("traj_run_file: \"-\" (stdin) is not a file here");
    std::string out;
    append_runs(traj::io::load_scenarios(std::string(p), {}), interval, out);
    return out;
  });
}

void traj_free(char* text) { std::free(text); }

const char* traj_version(void) { return TRAJ_VERSION_STRING; }

}  // extern "C"

namespace {

bool finite3(const double* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// The shot's problem, or the static message that says why there is none.
const char* make_problem(const traj_shot& s, traj::Problem& p) {
  if (!finite3(s.position) || !finite3(s.velocity) || !finite3(s.spin) || !finite3(s.wind)) {
    return "traj_solve: position, velocity, spin and wind must be finite";
  }
  if (!(s.mass > 0.0) || !std::isfinite(s.mass)) return "traj_solve: mass must be > 0 (kg)";
  if (!(s.gravity > 0.0) || !std::isfinite(s.gravity)) return "traj_solve: gravity must be > 0 (m/s^2)";
  if (!(s.max_time > 0.0) || !std::isfinite(s.max_time)) return "traj_solve: max_time must be > 0 (s)";
  if (!(s.area >= 0.0) || !std::isfinite(s.area)) return "traj_solve: area must be >= 0 (m^2)";
  if (!(s.cd >= 0.0) || !std::isfinite(s.cd)) return "traj_solve: cd must be >= 0";
  if (!std::isfinite(s.cl)) return "traj_solve: cl must be finite";
  if (!std::isfinite(s.ground) || s.ground > s.position[1]) {
    return "traj_solve: ground must be finite and not above the launch point";
  }
  const traj::Vec3 spin(s.spin[0], s.spin[1], s.spin[2]);
  const bool drag = s.cd > 0.0, lift = spin.norm() > 0.0 && s.cl != 0.0;
  if ((drag || lift) && !(s.area > 0.0)) return "traj_solve: cd or spin with cl needs area > 0 (m^2)";
  if ((drag || lift) && (!(s.air_density > 0.0) || !std::isfinite(s.air_density))) {
    return "traj_solve: cd or spin with cl needs air_density > 0 (kg/m^3)";
  }
  // The ground plane is y = 0 inside the core: the shot is shifted down by `ground`.
  p.body.mass = s.mass;
  p.body.area = s.area;
  p.launch.position = traj::Vec3(s.position[0], s.position[1] - s.ground, s.position[2]);
  p.launch.velocity = traj::Vec3(s.velocity[0], s.velocity[1], s.velocity[2]);
  if (p.launch.velocity.norm() > 0.0) p.launch.direction = p.launch.velocity.normalized();
  p.gravity = s.gravity;
  p.atmosphere.constant.density = drag || lift ? s.air_density : p.atmosphere.constant.density;
  p.wind.velocity = traj::Vec3(s.wind[0], s.wind[1], s.wind[2]);
  if (drag) p.drag = traj::DragDef{traj::QuadraticDrag{traj::ConstantCd{s.cd}}};
  if (lift) {
    traj::SpinDef sd;
    sd.rate = spin.norm();
    sd.axis = spin / sd.rate;
    sd.model = traj::ConstantCl{s.cl};
    p.spin = sd;
  }
  p.solver.max_time = s.max_time;
  return nullptr;
}

void to_c(const traj::Sample& in, double ground, traj_sample& out) {
  out.t = in.t;
  for (int k = 0; k < 3; ++k) {
    out.position[k] = in.x[k] + (k == 1 ? ground : 0.0);
    out.velocity[k] = in.x[3 + k];
  }
}

}  // namespace

extern "C" {

int traj_solve(const traj_shot* shot, double interval, traj_sample* samples, size_t capacity, traj_result* result,
               const char** error) {
  const char* why = nullptr;
  if (shot == nullptr || result == nullptr) {
    why = "traj_solve: shot and result must not be NULL";
  } else if (!(interval >= 0.0) || !std::isfinite(interval)) {
    why = "traj_solve: interval must be a finite number >= 0 (s)";
  } else if (interval > 0.0 && shot->max_time / interval > traj::io::kMaxRows) {
    why = "traj_solve: interval too small for max_time (more than 1e7 samples)";
  }
  try {
    traj::Problem p;
    if (why == nullptr) why = make_problem(*shot, p);
    if (why != nullptr) {
      if (error != nullptr) *error = why;
      return 1;
    }
    const double ground = shot->ground;
    std::size_t n = 0;
    traj::Sample last;
    const bool buffer = samples != nullptr && capacity > 0;
    traj::SampleSink sink;
    if (buffer) {
      sink = [&](const traj::Sample& row) {
        if (n + 1 < capacity) to_c(row, ground, samples[n]);
        last.t = row.t;
        last.x = row.x;
        ++n;
      };
    }
    traj::SolveOptions opt;
    opt.interval = interval;
    const traj::Summary sum = traj::solve(p, opt, sink);
    traj_result& r = *result;
    r.status = sum.status == traj::Status::impact || sum.status == traj::Status::ground ? TRAJ_STATUS_IMPACT
               : sum.status == traj::Status::max_time                                  ? TRAJ_STATUS_MAX_TIME
                                                                                       : TRAJ_STATUS_OTHER;
    const traj::StateVec& f = sum.final_state.x;
    r.time_of_flight = sum.time_of_flight.value_or(sum.final_state.t);
    r.range = std::hypot(f[0] - p.launch.position.x(), f[2] - p.launch.position.z());
    r.apex_height = (sum.apex ? sum.apex->x[1] : p.launch.position.y()) + ground;
    for (int k = 0; k < 3; ++k) {
      r.final_position[k] = f[k] + (k == 1 ? ground : 0.0);
      r.final_velocity[k] = f[3 + k];
    }
    r.max_speed = sum.max_speed;
    r.sample_count = buffer ? (n < capacity ? n : capacity) : 0;
    r.samples_dropped = buffer && n > capacity ? n - capacity : 0;
    if (buffer && n >= capacity) to_c(last, ground, samples[capacity - 1]);
    if (error != nullptr) *error = nullptr;
    return 0;
  } catch (const std::bad_alloc&) {
    why = "traj_solve: out of memory";
  } catch (...) {
    why = "traj_solve: the solver failed";
  }
  if (error != nullptr) *error = why;
  return 1;
}

}  // extern "C"
