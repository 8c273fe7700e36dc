#include "signals.hpp"

#include <csignal>
#include <cstring>
#include <stdexcept>

#include <pthread.h>

#include <signal.h>
#include <unistd.h>

namespace traj::cli {

namespace {

// Shared with the handler: fixed buffers and flags, all async-signal-safe to use.
// A slot's path is written before its flag is set, and the flag cleared before reuse.
constexpr int kSlots = 4;
char g_temp_path[kSlots][4096];
volatile std::sig_atomic_t g_temp_active[kSlots] = {};
volatile std::sig_atomic_t g_defer = 0;
volatile std::sig_atomic_t g_pending = 0;

[[noreturn]] void die_of(int sig) {
  std::signal(sig, SIG_DFL);  // die of the same signal, so the shell sees it
  sigset_t set;               // inside the handler the signal is blocked: unblock it to be delivered now
  sigemptyset(&set);
  sigaddset(&set, sig);
  sigprocmask(SIG_UNBLOCK, &set, nullptr);
  std::raise(sig);
  _exit(128 + sig);  // not reached: the default action ends the process
}

extern "C" void on_signal(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (g_temp_active[i]) ::unlink(g_temp_path[i]);
  if (g_defer) {
    g_pending = sig;  // the writer delivers it at the next line boundary
    return;
  }
  die_of(sig);
}

}  // namespace

void install_signal_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESTART;  // a held signal must not cut a write short
    sigemptyset(&sa.sa_mask);
    sigaction(sig, &sa, nullptr);
  }
}

TempFileGuard::TempFileGuard(const std::string& path) : slot_(-1) {
  if (path.size() >= sizeof g_temp_path[0]) throw std::length_error("temporary file name longer than PATH_MAX");
  for (int i = 0; i < kSlots; ++i) {
    if (!g_temp_active[i]) {
      slot_ = i;
      break;
    }
  }
  if (slot_ < 0) throw std::length_error("too many temporary files at once");
  std::memcpy(g_temp_path[slot_], path.c_str(), path.size() + 1);
  g_temp_active[slot_] = 1;
}

TempFileGuard::~TempFileGuard() { g_temp_active[slot_] = 0; }

BlockSignals::BlockSignals() {
  sigset_t set;
  sigemptyset(&set);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, sig);
  pthread_sigmask(SIG_BLOCK, &set, &old_);
}

BlockSignals::~BlockSignals() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }  // a held signal is delivered now

DeferSignals::DeferSignals() { g_defer = 1; }

DeferSignals::~DeferSignals() {
  g_defer = 0;
  if (g_pending) die_of(g_pending);
}

void DeferSignals::check() const {
  if (g_pending) die_of(g_pending);
}

}  // namespace traj::cli
