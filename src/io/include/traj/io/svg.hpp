#pragma once
// Pictures: a self-contained SVG of one or more named curves, with axes, 1-2-5
// ticks, unit-carrying labels, a legend and apex/impact markers. Written as
// text (no graphics library). Every number in the picture is finite: points
// that are not (or beyond +-1e150) break the curve. Used by `traj plot`; any command with a family
// of curves (sweeps, batches) builds PlotSeries and calls write_svg.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "traj/io/columns.hpp"
#include "traj/io/csv.hpp"
#include "traj/io/samples.hpp"
#include "traj/io/scenario.hpp"
#include "traj/result.hpp"
#include "traj/stats.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

struct PlotPoint {
  double x = 0.0;  // in the units of the axis label
  double y = 0.0;
};

// A flight event other than the apex and the landing (burnout, ejection,
// deploy:main, ...): a diamond labelled with its name.
struct PlotEvent {
  std::string name;
  PlotPoint at;
};

// One curve and its legend entry.
struct PlotSeries {
  std::string name;
  std::vector<PlotPoint> points;    // in order; a non-finite point breaks the line
  std::optional<PlotPoint> apex;    // open circle
  std::optional<PlotPoint> impact;  // filled circle
  std::vector<PlotEvent> events;    // diamonds with labels
};

struct PlotOptions {
  std::string title;
  std::string x_label;       // with its unit: "x (m)"
  std::string y_label;
  int width = 800;           // px, clamped to 200..10000
  int height = 600;          // px, clamped to 200..10000
  bool equal_scale = false;  // same length per pixel on both axes (true shapes)
  bool y_down = false;       // the vertical axis grows down the page (the top view: +z, right of the line of fire)
};

// Axis range and tick step: ticks at the multiples of `step` in [lo, hi].
struct Ticks {
  double lo = 0.0;
  double hi = 1.0;
  double step = 0.2;  // 1, 2 or 5 times a power of ten
};
// Ticks covering [lo, hi] with about `target` intervals; a degenerate or
// non-finite range is widened to something drawable.
Ticks nice_ticks(double lo, double hi, int target = 6);

// The colour series `i` is drawn in ("#1f77b4"); cycles after nine.
std::string_view series_colour(std::size_t i);

// Where the plot frame (the rectangle holding every curve and marker) lies, px.
struct PlotFrame {
  double left = 0.0;
  double top = 0.0;
  double width = 0.0;
  double height = 0.0;
};
PlotFrame plot_frame(const PlotOptions& opt);

// The SVG document. Each series is a <g class="series"> holding one
// <path class="trajectory" id="trajectory-N">; the frame is <rect class="plot-area">.
std::string write_svg(const std::vector<PlotSeries>& series, const PlotOptions& opt);

// One scenario's curve: column `xc` against `yc` of the samples, converted to
// the unit system `u`, named after the scenario, with the apex and the impact
// marked (the apex only for columns of the state, and only when the body rose).
PlotSeries trajectory_series(const Scenario& s, const Summary& sum, const std::vector<Sample>& rows,
                             const TrajectoryColumn& xc, const TrajectoryColumn& yc, UnitSystem u);

// Curves from a trajectory CSV (as `traj run` writes it): column `x` against
// `y`, one series per value of a `scenario` column in order of appearance, or
// one series named `fallback_name` without one. No markers: a CSV does not
// say how the run ended. Throws InputError for a missing column or a field
// that is not a number.
std::vector<PlotSeries> csv_series(const CsvTable& t, std::string_view x, std::string_view y,
                                   std::string_view fallback_name);

// A Monte Carlo picture (traj plot --montecarlo): the samples' points on one plane (the
// ground's landing points, or the hits on the target plane), the 1-, 2- and 3-sigma ellipses
// of a bivariate normal with their covariance (`ellipse`, traj/stats.hpp) and its centre, the
// origin (the pad, or the point of aim) and the zones. Everything in the axes' units.
struct PlotZone {
  std::string name;
  std::vector<PlotPoint> outline;  // a closed polygon
};
struct ScatterPlot {
  std::string x_label, y_label;  // with their unit
  std::vector<PlotPoint> points;
  Ellipse ellipse;          // of the points; drawn when its axes are finite
  std::string origin_name;  // "pad", "point of aim"
  std::vector<PlotZone> zones;
};
// The SVG document: the points in <g class="samples">, each ellipse a
// <path class="ellipse" data-sigma="K" data-major="A" data-minor="B"> (A, B: its semi-axes, K
// times the 1-sigma ones, in the axes' unit), the centre <path class="centre">, the origin
// <path class="origin"> at (0, 0), each zone a <path class="zone">; same scale on both axes.
std::string write_scatter_svg(const ScatterPlot& plot, const PlotOptions& opt);

// The picture of a Monte Carlo run's records (as montecarlo --samples-out writes them, in the
// units `u`): the hits on the target plane (windage, drop; in or cm) when the records have a
// target plane, else the landing points (impact_x downrange, impact_z lateral; m or ft), over
// the point of aim or the pad; the ellipse of the same points montecarlo's statistics take
// (their `target_dispersion` or `dispersion`), and the zones of that plane. Throws InputError
// naming `where` when no record has a point on it, or for a zone of the other plane.
ScatterPlot samples_scatter(const std::vector<SampleRecord>& records, UnitSystem u, const std::vector<HitZone>& zones,
                            const std::string& where);

// A histogram of `values` (traj plot --histogram): bins of a 1-2-5 width over their range (about
// the square root of their count, 5 to 40), one <path class="histogram" data-count="N"
// data-bins="B" data-width="W"> of bars; the vertical axis counts the samples.
std::string write_histogram_svg(const std::vector<double>& values, const PlotOptions& opt);

// A --hit zone's outline in its plane's coordinates: (windage, drop) on the target plane,
// (x, z) on the ground; a circle as a 96-gon.
PlotZone zone_outline(const HitZone& zone);

// Text for XML content or attributes: & < > " ' escaped, control characters
// and bytes that are not UTF-8 replaced by U+FFFD.
void append_xml_escaped(std::string& out, std::string_view s);

}  // namespace io
}  // namespace traj
