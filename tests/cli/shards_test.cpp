// Shards that know where they belong (issue 24, item 2): every per-sample
// record and every shard's statistics carry the run's identity (the scenario's
// digest, the seed, the distributions, the run's N, shard K/M), and
// `montecarlo --merge` refuses files that are not the shards of one run, a
// shard given twice and a shard left out: exit 2, one line, nothing on stdout.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "run_traj.hpp"
#include "scratch_dir.hpp"

namespace traj::test {
namespace {

using json = nlohmann::json;

const std::string kGolf = source_path("scenarios/golf_dop853.json");
constexpr const char* kSamples = "300";  // three shards of 100


// montecarlo over kGolf with `vary` (one option and its value), shard `shard` ("" for the whole
// run), its samples into `samples_out`; returns the statistics line.
std::string mc(const std::string& samples_out, const std::string& seed, const std::string& shard,
               const std::vector<std::string>& vary = {"--vary-normal", "launch.speed=70,1.5"}) {
  std::vector<std::string> args{"montecarlo", kGolf, "--samples", kSamples, "--seed", seed, "--samples-out", samples_out};
  args.insert(args.end(), vary.begin(), vary.end());
  if (!shard.empty()) args.insert(args.end(), {"--shard", shard});
  const RunResult r = run_traj(args);
  EXPECT_EQ(r.rc, 0) << r.err;
  return r.out;
}

class ShardsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    single_ = mc(t_.file("all.jsonl"), "1", "");
    for (int k = 0; k < 3; ++k) {
      shard_stats_.push_back(mc(t_.file("sh" + std::to_string(k) + ".jsonl"), "1", std::to_string(k) + "/3"));
    }
  }
  std::string sh(int k) const { return t_.file("sh" + std::to_string(k) + ".jsonl"); }
  // `montecarlo --merge FILES` refused: exit 2, no output, and stderr exactly `line`.
  void expect_refused(const std::vector<std::string>& files, const std::string& line) const {
    std::vector<std::string> args{"montecarlo", "--merge"};
    args.insert(args.end(), files.begin(), files.end());
    const RunResult r = run_traj(args);
    EXPECT_EQ(r.rc, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 300);
    EXPECT_EQ(r.err, line + "\n");
  }
  ScratchDir t_{"shards"};
  std::string single_;
  std::vector<std::string> shard_stats_;
};

TEST_F(ShardsTest, EveryRecordCarriesTheRunsIdentity) {
  std::ifstream in(sh(1));
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    const json r = json::parse(line);
    EXPECT_EQ(r["name"], "golf_dop853") << line;
    EXPECT_EQ(r["digest"].get<std::string>().size(), 16u) << line;
    EXPECT_EQ(r["seed"], 1) << line;
    EXPECT_EQ(r["vary"], "launch.speed~normal(70 1.5)") << line;
    EXPECT_EQ(r["run_samples"], 300) << line;
    EXPECT_EQ(r["shard"], "1/3") << line;
    ++n;
  }
  EXPECT_EQ(n, 100u);
  // And so does the shard's summary.
  const json s = json::parse(shard_stats_[1]);
  EXPECT_EQ(s["shard"], "1/3");
  EXPECT_EQ(s["seed"], 1);
  EXPECT_EQ(s["vary"], "launch.speed~normal(70 1.5)");
  EXPECT_EQ(s["run_samples"], 300);
  EXPECT_EQ(s["digest"], json::parse(single_)["digest"]);
}

TEST_F(ShardsTest, FullSetMergesToTheSingleRunByteForByte) {
  const RunResult m = run_traj({"montecarlo", "--merge", sh(0), sh(1), sh(2)});
  ASSERT_EQ(m.rc, 0) << m.err;
  EXPECT_TRUE(m.err.empty()) << m.err;
  // The single run's line but for "merged":3 in place of its "shard":"0/1".
  std::string expected = single_;
  const std::string shard = "\"shard\":\"0/1\",";
  ASSERT_NE(expected.find(shard), std::string::npos) << single_;
  expected.erase(expected.find(shard), shard.size());
  expected.insert(expected.find("\"units\""), "\"merged\":3,");
  EXPECT_EQ(m.out, expected);
  // The merged output keeps the run's name and seed.
  const json j = json::parse(m.out);
  EXPECT_EQ(j["name"], "golf_dop853");
  EXPECT_EQ(j["seed"], 1);
}

TEST_F(ShardsTest, ShardsOfAnotherSeedAreRefused) {
  const std::string other = t_.file("seed2.jsonl");
  mc(other, "2", "1/3");
  expect_refused({sh(0), other, sh(2)},
                 "traj: --merge: " + other + ":1: not a shard of the same run as " + sh(0) + ":1: seed 2, not 1");
}

TEST_F(ShardsTest, ShardsVaryingOtherInputsAreRefused) {
  const std::string other = t_.file("angle.jsonl");
  mc(other, "1", "1/3", {"--vary-uniform", "launch.angle=10,12"});
  expect_refused({sh(0), other, sh(2)}, "traj: --merge: " + other + ":1: not a shard of the same run as " + sh(0) +
                                            ":1: vary \"launch.angle~uniform(10 12)\", not \"launch.speed~normal(70 1.5)\"");
  // Another distribution of the same path is another run too.
  const std::string wider = t_.file("wider.jsonl");
  mc(wider, "1", "1/3", {"--vary-normal", "launch.speed=70,2"});
  expect_refused({sh(0), wider, sh(2)}, "traj: --merge: " + wider + ":1: not a shard of the same run as " + sh(0) +
                                            ":1: vary \"launch.speed~normal(70 2)\", not \"launch.speed~normal(70 1.5)\"");
}

TEST_F(ShardsTest, ShardsOfAnotherScenarioAreRefused) {
  const std::string other = t_.file("calm.jsonl");
  const RunResult r = run_traj({"montecarlo", kGolf, "--set", "wind=[0,0,0]", "--samples", kSamples, "--seed", "1",
                                "--vary-normal", "launch.speed=70,1.5", "--shard", "1/3", "--samples-out", other});
  ASSERT_EQ(r.rc, 0) << r.err;
  const RunResult m = run_traj({"montecarlo", "--merge", sh(0), other, sh(2)});
  EXPECT_EQ(m.rc, 2);
  EXPECT_TRUE(m.out.empty());
  EXPECT_EQ(lines(m.err).size(), 1u) << m.err;
  EXPECT_NE(m.err.find(other + ":1: not a shard of the same run as " + sh(0) + ":1: scenario digest "),
            std::string::npos)
      << m.err;
}

TEST_F(ShardsTest, MissingShardIsRefused) {
  expect_refused({sh(0), sh(2)},
                 "traj: --merge: shard 1/3 (samples 100 to 199 of 300) is missing: none of the files holds it");
  expect_refused({sh(0), sh(1)},
                 "traj: --merge: shard 2/3 (samples 200 to 299 of 300) is missing: none of the files holds it");
}

TEST_F(ShardsTest, RepeatedShardIsRefused) {
  const std::string copy = t_.file("copy1.jsonl");
  std::filesystem::copy_file(sh(1), copy);
  expect_refused({sh(0), sh(1), copy, sh(2)},
                 "traj: --merge: " + copy + ":1: shard 1/3 is given twice (also in " + sh(1) + ")");
}

TEST_F(ShardsTest, ConcatenatedShardsMergeAsTheFiles) {
  const std::string cat = t_.file("cat.jsonl");
  {
    std::ofstream out(cat);
    for (int k = 0; k < 3; ++k) out << std::ifstream(sh(k)).rdbuf();
  }
  const RunResult whole = run_traj({"montecarlo", "--merge", cat});
  const RunResult parts = run_traj({"montecarlo", "--merge", sh(0), sh(1), sh(2)});
  ASSERT_EQ(whole.rc, 0) << whole.err;
  EXPECT_EQ(whole.out.substr(whole.out.find("\"units\"")), parts.out.substr(parts.out.find("\"units\"")));
}

}  // namespace
}  // namespace traj::test
