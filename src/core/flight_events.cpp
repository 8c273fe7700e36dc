#include "flight_events.hpp"

#include <cmath>
#include <limits>

#include "sample_grid.hpp"
#include "traj/range_table.hpp"

namespace traj {

namespace {

constexpr int kAltitude = 1;          // state component of y (the level's component)
constexpr int kVerticalVelocity = 4;  // state component of vy (the level's component)

}  // namespace

std::vector<EventDef> flight_events(const Problem& p, const Rhs& f) {
  std::vector<EventDef> out;
  EventDef apex;
  apex.name = "apogee";
  apex.g = StateLevel{kVerticalVelocity, 0.0};
  apex.direction = Crossing::falling;
  apex.once = false;  // every apex of a loop, listed once
  apex.splits = true;
  apex.record = [](Summary& s, const Occurrence& o) {
    if (!s.apex || position(o.x).y() > position(s.apex->x).y()) s.apex = EventPoint{o.t, o.x};  // the highest of several
  };
  out.push_back(std::move(apex));
  if (p.target.distance) {
    // The shooter's vertical target plane, across the azimuth at the line of sight's point
    // `distance` from the sight; the hit is measured against the line of sight.
    EventDef plate;
    plate.name = "target";
    plate.g = DistanceAlong{p.launch.position, p.launch.downrange(), target_plane_downrange(p)};
    plate.direction = Crossing::rising;
    plate.terminal = Status::target;
    plate.listed = false;  // listed by the run's end, with its status
    plate.snap = true;
    plate.record = [&p, &f](Summary& s, const Occurrence& o) {
      s.target = sight_point(p, sightline(p), o.t, o.x, f.mach(o.x));
    };
    out.push_back(std::move(plate));
  }
  if (!p.target.ground) return out;
  EventDef target;
  target.name = "impact";
  target.g = StateLevel{kAltitude, p.target.height};
  target.direction = Crossing::falling;
  target.terminal = Status::impact;
  target.listed = false;  // listed by the run's end, with its status
  target.snap = true;
  out.push_back(target);
  if (p.target.height > 0.0) {
    EventDef ground = target;
    ground.name = "ground";
    ground.g = StateLevel{kAltitude, 0.0};
    ground.terminal = Status::ground;
    out.push_back(std::move(ground));
  }
  return out;
}

std::vector<EventDef> downrange_events(const Problem& p, const Rhs& f, const StateVec& x0,
                                       const DownrangeGrid& grid, const DownrangeSink& rows) {
  if (!rows || !(grid.every > 0.0)) return {};
  // The distances k * every up to the last one <= to.
  const SampleGrid distances(grid.every);
  const bool ends_run = std::isfinite(grid.to);
  long last = 0;  // the last row's k (0: none)
  if (!ends_run) {
    last = std::numeric_limits<long>::max() - 1;
  } else {
    const double n = std::floor(grid.to / grid.every);
    if (!(n >= 1.0)) return {};
    last = n >= 9e15 ? 9'000'000'000'000'000L : static_cast<long>(n);
    while (last > 0 && distances.time(last) > grid.to) --last;
    while (distances.time(last + 1) <= grid.to) ++last;
    if (last == 0) return {};
  }
  EventDef e;
  e.name = "downrange";
  if (grid.along_sight) {
    const Sightline los = sightline(p);
    e.g = DistanceAlong{los.origin, los.along};
  } else {
    e.g = DistanceAlong{position(x0), p.launch.downrange()};
  }
  e.direction = Crossing::rising;
  e.once = false;
  e.listed = false;
  e.snap = true;
  if (ends_run) e.terminal = Status::downrange;
  e.levels = [distances, last](long k) -> std::optional<double> {
    if (k > last) return std::nullopt;
    return distances.time(k);
  };
  e.record = [&f, &rows](Summary&, const Occurrence& o) { rows(o.level, Sample{o.t, o.x, f.diagnostics(o.t, o.x), {}}); };
  return {e};
}

}  // namespace traj
