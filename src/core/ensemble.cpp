// Ensembles in SIMD lanes: kLanes trajectories advance together, one
// stepper attempt for all of them (integrators/dop853.hpp on LaneState,
// forces/lane_forces.hpp), and each lane runs its own DriveLoop and Tracker
// around the attempt, exactly as drive() does for one trajectory: its own
// step size, acceptance, events on its own dense output. A lane whose run
// ends takes the next problem at once, so no lane waits for the slowest.
#include "traj/ensemble.hpp"

#include <array>
#include <optional>
#include <vector>

#include "driver.hpp"
#include "forces/lane_forces.hpp"
#include "integrators/dop853.hpp"
#include "solve_detail.hpp"
#include "tracker.hpp"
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

TRAJ_LANE_TARGETS [[gnu::flatten, gnu::noinline]] void attempt_lanes(LaneStepper& st, const LaneForces& f,
                                                                       const Lanes& t, const LaneState& x,
                                                                       const LaneState& k1, const Lanes& h,
                                                                       LaneState& x1, LaneState& k13,
                                                                       const LaneControl& c, Lanes& en) {
  en = st.attempt(f, t, x, k1, h, x1, k13, c);
}

const SampleSink kNoSamples;
const DownrangeSink kNoRows;

// One lane's trajectory: the one-trajectory pieces drive() uses.
struct Lane {
  std::size_t index = 0;
  const Problem* p = nullptr;
  std::optional<System> sys;
  std::optional<Tracker> tracker;
  std::optional<DriveLoop<Dop853, Tracker>> loop;
  Dop853 one;  // this lane's stages, for the dense output of its step
  bool active = false;
};

class Lanes8 {
 public:
  Lanes8(std::span<const Problem> problems, std::span<Summary> out, const std::vector<std::size_t>& queue,
         const LaneForces& forces)
      : problems_(problems), out_(out), queue_(queue), forces_(forces) {}

  void run() {
    for (int l = 0; l < kLanes; ++l) start(l);
    for (;;) {
      bool any = false;
      for (const Lane& ln : lanes_) any = any || ln.active;
      if (!any) return;
      Lanes en;
      attempt_lanes(stepper_, forces_, t_, x_, k1_, h_, x1_, k13_, ctl_, en);
      for (int l = 0; l < kLanes; ++l) {
        Lane& ln = lanes_[l];
        if (!ln.active) continue;
        DriveLoop<Dop853, Tracker>& loop = *ln.loop;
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
      ln.index = queue_[next_++];
      ln.p = &problems_[ln.index];
      const Problem& p = *ln.p;
      ln.loop.reset();
      ln.tracker.reset();
      ln.sys.emplace(p);
      const StateVec x0 = make_state(p.launch.position, p.launch.velocity, p.body.mass);
      ln.tracker.emplace(p, *ln.sys, 0.0, kNoSamples, x0, DownrangeGrid{}, kNoRows);
      ln.loop.emplace(p, *ln.sys, *ln.tracker);
      if (ln.loop->prepare()) {
        forces_.set_lane(l, p);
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
    const DriveLoop<Dop853, Tracker>& loop = *lanes_[l].loop;
    t_.set(l, loop.t());
    h_.set(l, loop.hs());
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
  LaneForces forces_;
  LaneStepper stepper_;
  LaneControl ctl_;
  Lanes t_ = 0.0, h_ = 0.0;
  LaneState x_{}, k1_{}, x1_{}, k13_{};
  std::array<Lane, kLanes> lanes_;
};

}  // namespace

void solve_many(std::span<const Problem> problems, std::span<Summary> summaries) {
  const SolveOptions one;
  std::vector<std::size_t> queue;
  std::optional<LaneForces> forces;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& p = problems[i];
    if (LaneForces::accepts(p) && (!forces || forces->same_models(p))) {
      if (!forces) forces.emplace(p);
      queue.push_back(i);
    } else {
      summaries[i] = solve(p, one, nullptr);
    }
  }
  if (!queue.empty()) Lanes8(problems, summaries, queue, *forces).run();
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
