#pragma once
// Ctrl-C (SIGINT), SIGTERM and SIGHUP while output is being written
// (docs/development.md "Output files"):
// - into -o FILE: the temporary file is removed before the process dies, so
//   an interrupted run leaves the previous file or the complete new one,
//   never a half-written file or a stray "FILE.tmpPID";
// - to stdout: the signal waits for the end of the current line-aligned
//   chunk, so a reader sees complete lines only.
// The process then dies of the same signal, as the shell expects.
#include <string>

#include <signal.h>

namespace traj::cli {

// Installs the handlers (once, from main).
void install_signal_cleanup();

// While alive, the handlers unlink `path` if a signal arrives. Several can be
// alive at once (montecarlo's --samples-out and -o); throws std::length_error
// past a small fixed number, or for a path longer than PATH_MAX.
class TempFileGuard {
 public:
  explicit TempFileGuard(const std::string& path);
  ~TempFileGuard();
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;

 private:
  int slot_;
};

// While alive, SIGINT, SIGTERM and SIGHUP are blocked (held by the kernel):
// creating a temporary and registering its TempFileGuard happen as one step.
class BlockSignals {
 public:
  BlockSignals();
  ~BlockSignals();
  BlockSignals(const BlockSignals&) = delete;
  BlockSignals& operator=(const BlockSignals&) = delete;

 private:
  sigset_t old_;
};

// While alive, a signal is held until check() (or the destructor) delivers it.
class DeferSignals {
 public:
  DeferSignals();
  ~DeferSignals();
  DeferSignals(const DeferSignals&) = delete;
  DeferSignals& operator=(const DeferSignals&) = delete;
  void check() const;  // dies of a held signal, if any
};

}  // namespace traj::cli
