#pragma once
// What every fuzz target shares: a loud failure (abort, so libFuzzer keeps
// the input), and checks of the writers' promise that every number is finite.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace traj::fuzz {

[[noreturn]] inline void fail(std::string_view what, std::string_view detail = {}) {
  std::fprintf(stderr, "FUZZ CHECK FAILED: %.*s\n%.*s\n", static_cast<int>(what.size()), what.data(),
               static_cast<int>(std::min<std::size_t>(detail.size(), 2000)), detail.data());
  std::abort();
}

inline void check(bool ok, std::string_view what, std::string_view detail = {}) {
  if (!ok) fail(what, detail);
}

// Every number in a JSON value is finite; nulls only where allowed.
inline void check_json_numbers(const nlohmann::json& j, bool allow_null, std::string_view line) {
  if (j.is_number_float()) check(std::isfinite(j.get<double>()), "non-finite JSON number", line);
  if (j.is_null()) check(allow_null, "null JSON number while the run ended normally", line);
  if (j.is_structured())
    for (const auto& v : j) check_json_numbers(v, allow_null, line);
}

// A summary object: nulls only where the run says why (impact, time_of_flight
// and range without status impact, target without status target, apex when
// the body never rose, anything with non_finite); an impact only with status
// impact, a target point only with status target; the final state always.
inline void check_summary_json(const nlohmann::json& s, std::string_view line) {
  const std::string status = s.value("status", "");
  const bool degraded = status == "non_finite";
  check(s.contains("final") && s["final"].is_object(), "summary without a final state", line);
  check(!s.contains("impact") || s["impact"].is_object() == (status == "impact"), "impact without status impact", line);
  check(!s.contains("target") || s["target"].is_object() == (status == "target"), "target without status target", line);
  for (const auto& [k, v] : s.items()) {
    const bool may_be_null = degraded || k == "apex" ||
                             (status != "impact" && (k == "impact" || k == "time_of_flight" || k == "range")) ||
                             (status != "target" && k == "target");
    if (v.is_null()) {
      check(may_be_null, "null summary field the run does not explain", line);
      continue;
    }
    check_json_numbers(v, degraded, line);
  }
}

// Each line is valid JSON, no literal nan/inf token, every number finite;
// summaries (a line with "status", or run's {"summary", "trajectory"}) as check_summary_json.
inline void check_json_lines(const std::string& text, bool allow_null) {
  check(!text.empty() && text.back() == '\n', "JSON output does not end with a newline");
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line(text.data() + pos, nl - pos);
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    check(!j.is_discarded(), "writer produced invalid JSON", line);
    if (j.is_object() && j.contains("summary")) {
      check_summary_json(j["summary"], line);
      check_json_numbers(j["trajectory"], allow_null, line);
    } else if (j.is_object() && j.contains("status")) {
      check_summary_json(j, line);
    } else {
      check_json_numbers(j, allow_null, line);
    }
    pos = nl + 1;
  }
}

inline std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t p = s.find(sep, start);
    out.push_back(s.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start));
    if (p == std::string_view::npos) return out;
    start = p + 1;
  }
}

// A CSV whose first `skip` fields of each row are text and the rest numbers:
// same field count as the header, every number finite. A field may be empty
// only if `allow_empty`, or if it is one of the last `optional_tail` fields.
// Columns named in `optional` (by the header) may be empty in any case; columns
// named in `words` hold text (a trajectory's `event`: "liftoff", "apogee").
inline void check_csv(const std::string& text, std::size_t skip, bool allow_empty,
                      const std::vector<std::string_view>& optional = {},
                      const std::vector<std::string_view>& words = {}) {
  check(!text.empty() && text.back() == '\n', "CSV output does not end with a newline");
  const auto rows = split(std::string_view(text).substr(0, text.size() - 1), '\n');
  const auto header = split(rows.front(), ',');
  const std::size_t width = header.size();
  const auto may_be_empty = [&](std::size_t i) {
    for (std::string_view o : optional)
      if (header[i] == o) return true;
    return allow_empty;
  };
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto fields = split(rows[r], ',');
    check(fields.size() == width, "CSV row width differs from the header", rows[r]);
    for (std::size_t i = skip; i < fields.size(); ++i) {
      if (std::find(words.begin(), words.end(), header[i]) != words.end()) continue;
      const std::string f(fields[i]);
      if (f.empty()) {
        check(may_be_empty(i), "empty CSV number the run does not explain", rows[r]);
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      check(end == f.c_str() + f.size(), "CSV field is not a number", rows[r]);
      check(std::isfinite(v), "non-finite CSV number", rows[r]);
    }
  }
}

}  // namespace traj::fuzz
