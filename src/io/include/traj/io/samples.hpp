#pragma once
// Monte Carlo per-sample records: one JSON line (or CSV row) per sample, in
// the scenario's units, written with shortest round-trip numbers so that a
// merge of shard files reads back exactly the values the run used.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace traj::io {

struct SampleRecord {
  std::uint64_t sample = 0;
  std::string status;  // a traj::Status name, or "error"
  std::string error;   // when status is "error"
  std::string units;   // "si" or "english"
  std::vector<double> values;  // the drawn inputs, in the order of `paths`
  // NaN where absent (null in JSON, empty in CSV): every impact figure of a sample that did
  // not reach the target plane, and the apex of one that never rose.
  double range = 0.0, drift = 0.0, apex = 0.0, time_of_flight = 0.0, impact_speed = 0.0;
  double impact_x = 0.0, impact_z = 0.0;  // downrange and lateral offset of the impact from the launch point
};

// {"sample":i,"units":"si","launch.speed":70.3,...,"status":"impact","range":...}
void append_sample_json(std::string& out, const SampleRecord& r, const std::vector<std::string>& paths);
std::string sample_csv_header(const std::vector<std::string>& paths);
void append_sample_csv(std::string& out, const SampleRecord& r);

// Reads one JSON line written by append_sample_json. `where` names the file
// and line for errors (InputError). The drawn values are not read back.
SampleRecord parse_sample_json(std::string_view line, const std::string& where);

}  // namespace traj::io
