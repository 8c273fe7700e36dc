#include "run_traj.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace traj::test {

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}
}  // namespace

RunResult run_traj(const std::vector<std::string>& args, const std::string& stdin_text) {
  char dir_template[] = "/tmp/traj_test_XXXXXX";
  const std::string dir = mkdtemp(dir_template);
  const std::string in = dir + "/in", out = dir + "/out", err = dir + "/err";
  {
    std::ofstream f(in, std::ios::binary);
    f << stdin_text;
  }
  std::string cmd = quote(TRAJ_EXE);
  for (const auto& a : args) cmd.append(" ").append(quote(a));
  // Appended piece by piece: operator+ chains trip a GCC 12 -Wrestrict false positive.
  cmd.append(" <").append(quote(in)).append(" >").append(quote(out)).append(" 2>").append(quote(err));
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(in.c_str());
  std::remove(out.c_str());
  std::remove(err.c_str());
  rmdir(dir.c_str());
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream ss(text);
  for (std::string l; std::getline(ss, l);) v.push_back(l);
  return v;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

double field(const std::string& text, const std::string& key, std::size_t from) {
  const std::string k = "\"" + key + "\":";
  const std::size_t p = text.find(k, from);
  if (p == std::string::npos) return std::nan("");
  const char* begin = text.c_str() + p + k.size();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  return end == begin ? std::nan("") : v;
}

double csv_value(const std::string& header, const std::string& row, const std::string& name) {
  const auto h = split_csv(header), r = split_csv(row);
  for (std::size_t i = 0; i < h.size() && i < r.size(); ++i)
    if (h[i] == name) return r[i].empty() ? std::nan("") : std::stod(r[i]);
  return std::nan("");
}

std::string source_path(const std::string& rel) { return std::string(TRAJ_SOURCE_DIR) + "/" + rel; }

}  // namespace traj::test
