#pragma once
// Runs the traj executable as a user would: arguments, optional stdin text;
// captures exit code, stdout and stderr.
#include <string>
#include <vector>

namespace traj::test {

struct RunResult {
  int rc = -1;
  std::string out;
  std::string err;
};

RunResult run_traj(const std::vector<std::string>& args, const std::string& stdin_text = "");

// Lines of text (without the trailing newline).
std::vector<std::string> lines(const std::string& text);

// Fields of one CSV line (no quoting: traj's numeric rows).
std::vector<std::string> split_csv(const std::string& line);

// The value of column `name` in `row`, given the header line; NaN if absent.
double csv_value(const std::string& header, const std::string& row, const std::string& name);

// The number after the first "key": in text at or after `from` (traj's JSON
// output); NaN when the key is absent or its value is not a number (null).
double field(const std::string& text, const std::string& key, std::size_t from = 0);

// Path of a file under the source tree.
std::string source_path(const std::string& rel);

}  // namespace traj::test
