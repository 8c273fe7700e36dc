#pragma once
// A Monte Carlo run in M shards, each with --samples-out into `dir`, then
// merged: what a user scaling out does (docs/many-runs.md).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_traj.hpp"
#include "scratch_dir.hpp"

namespace traj::test {

// Runs `run` (a montecarlo command) as shards 0/M .. M-1/M, each exiting 0,
// then `merge_head` (e.g. {"montecarlo", "--merge"}) over their files; returns the merge.
inline RunResult run_shards_and_merge(const std::vector<std::string>& run, std::vector<std::string> merge_head,
                                      int shards, const ScratchDir& dir, const std::string& tag) {
  for (int k = 0; k < shards; ++k) {
    const std::string out = dir.file(tag + std::to_string(k) + ".jsonl");
    std::vector<std::string> a = run;
    a.insert(a.end(), {"--shard", std::to_string(k) + "/" + std::to_string(shards), "--samples-out", out});
    const RunResult r = run_traj(a);
    EXPECT_EQ(r.rc, 0) << "shard " << k << ": " << r.err;
    merge_head.push_back(out);
  }
  return run_traj(merge_head);
}

}  // namespace traj::test
