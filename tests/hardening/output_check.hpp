#pragma once
// Checks of what traj prints: every number finite, nulls/empty fields only
// where the run says why (no impact, no apex, non_finite).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_traj.hpp"

namespace traj::test {

inline void expect_finite_json(const nlohmann::json& j, bool allow_null, const std::string& where) {
  if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
  } else if (j.is_null()) {
    EXPECT_TRUE(allow_null) << "null number in " << where;
  } else if (j.is_structured()) {
    for (const auto& [k, v] : j.items()) expect_finite_json(v, allow_null, where + "." + k);
  }
}

// A summary object: every number finite, null only where the run says why:
// impact, time_of_flight and range without status impact (and never an impact
// without it), apex when the body never rose; anything with non_finite. The
// final state is always there.
inline void expect_finite_summary(const nlohmann::json& s, const std::string& where) {
  const std::string status = s.value("status", "");
  const bool degraded = status == "non_finite";
  EXPECT_TRUE(s.contains("final") && s["final"].is_object()) << where << ": no final state";
  if (s.contains("impact")) {
    EXPECT_EQ(s["impact"].is_object(), status == "impact") << where << ": impact with status " << status;
  }
  for (const auto& [k, v] : s.items()) {
    const bool may_be_null = degraded || k == "apex" ||
                             (status != "impact" && (k == "impact" || k == "time_of_flight" || k == "range"));
    if (v.is_null()) {
      EXPECT_TRUE(may_be_null) << "null " << where << "." << k << " with status " << status;
      continue;
    }
    expect_finite_json(v, degraded, where + "." + k);
  }
}

// Parses JSON Lines; every line an object.
inline std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  for (const std::string& l : lines(text)) {
    out.push_back(nlohmann::json::parse(l, nullptr, false));
    EXPECT_FALSE(out.back().is_discarded()) << l;
  }
  return out;
}

// Numeric CSV (no quoted fields): same width as the header, every field a finite number
// but the trajectory's last column `event` (a rocket's or recovery's: a name, or empty).
inline std::size_t expect_finite_csv(const std::string& text, bool allow_empty) {
  const auto rows = lines(text);
  EXPECT_FALSE(rows.empty());
  if (rows.empty()) return 0;
  const auto width = static_cast<std::size_t>(std::count(rows[0].begin(), rows[0].end(), ',')) + 1;
  const bool event_column = rows[0].size() >= 6 && rows[0].compare(rows[0].size() - 6, 6, ",event") == 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::vector<std::string> fields;
    std::string f;
    for (char c : rows[r] + ",") {
      if (c == ',') {
        fields.push_back(f);
        f.clear();
      } else {
        f += c;
      }
    }
    EXPECT_EQ(fields.size(), width) << rows[r];
    if (event_column && !fields.empty()) fields.pop_back();
    for (const std::string& v : fields) {
      if (v.empty()) {
        EXPECT_TRUE(allow_empty) << "empty field in row " << r << ": " << rows[r];
        continue;
      }
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      EXPECT_EQ(end, v.c_str() + v.size()) << v;
      EXPECT_TRUE(std::isfinite(x)) << rows[r];
    }
  }
  return rows.size() - 1;
}

}  // namespace traj::test
