#pragma once
// CSV and JSON writers. Numbers leave the core in SI and are converted to
// the scenario's unit system here. Every number printed is finite: a
// non-finite value is written as null (JSON) or an empty field (CSV).
// Every number is formatted by append_number, in the one format that
// set_significant_digits chooses.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "traj/io/scenario.hpp"
#include "traj/result.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

// Which trajectory columns an output has: a set over the table of
// src/io/include/traj/io/columns.hpp (the one list of columns, in CSV order).
struct Columns {
  std::uint32_t mask = 0;  // bit i: trajectory_columns()[i]
  bool event = false;      // the last column: the event on the row (a rocket or recovery devices)
  // --columns: the output's columns in this order, as indices into trajectory_columns() or
  // kScenario, kEvent; empty: every column of the mask, then scenario (if asked for), then event.
  std::vector<int> picked;
  static constexpr int kScenario = -1, kEvent = -2;
  static Columns of(const Scenario& s);  // the columns available for s
  static Columns all();                  // every column
  void merge(const Columns& o) {  // the union, for one header over several scenarios
    mask |= o.mask;
    event = event || o.event;
  }
  // Restricts the output to `list` ("t,x,y"), in its order. Throws InputError naming
  // an unknown, unavailable or repeated column and listing the available ones
  // (scenario only when `scenario_column`).
  void pick(std::string_view list, bool scenario_column);
  std::vector<int> order(bool scenario_column) const;
};

// "t,x,y,z,vx,vy,vz,speed[,re][,cd][,mach][,spin,cl][,mass][,thrust][,scenario][,event]"
// (or the picked columns); with `units`, each name with its unit: "x[m]", "t[s]", "re".
std::string trajectory_csv_header(const Columns& c, bool scenario_column,
                                  std::optional<UnitSystem> units = std::nullopt);
void append_trajectory_csv_row(std::string& out, const Scenario& s, const Columns& c, const Sample& row,
                               bool scenario_column);

// The solver's name in every output: "analytic" or "numeric".
std::string_view to_string(SolverKind k);

// One line: {"summary": {...}, "trajectory": [{...}, ...]}; the rows' keys are `picked`'s
// columns when given (else every column of s).
void append_run_json(std::string& out, const Scenario& s, const Summary& sum, const std::vector<Sample>& rows,
                     const Columns* picked = nullptr);

// One line of JSON (JSON Lines for several).
void append_summary_json(std::string& out, const Scenario& s, const Summary& sum);
// A sweep point's line: the varied values first ({"launch.angle":30,...), then the summary's fields.
void append_summary_json(std::string& out, const Scenario& s, const Summary& sum,
                         const std::vector<std::string>& value_keys, const std::vector<double>& values);
// A sweep point that is no valid scenario: {"launch.angle":30,...,"index":i,"status":"error","error":"..."}
void append_point_error_json(std::string& out, const std::vector<std::string>& value_keys,
                             const std::vector<double>& values, std::size_t index, std::string_view error);
// One header, then one row per scenario: both from one column table (src/io/writers.cpp).
// With `units`, each name with its unit ("range[m]", "steps"), the unit table of the JSON writers.
std::string summary_csv_header(std::optional<UnitSystem> units = std::nullopt);
void append_summary_csv(std::string& out, const Scenario& s, const Summary& sum);

// A CSV text field, the same in every CSV traj writes: control characters
// (C0 and DEL) shown as in messages (\n, \r, \t, \xNN; io::one_line), so
// a record is one line and holds no raw NUL; then RFC 4180 quoting when the
// text holds a comma or a double quote (a quote doubled).
void append_csv_field(std::string& out, std::string_view v);

// How every writer prints a number (--precision): 0, the default, is the
// shortest form that reads back exactly ("0.1", "1e+300"); 1..17 rounds to
// that many significant digits ("%.Ng": 3 gives "0.333", "1.23e+06"). Set
// once, before the output is written; integers are never rounded.
void set_significant_digits(int digits);
int significant_digits();
// A finite number in that format (-0 as 0); `if_not_finite` otherwise.
// `digits` overrides the format (0: shortest round-trip) when >= 0.
void append_number(std::string& out, double v, std::string_view if_not_finite, int digits = -1);

// --pretty: every JsonWriter not `exact` writes indented JSON (two spaces a
// level, one key or element a line) instead of one line a record. Set once,
// before the output is written.
void set_pretty_json(bool pretty);

// JSON string literal with escapes.
void append_json_string(std::string& out, std::string_view s);

// The one JSON writer: appends objects and arrays to `out`, commas and
// colons placed for the caller, keys in call order. Numbers are written by
// append_number, a non-finite number or std::nullopt as null, strings
// escaped by append_json_string.
//   JsonWriter j(out);
//   j.begin_object().field("name", s.name).key("apex").begin_object().field("height", h).end_object();
//   j.end_object();
class JsonWriter {
 public:
  // `exact`: shortest round-trip numbers whatever set_significant_digits says
  // (records meant to be read back, as Monte Carlo's per-sample files).
  // Exact records are also compact whatever set_pretty_json says.
  explicit JsonWriter(std::string& out, bool exact = false);

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);  // inside an object, before each value

  JsonWriter& value(double v);
  JsonWriter& value(std::optional<double> v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& value(const std::string& v) { return value(std::string_view(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::nullptr_t);
  template <class I>
    requires(std::is_integral_v<I> && !std::is_same_v<I, bool>)
  JsonWriter& value(I v) {
    if constexpr (std::is_signed_v<I>) {
      return signed_value(static_cast<std::int64_t>(v));
    } else {
      return unsigned_value(static_cast<std::uint64_t>(v));
    }
  }

  // key(k).value(v)
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    return key(k).value(v);
  }

 private:
  JsonWriter& signed_value(std::int64_t v);
  JsonWriter& unsigned_value(std::uint64_t v);
  void separate();  // the comma before an element, unless it is the first
  void open(char c);
  void close(char c);

  std::string& out_;
  int digits_;  // append_number's override: -1 the set format, 0 exact
  std::uint64_t has_elements_ = 0;  // bit d: the container at depth d has an element already
  int depth_ = 0;
  bool after_key_ = false;
  bool pretty_ = false;
};

}  // namespace io
}  // namespace traj
