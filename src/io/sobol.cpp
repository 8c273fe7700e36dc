#include "traj/io/sobol.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace traj::io {

namespace {

constexpr std::string_view kText =
#include "traj_sobol_directions.inc"
    ;

std::vector<SobolDimension> parse() {
  std::vector<SobolDimension> table;
  std::istringstream in{std::string(kText)};
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    unsigned d = 0;
    SobolDimension dim;
    row >> d >> dim.degree >> dim.coefficients;
    dim.m.resize(dim.degree);
    for (std::uint32_t& m : dim.m) row >> m;
    bool ok = row && d == table.size() + 2 && dim.degree >= 1 && dim.degree <= 31 &&
              dim.coefficients < (1U << (dim.degree - 1));
    for (std::size_t k = 0; ok && k < dim.m.size(); ++k) ok = dim.m[k] % 2 == 1 && dim.m[k] < (2U << k);
    if (!ok) throw std::logic_error("data/sobol_joe_kuo.txt line " + std::to_string(line_no) + ": not d s a m_1..m_s");
    table.push_back(std::move(dim));
  }
  return table;
}

}  // namespace

const std::vector<SobolDimension>& sobol_direction_numbers() {
  static const std::vector<SobolDimension> table = parse();
  return table;
}

}  // namespace traj::io
