// The batch in its own file, beside the ensemble rather than in it: the
// lanes (ensemble.cpp) know how to step many problems at once, this knows
// only which entries are problems and where their summaries go.
#include "traj/batch.hpp"

#include <vector>

#include "traj/ensemble.hpp"

namespace traj {

void solve_batch(std::span<const Problem* const> problems, std::span<std::optional<Summary>> summaries) {
  // solve_many takes the problems side by side: the valid entries, copied in order.
  std::vector<Problem> valid;
  valid.reserve(problems.size());
  for (const Problem* p : problems) {
    if (p) valid.push_back(*p);
  }
  std::vector<Summary> solved(valid.size());
  solve_many(valid, solved);
  std::size_t j = 0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (problems[i]) {
      summaries[i] = std::move(solved[j++]);
    } else {
      summaries[i].reset();
    }
  }
}

}  // namespace traj
