// Progress on a terminal (issue 24, item 7): the first time left read
// "249235 s left" of a run that took a minute, an estimate from the start-up
// and the first blocks. It is shown only once 3 % of the work is done.
// traj runs with stderr on a pseudo-terminal (progress is drawn only there);
// the test reads its frames until one is past 3 %, then stops it.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <string>
#include <vector>

#include "run_traj.hpp"

namespace traj::test {
namespace {

constexpr double kEtaAfterPercent = 3.0;  // %: Progress::kEtaAfterPercent
constexpr int kGiveUpS = 120;             // s: a run that draws no frame past 3 % by then fails the test

struct Frame {
  double percent = 0.0;
  bool eta = false;
  std::string text;
};

// The frames a sweep of 3 000 000 points draws on a terminal, up to the first past 3 %.
std::vector<Frame> frames() {
  int master = -1, slave = -1;
  if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_RDWR);
    dup2(null, 0);
    dup2(null, 1);
    dup2(slave, 2);
    close(master);
    execl(TRAJ_EXE, "traj", "sweep", "--set", "launch.speed=50", "--set", "drag.cd=0.3", "--set", "body.mass=0.1",
          "--set", "body.diameter=0.05", "--vary", "launch.angle=1:60:1", "--vary", "launch.speed=1:50000:1", "-j1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(slave);
  std::vector<Frame> out;
  std::string buf;
  const std::regex frame(R"(\r(\d+)/(\d+) \((\d+)%\)  (\d+)/s(  (\d+) s left)?)");
  const auto start = std::chrono::steady_clock::now();
  bool past = false;
  while (!past && std::chrono::steady_clock::now() - start < std::chrono::seconds(kGiveUpS)) {
    pollfd p{master, POLLIN, 0};
    if (poll(&p, 1, 1000) <= 0) continue;
    char chunk[4096];
    const ssize_t n = read(master, chunk, sizeof chunk);
    if (n <= 0) break;
    buf.append(chunk, static_cast<std::size_t>(n));
    for (std::smatch m; std::regex_search(buf, m, frame);) {
      Frame f;
      f.percent = 100.0 * std::stod(m[1].str()) / std::stod(m[2].str());
      f.eta = m[5].matched;
      f.text = m[0].str().substr(1);
      out.push_back(f);
      past = past || f.percent >= kEtaAfterPercent + 1.0;
      buf = m.suffix().str();
    }
  }
  kill(pid, SIGTERM);
  waitpid(pid, nullptr, 0);
  close(master);
  return out;
}

TEST(ProgressTest, NoTimeLeftBeforeAFewPercent) {
  const std::vector<Frame> fs = frames();
  ASSERT_FALSE(fs.empty()) << "no progress frame on the terminal";
  bool later_eta = false;
  for (const Frame& f : fs) {
    if (f.percent < kEtaAfterPercent) {
      EXPECT_FALSE(f.eta) << f.text;
    }
    later_eta = later_eta || (f.eta && f.percent >= kEtaAfterPercent);
  }
  EXPECT_TRUE(fs.back().percent < kEtaAfterPercent + 1.0 || later_eta) << fs.back().text;
  EXPECT_LT(fs.front().percent, kEtaAfterPercent) << "the first frame came too late to test anything: "
                                                   << fs.front().text;
}

}  // namespace
}  // namespace traj::test
