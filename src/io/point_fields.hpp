#pragma once
// Field rows of one event point (an apex, an impact, a burnout), shared by
// every record that prints one: the summary, aim's answers, a spent stage.
#include <array>
#include <cstddef>

#include "fields.hpp"
#include "traj/result.hpp"

namespace traj::io::detail {

// The figures of one event point, read through `At` (the group's getter has
// said the point is there). Positions and speeds in SI, converted by the field's dimension.
template <class R, const EventPoint& (*At)(const R&)>
struct Point {
  static FieldValue time(const R& r) { return At(r).t; }
  template <int I>
  static FieldValue component(const R& r) {  // 0-2 position, 3-5 velocity
    return At(r).x[I];
  }
  static FieldValue speed(const R& r) { return speed_of(At(r).x); }
  static FieldValue mass(const R& r) { return traj::mass(At(r).x); }
  static FieldValue angle_deg(const R& r) { return impact_angle_deg(velocity(At(r).x)); }
};

// {x, y, z, vx, vy, vz, speed} of a point.
template <class R, const EventPoint& (*At)(const R&)>
constexpr Field<R> kState[7] = {
    {.name = "x", .dim = Dim::length, .get = Point<R, At>::template component<0>},
    {.name = "y", .dim = Dim::length, .get = Point<R, At>::template component<1>},
    {.name = "z", .dim = Dim::length, .get = Point<R, At>::template component<2>},
    {.name = "vx", .dim = Dim::speed, .get = Point<R, At>::template component<3>},
    {.name = "vy", .dim = Dim::speed, .get = Point<R, At>::template component<4>},
    {.name = "vz", .dim = Dim::speed, .get = Point<R, At>::template component<5>},
    {.name = "speed", .dim = Dim::speed, .get = Point<R, At>::speed},
};

// The rows of a point, {time, x, y, z, vx, vy, vz, speed}, then a record's own
// `extra` rows: the one list behind the impact, the final state and a spent
// stage's landing.
template <class R, const EventPoint& (*At)(const R&), std::size_t N = 0>
constexpr std::array<Field<R>, 8 + N> point_fields(const std::array<Field<R>, N>& extra = {}) {
  std::array<Field<R>, 8 + N> rows{};
  rows[0] = {.name = "time", .dim = Dim::time, .get = Point<R, At>::time};
  for (std::size_t i = 0; i < 7; ++i) rows[1 + i] = kState<R, At>[i];
  for (std::size_t i = 0; i < N; ++i) rows[8 + i] = extra[i];
  return rows;
}

// The impact object, one table for every record that prints an impact (a summary's, each aim
// answer's): {time, x, y, z, vx, vy, vz, speed, angle_deg (below the horizontal)}. A record
// that prints fewer picks its fields from this table (impact_field).
enum class ImpactField : std::size_t { time, x, y, z, vx, vy, vz, speed, angle_deg };
template <class R, const EventPoint& (*At)(const R&)>
constexpr std::array<Field<R>, 9> kImpactFields = point_fields<R, At, 1>(
    {Field<R>{.name = "angle_deg", .get = Point<R, At>::angle_deg, .unit = "deg"}});
template <class R, const EventPoint& (*At)(const R&)>
constexpr Field<R> impact_field(ImpactField f) {
  return kImpactFields<R, At>[static_cast<std::size_t>(f)];
}

}  // namespace traj::io::detail
