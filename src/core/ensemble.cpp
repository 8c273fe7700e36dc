// Ensembles in SIMD lanes: kLanes trajectories advance together, one
// stepper attempt for all of them (integrators/dop853.hpp on LaneState, the
// right-hand side LaneSystem: force_model.hpp), and each lane runs its own DriveLoop and FlightObserver
// around the attempt, exactly as drive() does for one trajectory: its own
// step size, acceptance, events on its own dense output. A lane whose run
// ends takes the next problem at once, so no lane waits for the slowest.
#include "traj/ensemble.hpp"

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "driver.hpp"
#include "force_model.hpp"
#include "integrators/dop853.hpp"
#include "solve_detail.hpp"
#include "observer.hpp"
#include "traj/solve.hpp"

namespace traj {

namespace {

using LaneStepper = Dop853T<LaneState>;

// The one function built for several instruction sets, chosen when the
// program loads (GCC's target_clones): the stepper's stages and the forces,
// all inlined into it, in AVX-512, AVX2 or the baseline's SSE2. A sanitizer
// build has the baseline only: a third of the compile time, and its tests
// then hold the baseline lanes to solve() as the Release tests hold the
// machine's own.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define TRAJ_LANE_CLONES 1
#define TRAJ_LANE_TARGETS __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define TRAJ_LANE_TARGETS
#endif

// The general right-hand side, every model's lane code inlined once per
// clone. Out of line (noinline), so that the general stepper below calls it
// at its 12 stages rather than inlining it 12 times per clone: that copy was
// ~90% of this file's compile time, and the call costs nothing measurable
// beside an evaluation of the general models over eight lanes.
TRAJ_LANE_TARGETS [[gnu::flatten, gnu::noinline]] LaneState rhs_general(const LaneSystem& sys, const Lanes& t,
                                                                      const LaneState& x, const Lanes& lim) {
  return sys.up_to(t, x, lim);
}

TRAJ_LANE_TARGETS [[gnu::flatten, gnu::noinline]] void attempt_general(LaneStepper& st, const LaneSystem& sys,
                                                                         const Lanes& t, const LaneState& x,
                                                                         const LaneState& k1, const Lanes& h,
                                                                         const Lanes& lim, LaneState& x1,
                                                                         LaneState& k13, const LaneControl& c,
                                                                         Lanes& en) {
  en = st.attempt([&](Lanes tt, const LaneState& xx) { return rhs_general(sys, tt, xx, lim); }, t, x, k1, h, x1,
                  k13, c);
}

// lim: each lane's step limit when its step ends on a breakpoint (the
// left limit there, as drive()'s left_at), +inf otherwise. Flattened, so the
// fast path's stepper is compiled inside each clone: left out of line, one
// baseline copy of it was called from the AVX-512 clone with its Lanes
// arguments in another ABI (-Wpsabi), and crashed.
TRAJ_LANE_TARGETS [[gnu::flatten, gnu::noinline]] void attempt_lanes(LaneStepper& st, const LaneSystem& sys,
                                                                       const Lanes& t, const LaneState& x,
                                                                       const LaneState& k1, const Lanes& h,
                                                                       const Lanes& lim, LaneState& x1,
                                                                       LaneState& k13, const LaneControl& c,
                                                                       Lanes& en) {
  // The path is decided once per step: each stepper instance then inlines
  // one right-hand side (measured: the general pass inlined beside the fast
  // one made a golf ball's plain-drag step ~3x slower).
  if (sys.fast_path() != FastPath::none) {
    en = st.attempt([&](Lanes, const LaneState& xx) { return sys.fast(xx); }, t, x, k1, h, x1, k13, c);
  } else {
    attempt_general(st, sys, t, x, k1, h, lim, x1, k13, c, en);
  }
}

const SampleSink kNoSamples;
const DownrangeSink kNoRows;

// One lane's trajectory: the one-trajectory pieces drive() uses.
struct Lane {
  std::size_t index = 0;
  const Problem* p = nullptr;
  System* sys = nullptr;  // solve_many's, alive for the whole run
  std::optional<FlightObserver> tracker;
  std::optional<DriveLoop<Dop853, FlightObserver>> loop;
  Dop853 one;  // this lane's stages, for the dense output of its step
  bool active = false;
};

class Lanes8 {
 public:
  Lanes8(std::span<const Problem> problems, std::span<Summary> out, const std::vector<std::size_t>& queue,
         std::vector<System>& systems)
      : problems_(problems), out_(out), queue_(queue), systems_(systems), sys_(kLanesOf, systems.front()) {}

  void run() {
    for (int l = 0; l < kLanes; ++l) start(l);
    for (;;) {
      bool any = false;
      for (const Lane& ln : lanes_) any = any || ln.active;
      if (!any) return;
      Lanes en;
      attempt_lanes(stepper_, sys_, t_, x_, k1_, h_, lim_, x1_, k13_, ctl_, en);
      for (int l = 0; l < kLanes; ++l) {
        Lane& ln = lanes_[l];
        if (!ln.active) continue;
        DriveLoop<Dop853, FlightObserver>& loop = *ln.loop;
        const StateVec x1 = x1_.lane(l), k_end = k13_.lane(l);
        const double t = loop.t(), hs = loop.hs();
        loop.after(en[l], x1, k_end, [&](DenseSegment& seg) {
          stepper_.copy_lane(l, ln.one);
          ln.one.dense(*ln.sys, t, hs, loop.x(), x1, seg);
        });
        if (loop.prepare()) {
          load(l);
        } else {
          finish(ln);
          start(l);
        }
      }
    }
  }

 private:
  // Lane l takes the next problem that needs a step (finishing those that end at launch).
  void start(int l) {
    Lane& ln = lanes_[l];
    ln.active = false;
    while (next_ < queue_.size()) {
      const std::size_t k = next_++;
      ln.index = queue_[k];
      ln.p = &problems_[ln.index];
      const Problem& p = *ln.p;
      ln.loop.reset();
      ln.tracker.reset();
      ln.sys = &systems_[k];
      const StateVec x0 = make_state(p.launch.position, p.launch.velocity, p.body.mass);
      ln.tracker.emplace(p, *ln.sys, 0.0, kNoSamples, x0, DownrangeGrid{}, kNoRows);
      ln.loop.emplace(p, *ln.sys, *ln.tracker);
      if (ln.loop->prepare()) {
        sys_.set_lane(l, *ln.sys);
        ctl_.rtol.set(l, ln.loop->control().rtol);
        ctl_.atol.set(l, ln.loop->control().atol);
        load(l);
        ln.active = true;
        return;
      }
      finish(ln);
    }
  }

  // The lane's next step into the lanes.
  void load(int l) {
    const DriveLoop<Dop853, FlightObserver>& loop = *lanes_[l].loop;
    t_.set(l, loop.t());
    h_.set(l, loop.hs());
    lim_.set(l, loop.on_breakpoint() ? loop.limit() : std::numeric_limits<double>::infinity());
    x_.set_lane(l, loop.x());
    k1_.set_lane(l, loop.k1());
  }

  void finish(Lane& ln) {
    const DriveCounts n = ln.loop->finish();
    Summary& s = out_[ln.index];
    s = std::move(ln.tracker->summary());
    complete_numeric(*ln.p, n, s);
    complete_solve(*ln.p, s);
  }

  std::span<const Problem> problems_;
  std::span<Summary> out_;
  const std::vector<std::size_t>& queue_;
  std::size_t next_ = 0;
  std::vector<System>& systems_;  // systems_[k]: queue_[k]'s
  LaneSystem sys_;
  LaneStepper stepper_;
  LaneControl ctl_;
  Lanes t_ = 0.0, h_ = 0.0, lim_ = 0.0;
  LaneState x_{}, k1_{}, x1_{}, k13_{};
  std::array<Lane, kLanes> lanes_;
};

}  // namespace

bool lanes_accept(const Problem& p) {
  // Every force model runs in lanes (its Lane type); the closed form and the other methods do not.
  return !closed_form_applies(p) && p.solver.method == Method::dop853;
}

void solve_many(std::span<const Problem> problems, std::span<Summary> summaries) {
  const SolveOptions one;
  std::vector<std::size_t> queue;
  // The systems of the lanes' problems, built once; their lanes point into them (never moved: reserved).
  std::vector<System> systems;
  systems.reserve(problems.size());
  std::optional<LaneSystem> kind;  // the first lane problem's kind: the others must match it
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& p = problems[i];
    if (lanes_accept(p)) {
      systems.emplace_back(p);
      if (!kind) kind.emplace(kLanesOf, systems.front());
      if (kind->same_kind(systems.back())) {
        queue.push_back(i);
        continue;
      }
      systems.pop_back();
    }
    summaries[i] = solve(p, one, nullptr);
  }
  if (!queue.empty()) Lanes8(problems, summaries, queue, systems).run();
}

std::string_view ensemble_isa() {
#ifdef TRAJ_LANE_CLONES
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return "avx512";
  if (__builtin_cpu_supports("avx2")) return "avx2";
#endif
  return "baseline";
}

}  // namespace traj
