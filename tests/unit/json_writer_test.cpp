// io::JsonWriter, the one JSON writer, and the summary CSV's field table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "traj/io/scenario.hpp"
#include "traj/io/writers.hpp"
#include "traj/solve.hpp"

namespace traj::io {
namespace {

TEST(JsonWriterTest, NestedObjectsAndArraysGetCommasAndColons) {
  std::string out;
  JsonWriter j(out);
  j.begin_object().field("a", 1).key("b").begin_object().field("c", "d").end_object();
  j.key("e").begin_array().value(1.5).begin_object().end_object().begin_array().end_array().value(true).end_array();
  j.field("f", false).end_object();
  EXPECT_EQ(out, R"({"a":1,"b":{"c":"d"},"e":[1.5,{},[],true],"f":false})");
}

TEST(JsonWriterTest, NumbersAreShortestRoundTripAndNonFiniteIsNull) {
  std::string out;
  JsonWriter j(out);
  j.begin_array().value(0.1).value(-0.0).value(1e300).value(std::nan("")).value(HUGE_VAL);
  j.value(std::optional<double>{}).value(std::optional<double>{2.5}).value(nullptr).end_array();
  EXPECT_EQ(out, "[0.1,0,1e+300,null,null,null,2.5,null]");
  // Round trip: the text reads back as the same double.
  const double x = 0.30000000000000004;
  std::string t;
  JsonWriter(t).value(x);
  EXPECT_EQ(std::strtod(t.c_str(), nullptr), x) << t;
}

TEST(JsonWriterTest, IntegersKeepEveryDigit) {
  std::string out;
  JsonWriter j(out);
  j.begin_array().value(std::numeric_limits<std::uint64_t>::max()).value(std::numeric_limits<std::int64_t>::min());
  j.value(std::size_t{7}).value(-3).end_array();
  EXPECT_EQ(out, "[18446744073709551615,-9223372036854775808,7,-3]");
}

TEST(JsonWriterTest, StringsAndKeysAreEscaped) {
  std::string out;
  JsonWriter j(out);
  j.begin_object().field("k\"ey", "a\\b\n\x01").end_object();
  EXPECT_EQ(out, R"({"k\"ey":"a\\b\n\u0001"})");
}

TEST(JsonWriterTest, UnbalancedCloseThrows) {
  std::string out;
  JsonWriter j(out);
  EXPECT_THROW(j.end_object(), std::logic_error);
  j.begin_object().key("k");
  EXPECT_THROW(j.end_object(), std::logic_error);  // a key without its value
}

// The summary CSV's header and rows come from one table: every row has the
// header's width, with and without the optional spin and rocket fields.
TEST(SummaryCsvTest, RowsHaveTheHeaderWidth) {
  const std::string header = summary_csv_header();
  const auto width = [](const std::string& line) { return std::count(line.begin(), line.end(), ','); };
  // The JSON's fields in the JSON's order, groups flattened (tests/unit/field_tables_test.cpp).
  EXPECT_EQ(header,
            "name,status,solver,units,case,time_of_flight,range,apex_time,apex_height,apex_x,apex_z,"
            "impact_time,impact_x,impact_y,impact_z,impact_vx,impact_vy,impact_vz,impact_speed,impact_angle_deg,"
            "target_time,target_distance,target_x,target_y,target_z,target_speed,target_drop,target_drop_moa,"
            "target_drop_mil,target_windage,target_windage_moa,target_windage_mil,target_energy,target_angle_deg,"
            "target_spin_drift,final_time,final_x,final_y,final_z,final_vx,final_vy,final_vz,final_speed,max_speed,max_acceleration,"
            "steps,rhs_evals,rejected_steps,terminal_velocity,max_mach,stability_factor,spin_drift,spin_model,spin_factor,cd_model,"
            "liftoff_time,burnout_time,burnout_speed,burnout_altitude,burnout_x,burnout_mass,rail_exit_time,"
            "rail_exit_speed,total_impulse,propellant_mass\n");
  EXPECT_EQ(width(header), 64) << header;  // 65 columns
  for (const char* f : {"same_level_si.json", "golf_slice.json", "model_rocket.json", "rifle_308_spin_drift.json"}) {
    const auto scenarios = load_scenarios(std::string(TRAJ_SOURCE_DIR) + "/scenarios/" + f, {});
    ASSERT_EQ(scenarios.size(), 1u) << f;
    Scenario s = scenarios[0];
    const Summary sum = solve(s.problem, SolveOptions{}, nullptr);
    std::string row;
    append_summary_csv(row, s, sum);
    EXPECT_EQ(width(row), width(header)) << f << ": " << row;
    EXPECT_EQ(row.back(), '\n') << f;
    // A name with a comma is quoted, and still one field.
    s.name = "a,b";
    std::string quoted;
    append_summary_csv(quoted, s, sum);
    EXPECT_EQ(quoted.rfind("\"a,b\",", 0), 0u) << quoted;
    EXPECT_EQ(width(quoted), width(header) + 1) << f;  // the comma inside the quotes
  }
}

// Every CSV text field: control characters shown as in messages, so no raw
// NUL, tab or line break reaches the output; quoted when it holds a comma or quote.
TEST(CsvFieldTest, ControlCharactersAreEscaped) {
  const auto field = [](std::string_view v) {
    std::string out;
    append_csv_field(out, v);
    return out;
  };
  EXPECT_EQ(field("plain name"), "plain name");
  EXPECT_EQ(field(std::string_view("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(field("line\nbreak\r\tx\x1f\x7f"), "line\\nbreak\\r\\tx\\x1f\\x7f");
  EXPECT_EQ(field("a,\"b\"\n"), "\"a,\"\"b\"\"\\n\"");
  EXPECT_EQ(field("caf\xc3\xa9"), "caf\xc3\xa9");  // UTF-8 passes through
}

// --precision: every writer's numbers in N significant digits; integers and
// exact writers (per-sample records) untouched; the default back afterwards.
struct DigitsGuard {
  explicit DigitsGuard(int d) { set_significant_digits(d); }
  ~DigitsGuard() { set_significant_digits(0); }
};

TEST(JsonWriterTest, SignificantDigitsRoundEveryNumber) {
  {
    const DigitsGuard g(3);
    std::string out;
    JsonWriter j(out);
    j.begin_array().value(2.0 / 3.0).value(1234567.0).value(-0.0).value(0.1).value(std::nan(""));
    j.value(std::uint64_t{123456789}).end_array();
    EXPECT_EQ(out, "[0.667,1.23e+06,0,0.1,null,123456789]");
    std::string exact;
    JsonWriter(exact, true).value(2.0 / 3.0);
    EXPECT_EQ(std::strtod(exact.c_str(), nullptr), 2.0 / 3.0) << exact;
    std::string csv;
    append_number(csv, 2.0 / 3.0, "");
    EXPECT_EQ(csv, "0.667");
  }
  std::string out;
  JsonWriter(out).value(2.0 / 3.0);
  EXPECT_EQ(out, "0.6666666666666666");  // the default again: shortest round trip
  EXPECT_THROW(set_significant_digits(18), std::invalid_argument);
}

}  // namespace
}  // namespace traj::io
