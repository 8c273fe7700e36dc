#include "traj/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "traj/io/error.hpp"
#include "traj/io/tables.hpp"

namespace traj::io {

std::size_t CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  for (std::size_t i = 0; i < header.size(); ++i) {  // --header-units: "x[m]"
    const std::string_view h = header[i];
    if (h.size() > name.size() + 2 && h.starts_with(name) && h[name.size()] == '[' && h.back() == ']') return i;
  }
  return header.size();
}

std::string_view CsvTable::unit(std::size_t col) const {
  const std::string_view h = header.at(col);
  const std::size_t open = h.find('[');
  if (open == std::string_view::npos || open == 0 || h.back() != ']') return {};
  return h.substr(open + 1, h.size() - open - 2);
}

CsvTable parse_csv(std::string_view text, std::string_view source) {
  CsvTable t;
  t.source = std::string(source);
  std::vector<std::string> record;
  std::string field;
  std::size_t line = 1, record_line = 1;
  bool quoted = false, any = false;  // any: the record has content
  const auto end_record = [&] {
    record.push_back(std::move(field));
    field.clear();
    if (any) {
      if (t.header.empty()) {
        t.header = std::move(record);
      } else if (record.size() != t.header.size()) {
        throw InputError(fmt::format("{}:{}: {} fields, the header has {}", source, record_line, record.size(),
                                     t.header.size()));
      } else {
        t.rows.push_back(std::move(record));
        t.lines.push_back(record_line);
      }
    }
    record.clear();
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        if (ch == '\n') ++line;
        field += ch;
      }
      continue;
    }
    switch (ch) {
      case '"':
        quoted = true;
        any = true;
        break;
      case ',':
        record.push_back(std::move(field));
        field.clear();
        any = true;
        break;
      case '\r': break;
      case '\n':
        end_record();
        record_line = ++line;
        break;
      default:
        field += ch;
        any = true;
    }
  }
  if (quoted) throw InputError(fmt::format("{}:{}: unterminated quoted field", source, record_line));
  end_record();
  if (t.header.empty()) throw InputError(fmt::format("{}: empty: expected a header row", source));
  return t;
}

CsvTable load_csv(const std::string& path) { return parse_csv(read_file(path), path); }

double csv_number(const CsvTable& t, std::size_t row, std::size_t col) {
  const std::string& s = t.rows[row][col];
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e) {
    throw InputError(
        fmt::format("{}:{}: column '{}': not a number: \"{}\"", t.source, t.lines[row], t.header[col], s));
  }
  if (!std::isfinite(v)) {  // "nan", "inf", "infinity": traj never writes them, and no picture can place them
    throw InputError(
        fmt::format("{}:{}: column '{}': not a finite number: \"{}\"", t.source, t.lines[row], t.header[col], s));
  }
  return v;
}

}  // namespace traj::io
