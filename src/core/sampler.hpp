#pragma once
// The output rows of a run: samples on the output grid (k * interval,
// SampleGrid) and a row at each listed event, each with the diagnostics of
// its state. Private to the core (the flight observer runs it).
#include <string>
#include <string_view>

#include "rhs.hpp"
#include "integrators/dense.hpp"
#include "sample_grid.hpp"
#include "traj/solve.hpp"
#include "traj/vec.hpp"

namespace traj {

class Sampler {
 public:
  Sampler(const Rhs& f, double interval, const SampleSink& sink)
      : f_(f), interval_(interval), grid_(interval), sink_(sink) {}

  // A row at (t, x), named after its event (empty: a grid sample or the run's end).
  void emit(double t, const StateVec& x, std::string_view event = {}) {
    ++samples_;
    last_ = t;
    if (sink_) sink_(Sample{t, x, f_.diagnostics(t, x), std::string(event)});
  }

  // The grid samples up to t_end (excluded when strict_end: an event row
  // follows), on the step's dense output; at jump_t, the state after the jump.
  template <class Dense>
  void grid(Dense& dense, double t_end, bool strict_end, double jump_t, const StateVec& jump_x) {
    if (!sink_ || interval_ <= 0.0) return;
    for (;;) {
      const double t = grid_.time(next_);
      if (t > t_end || (strict_end && t >= t_end)) break;
      emit(t, t == jump_t ? jump_x : dense().at(t));
      ++next_;
    }
  }

  long samples() const { return samples_; }
  double last_time() const { return last_; }  // s, of the last row

 private:
  const Rhs& f_;
  double interval_;
  SampleGrid grid_;
  const SampleSink& sink_;
  long next_ = 1;
  long samples_ = 0;
  double last_ = 0.0;
};

}  // namespace traj
