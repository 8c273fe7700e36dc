// io::parse_cd_table on arbitrary text. Expected: a table that satisfies its
// documented invariants (>= 2 rows, abscissae (log10 Re or Mach) strictly
// increasing and finite, Cd finite and > 0) and interpolates to a finite Cd
// within its range, or
// io::InputError naming the file. Anything else crashes.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "traj/io/error.hpp"
#include "traj/io/tables.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  using traj::fuzz::check;
  traj::TableCd t;
  try {
    t = traj::io::parse_cd_table(text, "fuzz.csv");
  } catch (const traj::io::InputError& e) {
    const std::string_view msg = e.what();
    check(msg.rfind("fuzz.csv", 0) == 0, "error does not name the file", msg);
    return 0;
  }
  check(t.cd.size() >= 2 && t.cd.size() == t.x.size(), "table size invariant broken", text);
  for (std::size_t i = 0; i < t.cd.size(); ++i) {
    check(std::isfinite(t.x[i]) && std::isfinite(t.cd[i]) && t.cd[i] > 0.0, "non-finite or non-positive row", text);
    if (i > 0) check(t.x[i] > t.x[i - 1], "abscissae not strictly increasing", text);
  }
  const double lo = *std::min_element(t.cd.begin(), t.cd.end());
  const double hi = *std::max_element(t.cd.begin(), t.cd.end());
  auto probe = [&](double x) {
    const double cd = t.at_x(x);
    check(std::isfinite(cd) && cd >= lo && cd <= hi, "interpolated Cd outside the table's range", text);
  };
  for (double x : {-1e300, -3.0, 0.0, 1.0, 5.0, 1e300}) probe(x);
  for (double v : {0.0, 1e-300, 1e-3, 1.0, 1e5, 1e300}) {
    const double cd = t.at(v, v);
    check(std::isfinite(cd) && cd >= lo && cd <= hi, "interpolated Cd outside the table's range", text);
  }
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    probe(t.x[i]);
    if (i + 1 < t.x.size()) probe(0.5 * (t.x[i] + t.x[i + 1]));
  }
  return 0;
}
