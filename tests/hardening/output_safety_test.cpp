// Output safety: a failing run leaves no file behind; write errors are exit 3
// with one line; an interrupted run (SIGINT) leaves no temporary file and
// either no output or the complete one. The second half runs every writer
// (run, summary, sweep, aim, plot, montecarlo --samples-out and -o, table) against
// every kind of destination: FIFO, full device, symlinks, SIGINT, a bad directory.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include "run_traj.hpp"

extern char** environ;

namespace traj::test {
namespace {

namespace fs = std::filesystem;

// A fresh empty directory, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/traj_safety_XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
  std::vector<std::string> entries() const {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(path)) v.push_back(e.path().filename().string());
    return v;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// rc, stderr of a shell command line (for redirections run_traj cannot express).
RunResult shell(const std::string& cmd) {
  TempDir d;
  const std::string err = (d.path / "err").string();
  const int status = std::system((cmd + " 2>" + err).c_str());
  RunResult r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err);
  return r;
}

TEST(OutputSafetyTest, FailingRunCreatesNoFile) {
  TempDir d;
  const std::string out = (d.path / "shot.csv").string();
  const RunResult r = run_traj({"run", "-o", out, "--set", "launch.speed=10", "--set", "drag.cd=0.5"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("body: required when drag or spin is on"), std::string::npos) << r.err;
  EXPECT_TRUE(d.entries().empty()) << "left behind: " << d.entries().front();
}

TEST(OutputSafetyTest, FailingRunKeepsThePreviousFile) {
  TempDir d;
  const fs::path out = d.path / "shot.json";
  ASSERT_EQ(run_traj({"summary", "-o", out.string(), "--set", "launch.speed=10", "--set", "launch.angle=45"}).rc, 0);
  const std::string before = slurp(out);
  ASSERT_FALSE(before.empty());
  const RunResult r = run_traj({"summary", "-o", out.string(), "--set", "launch.speed=10", "--set", "gravity=0"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(slurp(out), before);
  EXPECT_EQ(d.entries().size(), 1u);
}

TEST(OutputSafetyTest, FullDeviceIsExit3) {
  const RunResult r = run_traj({"run", "-o", "/dev/full", "--set", "launch.speed=10", "--set", "launch.angle=45"});
  EXPECT_EQ(r.rc, 3);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("/dev/full: write error: No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u);
  EXPECT_TRUE(fs::is_character_file("/dev/full"));  // written in place, never replaced by a rename
}

TEST(OutputSafetyTest, StdoutOnFullDeviceIsExit3) {
  for (const char* cmd : {"summary", "run"}) {
    const RunResult r = shell(std::string("'") + TRAJ_EXE + "' " + cmd + " --set launch.speed=10 --set launch.angle=45 >/dev/full");
    EXPECT_EQ(r.rc, 3) << cmd;
    EXPECT_NE(r.err.find("stdout: write error: No space left on device"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  }
}

TEST(OutputSafetyTest, DirectoryAsOutputIsExit3AndLeavesNoTemporary) {
  TempDir d;
  const RunResult r = run_traj({"summary", "-o", d.path.string(), "--set", "launch.speed=10", "--set", "launch.angle=45"});
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find("Is a directory"), std::string::npos) << r.err;
  for (const auto& e : fs::directory_iterator(d.path.parent_path())) {
    EXPECT_NE(e.path().filename().string().rfind(d.path.filename().string() + ".tmp", 0), 0u) << e.path();
  }
}

// Starts traj with stdin and stdout closed off; returns its pid.
pid_t spawn_traj(const std::vector<std::string>& args) {
  std::vector<std::string> argv_s{TRAJ_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, TRAJ_EXE, &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// Ctrl-C at ten moments of a large run into -o: afterwards there is never a
// temporary file, and the output is either absent or complete.
TEST(OutputSafetyTest, InterruptLeavesNoTemporaryAndNoPartialFile) {
  TempDir d;
  const std::string out = (d.path / "big.csv").string();
  // ~100000 rows (about 10 MB): long enough to interrupt while computing and while writing.
  const std::vector<std::string> args{"run", "--interval", "7.2e-5", "--set", "launch.speed=50", "--set",
                                      "launch.angle=45", "-o", out};
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_traj(args).rc, 0);
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string complete = slurp(out);
  ASSERT_GT(complete.size(), 5'000'000u);
  fs::remove(out);

  int interrupted = 0, finished = 0;
  constexpr int kTries = 10;
  for (int i = 0; i < kTries; ++i) {
    const pid_t pid = spawn_traj(args);
    ASSERT_GT(pid, 0);
    // From early in the computation to just past the usual end, where the write happens.
    const double at = full * (0.2 + 1.0 * i / kTries);
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, SIGINT);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), SIGINT);
      ++interrupted;
    } else {
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
      ++finished;
    }
    for (const std::string& e : d.entries()) {
      EXPECT_EQ(e, "big.csv") << "left behind after SIGINT at " << at << " s";
    }
    if (fs::exists(out)) {
      EXPECT_EQ(fs::file_size(out), complete.size()) << "partial output after SIGINT at " << at << " s";
      fs::remove(out);
    }
  }
  EXPECT_GT(interrupted, 0);  // the test did interrupt runs (not only finished ones)
  std::cout << "SIGINT: " << interrupted << " runs interrupted, " << finished << " finished\n";
}

// Ctrl-C while traj writes to a pipe: the reader gets complete lines only, a
// prefix of the full output, and traj dies of SIGINT.
TEST(OutputSafetyTest, InterruptOnStdoutLeavesCompleteLines) {
  const std::vector<std::string> args{"run", "--interval", "7.2e-5", "--set", "launch.speed=50", "--set",
                                      "launch.angle=45"};
  const RunResult full = run_traj(args);
  ASSERT_EQ(full.rc, 0) << full.err;
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  std::vector<std::string> argv_s{TRAJ_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, TRAJ_EXE, &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  close(fds[1]);
  std::string got;
  char buf[4096];
  ssize_t n = read(fds[0], buf, sizeof buf);  // traj is writing now: the pipe holds only 64 KiB
  ASSERT_GT(n, 0);
  got.append(buf, static_cast<std::size_t>(n));
  kill(pid, SIGINT);
  while ((n = read(fds[0], buf, sizeof buf)) > 0) got.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "traj was not interrupted: " << status;
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  ASSERT_FALSE(got.empty());
  EXPECT_LT(got.size(), full.out.size());
  EXPECT_EQ(got.back(), '\n') << "the output ends inside a line";
  EXPECT_EQ(full.out.compare(0, got.size(), got), 0) << "not a prefix of the full output";
}

// ---------------------------------------------------------------------------
// Every writer against every kind of destination (issue 11: one output writer).

// traj with stdin from /dev/null and stdout, stderr into files (or /dev/null);
// arguments go to execve directly, so a long list is no problem.
pid_t spawn_with(const std::vector<std::string>& args, const std::string& out_path, const std::string& err_path,
                 int out_flags = O_WRONLY | O_CREAT | O_TRUNC) {
  std::vector<std::string> argv_s{TRAJ_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), out_flags, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, TRAJ_EXE, &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// The exit code, or -N when traj died of signal N.
int wait_rc(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1000;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Runs traj to the end; out and err hold what it printed.
RunResult spawn_run(const std::vector<std::string>& args) {
  const TempDir d;
  const std::string out = (d.path / "out").string(), err = (d.path / "err").string();
  RunResult r;
  r.rc = wait_rc(spawn_with(args, out, err));
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::vector<std::string> with(std::vector<std::string> args, const std::string& option, const std::string& path) {
  args.push_back(option);
  args.push_back(path);
  return args;
}

// One writer: a subcommand and the option that names its file.
struct WriterCase {
  std::string name;
  std::vector<std::string> args;       // a short output (a few KB)
  std::vector<std::string> long_args;  // a long one (MB, or a long computation), to interrupt
  std::string option;                  // "-o" or "--samples-out"
  bool long_output = true;             // long_args write MB (not only compute for long)
};

std::vector<WriterCase> writer_cases() {
  const std::string flat = source_path("scenarios/same_level_si.json");
  const std::string golf = source_path("scenarios/golf_slice.json");  // drag and spin: numeric
  const std::string rifle = source_path("scenarios/rifle_308_g1.json");  // standard drag, launch.zero
  std::vector<std::string> many{"summary"};
  for (int i = 0; i < 10000; ++i) many.push_back(flat);  // ~5 MB of JSON Lines
  const std::vector<std::string> mc{"montecarlo", flat, "--samples", "50", "--vary-normal", "launch.angle=40,2"};
  const std::vector<std::string> mc_long{"montecarlo", golf, "--samples", "10000", "--vary-normal", "launch.angle=12,1"};
  return {
      {"Run", {"run", flat}, {"run", "--interval", "7.2e-5", flat}, "-o"},
      {"Summary", {"summary", flat, golf}, many, "-o"},
      {"Sweep", {"sweep", flat, "--vary", "launch.angle=10:80:1"}, {"sweep", flat, "--vary", "launch.angle=10:80:0.002"},
       "-o"},
      {"Aim", {"aim", flat, "--target", "50"}, {"aim", golf, "--target", "150"}, "-o", false},
      {"Plot", {"plot", flat}, {"plot", flat, "--vary", "launch.angle=10:80:0.1"}, "-o"},
      {"MontecarloSamplesOut", mc, mc_long, "--samples-out"},
      {"MontecarloStatistics", mc, mc_long, "-o", false},
      {"Table", {"table", rifle, "--every", "100 yd", "--to", "1000 yd"},
       {"table", rifle, "--every", "0.5 cm", "--to", "300 m"}, "-o"},
  };
}

// Failure messages name the case, not its bytes.
void PrintTo(const WriterCase& c, std::ostream* os) { *os << c.name; }

class WriterTest : public ::testing::TestWithParam<WriterCase> {};

// The complete output of `args` written to a regular file.
std::string reference_output(const WriterCase& c, const std::vector<std::string>& args) {
  const TempDir d;
  const fs::path ref = d.path / "ref";
  const RunResult r = spawn_run(with(args, c.option, ref.string()));
  EXPECT_EQ(r.rc, 0) << r.err;
  return slurp(ref);
}

// A private copy of /dev/full (mknod needs root); empty when it cannot be made.
fs::path make_full_device(const fs::path& dir) {
  const fs::path p = dir / "full";
  if (::mknod(p.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) return {};
  return p;
}

std::set<std::string> entries_of(const TempDir& d) {
  const auto v = d.entries();
  return {v.begin(), v.end()};
}

// (a) A FIFO: a reader gets the whole output, and the FIFO stays a FIFO.
TEST_P(WriterTest, FifoGetsTheWholeOutputAndStaysAFifo) {
  const WriterCase& c = GetParam();
  const std::string expected = reference_output(c, c.args);
  ASSERT_FALSE(expected.empty());
  const TempDir d;
  const fs::path fifo = d.path / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // The test holds the FIFO open read-write for the whole run: the reader's
  // open returns at once, and the reader sees EOF only when the test lets go
  // after traj has exited, so nothing can block forever, even if traj never
  // opens the FIFO or renames a file over it.
  const int hold = ::open(fifo.c_str(), O_RDWR);
  ASSERT_GE(hold, 0);
  std::string got;
  std::thread reader([&] {
    const int fd = ::open(fifo.c_str(), O_RDONLY);
    if (fd < 0) return;
    char buf[65536];
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
    ::close(fd);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the reader is in place before traj starts
  const RunResult r = spawn_run(with(c.args, c.option, fifo.string()));
  ::close(hold);
  reader.join();
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(got.size(), expected.size());
  EXPECT_TRUE(got == expected) << "the reader got different bytes";
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo))) << "the FIFO was replaced";
  EXPECT_EQ(entries_of(d), std::set<std::string>{"pipe"});
}

// (b) A private /dev/full: exit 3, one line naming the file, nothing on stdout, the node kept.
TEST_P(WriterTest, FullDeviceIsExit3AndTheNodeStays) {
  const WriterCase& c = GetParam();
  const TempDir d;
  const fs::path full = make_full_device(d.path);
  if (full.empty()) GTEST_SKIP() << "mknod needs root";
  const RunResult r = spawn_run(with(c.args, c.option, full.string()));
  EXPECT_EQ(r.rc, 3) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find(full.string() + ": write error: No space left on device"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(full))) << "the device node was replaced";
  EXPECT_EQ(entries_of(d), std::set<std::string>{"full"});
}

// (c) Symlinks to devices are written through, never replaced: to the full
// device (exit 3) and to /dev/null (exit 0).
TEST_P(WriterTest, SymlinkToADeviceIsNotReplaced) {
  const WriterCase& c = GetParam();
  const TempDir d;
  const fs::path to_null = d.path / "to_null";
  fs::create_symlink("/dev/null", to_null);
  const RunResult ok = spawn_run(with(c.args, c.option, to_null.string()));
  EXPECT_EQ(ok.rc, 0) << ok.err;
  ASSERT_TRUE(fs::is_symlink(to_null)) << "the symlink to /dev/null was replaced";
  EXPECT_EQ(fs::read_symlink(to_null), "/dev/null");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));

  const fs::path full = make_full_device(d.path);
  if (full.empty()) GTEST_SKIP() << "mknod needs root";
  const fs::path to_full = d.path / "to_full";
  fs::create_symlink(full, to_full);
  const RunResult bad = spawn_run(with(c.args, c.option, to_full.string()));
  EXPECT_EQ(bad.rc, 3) << bad.err;
  EXPECT_NE(bad.err.find("No space left on device"), std::string::npos) << bad.err;
  EXPECT_EQ(lines(bad.err).size(), 1u) << bad.err;
  ASSERT_TRUE(fs::is_symlink(to_full)) << "the symlink to the full device was replaced";
  EXPECT_EQ(fs::read_symlink(to_full), full);
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(full)));
  EXPECT_EQ(entries_of(d), (std::set<std::string>{"full", "to_full", "to_null"}));
}

// (d) SIGINT at several moments of a long run into a regular file that holds
// an older output: afterwards no temporary is left, and the file holds either
// the old content or the complete new output, never a part of it.
TEST_P(WriterTest, InterruptLeavesTheOldOrTheCompleteFile) {
  const WriterCase& c = GetParam();
  const auto t0 = std::chrono::steady_clock::now();
  const std::string complete = reference_output(c, c.long_args);
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_FALSE(complete.empty());
  if (c.long_output) {
    EXPECT_GT(complete.size(), 500'000u) << "not a long output";
  }
  const std::string old = "the previous output\n";
  const TempDir d;
  const fs::path target = d.path / "target";
  int interrupted = 0, finished = 0;
  constexpr int kTries = 6;
  for (int i = 0; i < kTries; ++i) {
    { std::ofstream(target, std::ios::binary) << old; }
    const pid_t pid = spawn_with(with(c.long_args, c.option, target.string()), "/dev/null", "/dev/null");
    ASSERT_GT(pid, 0);
    const double at = full * (0.2 + 1.0 * i / kTries);  // from early in the run to about its end
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, SIGINT);
    const int rc = wait_rc(pid);
    if (rc == -SIGINT) {
      ++interrupted;
    } else {
      EXPECT_EQ(rc, 0) << "neither interrupted nor finished, SIGINT at " << at << " s";
      ++finished;
    }
    EXPECT_EQ(entries_of(d), std::set<std::string>{"target"}) << "left behind after SIGINT at " << at << " s";
    const std::string now = slurp(target);
    EXPECT_TRUE(now == old || now == complete)
        << "partial output after SIGINT at " << at << " s: " << now.size() << " of " << complete.size() << " bytes";
  }
  EXPECT_EQ(interrupted + finished, kTries);
  if (c.long_output) {
    EXPECT_GT(interrupted, 0) << "no run was interrupted";
  }
  std::cout << c.name << ": " << interrupted << " runs interrupted, " << finished << " finished (full run " << full
            << " s)\n";
}

// (e) A path under a regular file cannot be created, even by root: exit 3,
// one line on stderr, nothing on stdout, the file untouched.
TEST_P(WriterTest, UnwritableDirectoryIsExit3) {
  const WriterCase& c = GetParam();
  const TempDir d;
  const fs::path file = d.path / "file.txt";
  { std::ofstream(file) << "keep\n"; }
  const fs::path out = file / "out";
  const RunResult r = spawn_run(with(c.args, c.option, out.string()));
  EXPECT_EQ(r.rc, 3) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find(out.string() + ": cannot write: Not a directory"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
  EXPECT_EQ(slurp(file), "keep\n");
  EXPECT_EQ(entries_of(d), std::set<std::string>{"file.txt"});
}

INSTANTIATE_TEST_SUITE_P(EveryWriter, WriterTest, ::testing::ValuesIn(writer_cases()),
                         [](const ::testing::TestParamInfo<WriterCase>& i) { return i.param.name; });

// A symlink to our own stdout (as /dev/stdout is) is written as stdout: into
// the file stdout is redirected to, appended when stdout appends, and the
// symlink stays. (A private link: the test must not risk /dev/stdout itself.)
TEST(OutputSafetyTest, SymlinkToStdoutWritesToStdout) {
  const std::vector<std::string> args{"run", source_path("scenarios/same_level_si.json")};
  const RunResult expected = spawn_run(args);
  ASSERT_EQ(expected.rc, 0) << expected.err;
  const TempDir d;
  const fs::path link = d.path / "stdout", out = d.path / "captured";
  fs::create_symlink("/proc/self/fd/1", link);
  { std::ofstream(out) << "first line\n"; }
  const int rc = wait_rc(spawn_with(with(args, "-o", link.string()), out.string(), "/dev/null",
                                    O_WRONLY | O_CREAT | O_APPEND));
  EXPECT_EQ(rc, 0);
  EXPECT_TRUE(slurp(out) == "first line\n" + expected.out) << "stdout did not get the output, appended";
  EXPECT_TRUE(fs::is_symlink(link)) << "the symlink was replaced";
  EXPECT_EQ(entries_of(d), (std::set<std::string>{"captured", "stdout"}));
}

// A symlink to a regular file: the file it points to gets the new output
// (through a temporary beside it), and the symlink stays a symlink.
TEST(OutputSafetyTest, SymlinkToRegularFileReplacesTheTargetOnly) {
  const std::vector<std::string> args{"summary", source_path("scenarios/same_level_si.json")};
  const RunResult expected = spawn_run(args);
  ASSERT_EQ(expected.rc, 0) << expected.err;
  const TempDir d;
  fs::create_directory(d.path / "data");
  const fs::path target = d.path / "data" / "out.json", link = d.path / "link";
  { std::ofstream(target) << "old\n"; }
  fs::create_symlink("data/out.json", link);
  const RunResult r = spawn_run(with(args, "-o", link.string()));
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(fs::read_symlink(link), "data/out.json");
  EXPECT_EQ(slurp(target), expected.out);
  EXPECT_EQ(entries_of(d), (std::set<std::string>{"data", "link"}));
  EXPECT_EQ(fs::directory_iterator(d.path / "data")->path().filename(), "out.json");
  // A dangling symlink creates its target.
  fs::remove(target);
  const RunResult again = spawn_run(with(args, "-o", link.string()));
  EXPECT_EQ(again.rc, 0) << again.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(target), expected.out);
}

// montecarlo opens -o before it draws: an unwritable -o (exit 3) leaves no samples file either.
TEST(OutputSafetyTest, MontecarloUnwritableOutputWritesNoSamples) {
  const TempDir d;
  const fs::path file = d.path / "file.txt";
  { std::ofstream(file) << "keep\n"; }
  const RunResult r = spawn_run({"montecarlo", source_path("scenarios/same_level_si.json"), "--samples", "50",
                                 "--vary-normal", "launch.angle=40,2", "--samples-out", (d.path / "samples.jsonl").string(),
                                 "-o", (file / "stats.json").string()});
  EXPECT_EQ(r.rc, 3) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("stats.json: cannot write: Not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(entries_of(d), std::set<std::string>{"file.txt"});
}

// Replacing a regular file keeps its permissions (the temporary gets them before the rename).
TEST(OutputSafetyTest, ReplacedFileKeepsItsPermissions) {
  const TempDir d;
  const fs::path out = d.path / "private.csv";
  { std::ofstream(out) << "old\n"; }
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_write);
  const RunResult r = spawn_run({"run", source_path("scenarios/same_level_si.json"), "-o", out.string()});
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(fs::status(out).permissions(), fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_NE(slurp(out), "old\n");
}

}  // namespace
}  // namespace traj::test
