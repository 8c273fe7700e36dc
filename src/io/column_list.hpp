#pragma once
// --columns LIST, for every output that takes one (the trajectory CSV in
// writers.cpp, the range table in range_table.cpp): the comma-separated
// names, trimmed, each resolved by `find` (which throws its own "unknown
// column" message); an empty name, or one listed twice, is an error naming
// the columns `available`. Private to io.
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "traj/io/error.hpp"

namespace traj::io::detail {

template <class Index, class Find>
std::vector<Index> pick_columns(std::string_view list, const std::string& available, Find&& find) {
  std::vector<Index> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    std::string_view name = list.substr(start, comma - start);
    while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
    while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
    if (name.empty()) throw InputError(fmt::format("--columns: an empty column name; available: {}", available));
    const Index i = find(name);
    if (std::find(out.begin(), out.end(), i) != out.end()) {
      throw InputError(fmt::format("--columns: \"{}\" is listed twice", name));
    }
    out.push_back(i);
    if (comma == list.size()) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace traj::io::detail
