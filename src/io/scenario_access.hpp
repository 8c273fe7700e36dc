#pragma once
// The typed fields a row of the key table (traj/io/scenario_keys.hpp) points
// at, and the hand-written readers some rows name. Private to traj_io.
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "scenario_values.hpp"
#include "traj/io/scenario_keys.hpp"

namespace traj::io::detail {

// drag.cd: a number, or the row's word ("smooth_sphere"), which sets `word`.
struct NumberOrWord {
  OptD* number;
  bool* word;
};

// One key's field in the values: what the key's row reads into and sets.
// An object's row points at its "present" flag (bool*); an array's at its
// list; nothing (monostate) where the values hold no such field now (an
// array element past the end, the other form of wind or recovery[i].deploy).
struct Slot {
  std::variant<std::monostate, bool*, OptD*, NumberOrWord, std::optional<Vec3>*, std::optional<std::string>*,
               std::optional<bool>*, std::optional<long>*, std::vector<WindLayerValues>*,
               std::vector<WindSegmentValues>*, std::vector<StageValues>*, std::vector<RecoveryValues>*>
      to;
};

// The generic reader: every key of object `id` through its row (the
// object's element `index` of its array). scenario_read.cpp.
void read_object(const Reader& r, ScenarioObjectId id, ScenarioValues& v, std::size_t index, const SourceInfo& src);

// The hand-written readers of the table's special rows (scenario_read.cpp).
void read_units(const Reader&, const ScenarioKey&, ScenarioValues&, std::size_t, const SourceInfo&);
void read_twist(const Reader&, const ScenarioKey&, ScenarioValues&, std::size_t, const SourceInfo&);
void read_cd_table(const Reader&, const ScenarioKey&, ScenarioValues&, std::size_t, const SourceInfo&);
void read_wind(const Reader&, const ScenarioKey&, ScenarioValues&, std::size_t, const SourceInfo&);
void read_rocket_motor(const Reader&, const ScenarioKey&, ScenarioValues&, std::size_t, const SourceInfo&);
void read_stage_motor(const Reader&, const ScenarioKey&, ScenarioValues&, std::size_t, const SourceInfo&);
void read_stages(const Reader&, const ScenarioKey&, ScenarioValues&, std::size_t, const SourceInfo&);
void read_recovery(const Reader&, const ScenarioKey&, ScenarioValues&, std::size_t, const SourceInfo&);
void read_deploy(const Reader&, const ScenarioKey&, ScenarioValues&, std::size_t, const SourceInfo&);

}  // namespace traj::io::detail
