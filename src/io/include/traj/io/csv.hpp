#pragma once
// Reading CSV back: a header row, then rows of the same width; fields may be
// quoted ("a, ""b""") as the writers quote them. For `traj plot --csv` on the
// output of `traj run`. Errors name the source and line.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

struct CsvTable {
  std::string source;                          // for messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each header.size() wide
  std::vector<std::size_t> lines;              // line number each row starts on
  // Index of the header column `name` (also written with its unit, "x[m]", as
  // --header-units writes it), or header.size().
  std::size_t column(std::string_view name) const;
  // The unit a header column names ("m" of "x[m]"), or "" when it names none.
  std::string_view unit(std::size_t col) const;
};

// Throws InputError ("shot.csv:7: 3 fields, the header has 9") for ragged
// rows, an unterminated quote or a missing header.
CsvTable parse_csv(std::string_view text, std::string_view source);

// read_file + parse_csv; "-" is stdin. Throws IoError when unreadable.
CsvTable load_csv(const std::string& path);

// A numeric field: empty is NaN (missing); anything else not a finite number
// ("nan", "inf" included) throws InputError naming the source, line and column.
double csv_number(const CsvTable& t, std::size_t row, std::size_t col);

}  // namespace io
}  // namespace traj
