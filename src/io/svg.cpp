#include "traj/io/svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "sight_fields.hpp"
#include "traj/io/error.hpp"
#include "traj/io/units.hpp"

namespace traj::io {

namespace {

// Layout, px. The frame is inset from the picture by the margins; the data
// are mapped into the frame less kPad on every side, so markers (radius
// kMarker plus stroke) and line caps stay inside the frame.
constexpr double kMarginLeft = 80.0;
constexpr double kMarginRight = 20.0;
constexpr double kMarginTop = 40.0;
constexpr double kMarginBottom = 56.0;
constexpr double kPad = 10.0;
constexpr double kMarker = 4.0;
constexpr double kLineWidth = 2.0;
constexpr double kTickLength = 5.0;
constexpr double kCharWidth = 7.0;   // average advance of a 12 px sans-serif glyph
constexpr double kLegendRow = 16.0;
constexpr std::size_t kLegendMaxSeries = 12;
constexpr std::size_t kLegendMaxChars = 48;
constexpr int kMinSize = 200;  // px, picture width and height (clamped)
constexpr int kMaxSize = 10000;
constexpr double kMaxMagnitude = 1e150;  // larger coordinates are not drawn (their differences overflow)

constexpr std::array<std::string_view, 9> kPalette{
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#bcbd22", "#17becf"};
constexpr std::array<std::string_view, 3> kDashes{"", "8 4", "2 3"};

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// Length of the valid UTF-8 sequence starting at s[i] (XML characters only), or 0.
std::size_t utf8_sequence(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const auto cont = [&](std::size_t k) { return i + k < s.size() && (b(k) & 0xC0) == 0x80; };
  const unsigned char c = b(0);
  if (c < 0x80) return (c >= 0x20 || c == '\t' || c == '\n' || c == '\r') ? 1 : 0;
  if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    if (!cont(1) || !cont(2)) return 0;
    if (c == 0xE0 && b(1) < 0xA0) return 0;                    // overlong
    if (c == 0xED && b(1) > 0x9F) return 0;                    // surrogates
    if (c == 0xEF && b(1) == 0xBF && b(2) >= 0xBE) return 0;   // U+FFFE, U+FFFF
    return 3;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    if (!cont(1) || !cont(2) || !cont(3)) return 0;
    if (c == 0xF0 && b(1) < 0x90) return 0;  // overlong
    if (c == 0xF4 && b(1) > 0x8F) return 0;  // above U+10FFFF
    return 4;
  }
  return 0;
}

// Count of characters (UTF-8 lead bytes).
std::size_t char_count(std::string_view s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
}

// At most `n` characters (n >= 2), with an ellipsis when cut.
std::string shorten(std::string_view s, std::size_t n) {
  if (char_count(s) <= n) return std::string(s);
  std::size_t chars = 0, i = 0;
  for (; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80 && chars++ == n - 1) break;
  }
  return std::string(s.substr(0, i)) + "\xE2\x80\xA6";  // U+2026
}

// The options with the picture size clamped to what the layout needs.
PlotOptions sized(PlotOptions o) {
  o.width = std::clamp(o.width, kMinSize, kMaxSize);
  o.height = std::clamp(o.height, kMinSize, kMaxSize);
  return o;
}

// A point that can be placed: finite and not absurdly large.
bool drawable(const PlotPoint& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) <= kMaxMagnitude &&
         std::abs(p.y) <= kMaxMagnitude;
}

// A picture coordinate: two decimals are far below a pixel.
std::string px(double v) { return fmt::format("{:.2f}", v == 0.0 ? 0.0 : v); }

double nice_step(double raw) {
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double m = norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0;
  return m * mag;
}

// Tick label: as many decimals as the step needs.
std::string tick_label(double v, const Ticks& t) {
  const double big = std::max(std::abs(t.lo), std::abs(t.hi));
  if (std::abs(v) < t.step * 1e-9) v = 0.0;
  if (big >= 1e7 || t.step < 1e-4) return fmt::format("{:.3g}", v);
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(t.step) + 1e-9)));
  return fmt::format("{:.{}f}", v, decimals);
}

// Tick values: the multiples of step in [lo, hi].
std::vector<double> tick_values(const Ticks& t) {
  std::vector<double> out;
  const double eps = 1e-9;
  const double first = std::ceil(t.lo / t.step - eps);
  const double last = std::floor(t.hi / t.step + eps);
  for (double k = first; k <= last && out.size() < 1000; k += 1.0) out.push_back(k * t.step);
  return out;
}

// Data -> picture mapping for one axis.
struct Scale {
  Ticks ticks;
  double p0 = 0.0;  // picture coordinate of ticks.lo
  double p1 = 1.0;  // picture coordinate of ticks.hi
  double operator()(double v) const { return p0 + (v - ticks.lo) / (ticks.hi - ticks.lo) * (p1 - p0); }
};

// Widens an axis (its low end kept) to span `span` data units, with about
// `target` intervals between ticks.
void widen(Ticks& t, double span, int target) {
  t.hi = t.lo + span;
  t.step = nice_step(span / target);
}

void xml(std::string& out, std::string_view s) { append_xml_escaped(out, s); }

template <typename... Args>
void put(std::string& out, fmt::format_string<Args...> f, Args&&... args) {
  fmt::format_to(std::back_inserter(out), f, std::forward<Args>(args)...);
}

}  // namespace

void append_xml_escaped(std::string& out, std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_sequence(s, i);
    if (n == 0) {
      out += kReplacement;
      ++i;
      continue;
    }
    if (n == 1) {
      switch (s[i]) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += s[i];
      }
    } else {
      out += s.substr(i, n);
    }
    i += n;
  }
}

Ticks nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || std::abs(lo) > kMaxMagnitude || std::abs(hi) > kMaxMagnitude) {
    lo = 0.0;
    hi = 1.0;
  }
  if (lo > hi) std::swap(lo, hi);
  const double big = std::max(std::abs(lo), std::abs(hi));
  if (hi - lo <= 1e-12 * big || hi - lo < 1e-300) {
    // A constant: a range of +-10 % around it (+-1 around zero).
    const double half = big > 0.0 ? 0.1 * big : 1.0;
    lo -= half;
    hi += half;
  }
  Ticks t;
  t.step = nice_step((hi - lo) / std::max(1, target));
  t.lo = std::floor(lo / t.step) * t.step;
  t.hi = std::ceil(hi / t.step) * t.step;
  return t;
}

std::string_view series_colour(std::size_t i) { return kPalette[i % kPalette.size()]; }

PlotFrame plot_frame(const PlotOptions& o) {
  const PlotOptions opt = sized(o);
  return PlotFrame{kMarginLeft, kMarginTop, opt.width - kMarginLeft - kMarginRight,
                   opt.height - kMarginTop - kMarginBottom};
}

namespace {
// A diamond marker's path around (u, v), px.
std::string diamond(double u, double v) {
  const double r = kMarker + 1.0;
  return fmt::format("M{},{}L{},{}L{},{}L{},{}Z", px(u), px(v - r), px(u + r), px(v), px(u), px(v + r), px(u - r), px(v));
}
}  // namespace

namespace {
// The picture's start: the document, its background, grid, frame, ticks, axis labels and
// title, for data spanning [xmin, xmax] x [ymin, ymax]; the scales that place the data.
struct Canvas {
  PlotFrame f;
  Scale sx, sy;
};
Canvas begin_picture(std::string& out, const PlotOptions& opt, double xmin, double xmax, double ymin, double ymax) {
  const PlotFrame f = plot_frame(opt);
  Scale sx{nice_ticks(xmin, xmax, 8), f.left + kPad, f.left + f.width - kPad};
  Scale sy{nice_ticks(ymin, ymax, 6), f.top + f.height - kPad, f.top + kPad};
  if (opt.y_down) std::swap(sy.p0, sy.p1);  // the lowest value at the top
  if (opt.equal_scale) {
    // One data unit per the same number of pixels: widen the tighter axis.
    const double ux = (sx.ticks.hi - sx.ticks.lo) / (sx.p1 - sx.p0);
    const double uy = (sy.ticks.hi - sy.ticks.lo) / std::fabs(sy.p0 - sy.p1);
    if (ux > uy) {
      widen(sy.ticks, ux * std::fabs(sy.p0 - sy.p1), 6);
    } else {
      widen(sx.ticks, uy * (sx.p1 - sx.p0), 8);
    }
  }

  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  put(out,
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n",
      opt.width, opt.height);
  out += "<title>";
  xml(out, opt.title);
  out += "</title>\n";
  put(out, "<rect class=\"background\" x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", opt.width,
      opt.height);

  // Grid, frame, ticks and tick labels.
  const std::vector<double> xt = tick_values(sx.ticks), yt = tick_values(sy.ticks);
  out += "<path class=\"grid\" fill=\"none\" stroke=\"#e4e4e4\" stroke-width=\"1\" d=\"";
  for (double v : xt) put(out, "M{},{}V{}", px(sx(v)), px(f.top), px(f.top + f.height));
  for (double v : yt) put(out, "M{},{}H{}", px(f.left), px(sy(v)), px(f.left + f.width));
  out += "\"/>\n";
  put(out,
      "<rect class=\"plot-area\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#000000\" "
      "stroke-width=\"1\"/>\n",
      px(f.left), px(f.top), px(f.width), px(f.height));
  const double bottom = f.top + f.height;
  out += "<g class=\"axis x-axis\">\n<path class=\"ticks\" stroke=\"#000000\" d=\"";
  for (double v : xt) put(out, "M{},{}v{}", px(sx(v)), px(bottom), px(kTickLength));
  out += "\"/>\n";
  for (double v : xt) {
    put(out, "<text class=\"tick-label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", px(sx(v)),
        px(bottom + kTickLength + 14.0), tick_label(v, sx.ticks));
  }
  put(out, "<text class=\"axis-label x-label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"13\">",
      px(f.left + 0.5 * f.width), px(opt.height - 12.0));
  xml(out, opt.x_label);
  out += "</text>\n</g>\n";
  out += "<g class=\"axis y-axis\">\n<path class=\"ticks\" stroke=\"#000000\" d=\"";
  for (double v : yt) put(out, "M{},{}h{}", px(f.left), px(sy(v)), px(-kTickLength));
  out += "\"/>\n";
  for (double v : yt) {
    put(out, "<text class=\"tick-label\" x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n",
        px(f.left - kTickLength - 3.0), px(sy(v) + 4.0), tick_label(v, sy.ticks));
  }
  const double ylx = 18.0, yly = f.top + 0.5 * f.height;
  put(out,
      "<text class=\"axis-label y-label\" x=\"{0}\" y=\"{1}\" text-anchor=\"middle\" font-size=\"13\" "
      "transform=\"rotate(-90 {0} {1})\">",
      px(ylx), px(yly));
  xml(out, opt.y_label);
  out += "</text>\n</g>\n";
  put(out, "<text class=\"title\" x=\"{}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">",
      px(0.5 * opt.width));
  xml(out, opt.title);
  out += "</text>\n";

  return Canvas{f, sx, sy};
}
// The legend's top left corner, px, for a w x h legend: the corner of the frame that hides the
// fewest of the points `placed` (px; top right on a tie, then top left, ...).
std::pair<double, double> legend_corner(const PlotFrame& f, double w, double h, const std::vector<PlotPoint>& placed) {
  const double left = f.left + 8.0, right = std::max(left, f.left + f.width - 8.0 - w);
  const double top = f.top + 8.0, low = std::max(top, f.top + f.height - 8.0 - h);
  const std::array<std::array<double, 2>, 4> corners{{{right, top}, {left, top}, {right, low}, {left, low}}};
  std::size_t best = 0, best_hidden = std::numeric_limits<std::size_t>::max();
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const double cx = corners[c][0], cy = corners[c][1];
    const auto hidden = static_cast<std::size_t>(std::count_if(placed.begin(), placed.end(), [&](const PlotPoint& p) {
      return p.x >= cx - kPad && p.x <= cx + w + kPad && p.y >= cy - kPad && p.y <= cy + h + kPad;
    }));
    if (hidden < best_hidden) best = c, best_hidden = hidden;
  }
  return {corners[best][0], corners[best][1]};
}
// Opens a w x h legend at legend_corner(): its group and its box; returns the corner (px).
std::pair<double, double> open_legend(std::string& out, const PlotFrame& f, double w, double h,
                                      const std::vector<PlotPoint>& placed) {
  const std::pair<double, double> corner = legend_corner(f, w, h, placed);
  out += "<g class=\"legend\">\n";
  put(out,
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\" fill-opacity=\"0.85\" "
      "stroke=\"#999999\" stroke-width=\"1\"/>\n",
      px(corner.first), px(corner.second), px(w), px(h));
  return corner;
}
}  // namespace

std::string write_svg(const std::vector<PlotSeries>& series, const PlotOptions& o) {
  const PlotOptions opt = sized(o);

  // Data ranges over every finite point and marker.
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  const auto extend = [&](const PlotPoint& p) {
    if (!drawable(p)) return;
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  };
  bool any_apex = false, any_impact = false, any_event = false;
  for (const PlotSeries& s : series) {
    for (const PlotPoint& p : s.points) extend(p);
    if (s.apex) extend(*s.apex), any_apex = true;
    if (s.impact) extend(*s.impact), any_impact = true;
    for (const PlotEvent& e : s.events) extend(e.at), any_event = any_event || drawable(e.at);
  }
  if (xmin > xmax) xmin = 0.0, xmax = 1.0, ymin = 0.0, ymax = 1.0;  // nothing to draw

  std::string out;
  const Canvas canvas = begin_picture(out, opt, xmin, xmax, ymin, ymax);
  const PlotFrame& f = canvas.f;
  const Scale &sx = canvas.sx, &sy = canvas.sy;

  // The curves.
  for (std::size_t i = 0; i < series.size(); ++i) {
    const PlotSeries& s = series[i];
    const std::string_view colour = series_colour(i);
    const std::string_view dash = kDashes[(i / kPalette.size()) % kDashes.size()];
    put(out, "<g class=\"series\" id=\"series-{}\" data-name=\"", i + 1);
    xml(out, s.name);
    out += "\">\n";
    put(out, "<path class=\"trajectory\" id=\"trajectory-{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" ",
        i + 1, colour, kLineWidth);
    if (!dash.empty()) put(out, "stroke-dasharray=\"{}\" ", dash);
    out += "stroke-linejoin=\"round\" stroke-linecap=\"round\" d=\"";
    bool pen_down = false;
    for (const PlotPoint& p : s.points) {
      if (!drawable(p)) {
        pen_down = false;
        continue;
      }
      put(out, "{}{},{}", pen_down ? 'L' : 'M', px(sx(p.x)), px(sy(p.y)));
      pen_down = true;
    }
    out += "\"/>\n";
    if (s.apex && drawable(*s.apex)) {
      put(out,
          "<circle class=\"apex\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#ffffff\" stroke=\"{}\" stroke-width=\"1.5\"/>\n",
          px(sx(s.apex->x)), px(sy(s.apex->y)), kMarker, colour);
    }
    if (s.impact && drawable(*s.impact)) {
      put(out, "<circle class=\"impact\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>\n", px(sx(s.impact->x)),
          px(sy(s.impact->y)), kMarker, colour);
    }
    // Events within a marker's width of each other (ejection and deploy:main at one
    // instant, liftoff and rail_exit) share one marker and one label.
    for (std::size_t k = 0; k < s.events.size();) {
      if (!drawable(s.events[k].at)) {
        ++k;
        continue;
      }
      const double u = sx(s.events[k].at.x), v = sy(s.events[k].at.y);
      std::string label = s.events[k].name;
      for (++k; k < s.events.size() && drawable(s.events[k].at) &&
                std::hypot(sx(s.events[k].at.x) - u, sy(s.events[k].at.y) - v) < 2.0 * kMarker;
           ++k) {
        label += ", " + s.events[k].name;
      }
      put(out, "<path class=\"event\" d=\"{}\" fill=\"#ffffff\" stroke=\"{}\" stroke-width=\"1.5\"/>\n",
          diamond(u, v), colour);
      // The label right of the marker, or left of it near the frame's right edge.
      const bool left =
          u + kMarker + 4.0 + kCharWidth * static_cast<double>(char_count(label)) > f.left + f.width;
      put(out, "<text class=\"event-label\" x=\"{}\" y=\"{}\" font-size=\"10\"{}>",
          px(left ? u - kMarker - 3.0 : u + kMarker + 3.0), px(v - kMarker - 1.0), left ? " text-anchor=\"end\"" : "");
      xml(out, label);
      out += "</text>\n";
    }
    out += "</g>\n";
  }

  // Legend, top right inside the frame: the first series, then the markers.
  const std::size_t shown = series.size() > kLegendMaxSeries ? kLegendMaxSeries - 1 : series.size();
  std::vector<std::string> names;
  std::size_t widest = 6;  // "impact"
  for (std::size_t i = 0; i < shown; ++i) {
    names.push_back(shorten(series[i].name, kLegendMaxChars));
    widest = std::max(widest, char_count(names.back()));
  }
  if (shown < series.size()) {
    names.push_back(fmt::format("and {} more", series.size() - shown));
    widest = std::max(widest, names.back().size());
  }
  const std::size_t rows = names.size() + (any_apex ? 1 : 0) + (any_impact ? 1 : 0) + (any_event ? 1 : 0);
  if (rows > 0) {
    const double w = 8.0 + 24.0 + 6.0 + kCharWidth * static_cast<double>(widest) + 8.0;
    const double h = 6.0 + kLegendRow * static_cast<double>(rows) + 4.0;
    std::vector<PlotPoint> placed;  // every drawn point, px
    const auto count = [&](const PlotPoint& p) {
      if (drawable(p)) placed.push_back({sx(p.x), sy(p.y)});
    };
    for (const PlotSeries& s : series) {
      for (const PlotPoint& p : s.points) count(p);
      if (s.apex) count(*s.apex);
      if (s.impact) count(*s.impact);
      for (const PlotEvent& e : s.events) count(e.at);
    }
    const auto [lx, ly] = open_legend(out, f, w, h, placed);
    double y = ly + 6.0 + 0.5 * kLegendRow;
    for (std::size_t i = 0; i < names.size(); ++i, y += kLegendRow) {
      if (i < shown) {
        const std::string_view dash = kDashes[(i / kPalette.size()) % kDashes.size()];
        put(out, "<path class=\"swatch\" d=\"M{},{}h24\" stroke=\"{}\" stroke-width=\"{}\"", px(lx + 8.0), px(y),
            series_colour(i), kLineWidth);
        if (!dash.empty()) put(out, " stroke-dasharray=\"{}\"", dash);
        out += "/>\n";
      }
      put(out, "<text class=\"legend-label\" x=\"{}\" y=\"{}\">", px(lx + 38.0), px(y + 4.0));
      xml(out, names[i]);
      out += "</text>\n";
    }
    if (any_apex) {
      put(out, "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#ffffff\" stroke=\"#333333\" stroke-width=\"1.5\"/>\n",
          px(lx + 20.0), px(y), kMarker);
      put(out, "<text class=\"legend-label\" x=\"{}\" y=\"{}\">apex</text>\n", px(lx + 38.0), px(y + 4.0));
      y += kLegendRow;
    }
    if (any_impact) {
      put(out, "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#333333\"/>\n", px(lx + 20.0), px(y), kMarker);
      put(out, "<text class=\"legend-label\" x=\"{}\" y=\"{}\">impact</text>\n", px(lx + 38.0), px(y + 4.0));
      y += kLegendRow;
    }
    if (any_event) {
      put(out, "<path d=\"{}\" fill=\"#ffffff\" stroke=\"#333333\" stroke-width=\"1.5\"/>\n", diamond(lx + 20.0, y));
      put(out, "<text class=\"legend-label\" x=\"{}\" y=\"{}\">event</text>\n", px(lx + 38.0), px(y + 4.0));
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

PlotSeries trajectory_series(const Scenario& s, const Summary& sum, const std::vector<Sample>& rows,
                             const TrajectoryColumn& xc, const TrajectoryColumn& yc, UnitSystem u) {
  PlotSeries out;
  out.name = s.name;
  out.points.reserve(rows.size());
  for (const Sample& r : rows) out.points.push_back({column_value(xc, r, u), column_value(yc, r, u)});
  const auto at = [&](const EventPoint& e) {
    const Sample smp{e.t, e.x, Diagnostics{}, {}};
    return PlotPoint{column_value(xc, smp, u), column_value(yc, smp, u)};
  };
  const bool state_only = xc.from_state && yc.from_state;
  if (state_only && sum.apex) out.apex = at(*sum.apex);
  if (state_only) {
    for (const FlightEvent& e : sum.events) {
      if (!e.point || e.name == "apogee" || e.name == "impact" || e.name == "ground") continue;  // own markers
      out.events.push_back({e.name, at(*e.point)});
    }
  }
  // The landing marker: on the target plane (impact), or on the ground below a higher plane.
  if (sum.status == Status::impact || sum.status == Status::ground) {
    // The solver's last row is the exact final state, with every column.
    if (state_only) {
      out.impact = at(sum.final_state);
    } else if (!out.points.empty()) {
      out.impact = out.points.back();
    }
  }
  return out;
}

std::vector<PlotSeries> csv_series(const CsvTable& t, std::string_view x, std::string_view y,
                                   std::string_view fallback_name) {
  const auto need = [&](std::string_view name) {
    const std::size_t c = t.column(name);
    if (c == t.header.size()) {
      std::string have;
      for (const std::string& h : t.header) have += (have.empty() ? "" : ", ") + h;
      throw InputError(fmt::format("{}: no column '{}' (the header has: {})", t.source, name, have));
    }
    return c;
  };
  const std::size_t xc = need(x), yc = need(y), sc = t.column("scenario"), ec = t.column("event");
  std::vector<PlotSeries> out;
  if (sc == t.header.size()) out.push_back(PlotSeries{std::string(fallback_name), {}, std::nullopt, std::nullopt, {}});
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    PlotSeries* s = nullptr;
    if (sc == t.header.size()) {
      s = &out.front();  // one series, made above (out is empty until then with a scenario column)
    } else {
      const std::string& name = t.rows[r][sc];
      const auto it = std::find_if(out.begin(), out.end(), [&](const PlotSeries& p) { return p.name == name; });
      s = it != out.end() ? &*it : &out.emplace_back(PlotSeries{name, {}, std::nullopt, std::nullopt, {}});
    }
    s->points.push_back({csv_number(t, r, xc), csv_number(t, r, yc)});
    // traj run's event column: the rows at events, marked as plot draws a solved flight's.
    if (ec != t.header.size()) {
      const std::string& name = t.rows[r][ec];
      if (name == "apogee") {
        s->apex = s->points.back();
      } else if (name == "impact" || name == "ground") {
        s->impact = s->points.back();
      } else if (!name.empty()) {
        s->events.push_back({name, s->points.back()});
      }
    }
  }
  return out;
}

}  // namespace traj::io

namespace traj::io {

namespace {
constexpr std::string_view kSampleColour = "#1f77b4";
constexpr std::array<std::string_view, 3> kSigmaColours{"#d62728", "#ff7f0e", "#9467bd"};  // 1, 2, 3 sigma
constexpr std::string_view kZoneColour = "#2ca02c";
constexpr double kSampleRadius = 2.0;       // px
constexpr std::size_t kEllipseVertices = 180;
constexpr std::size_t kCircleVertices = 96;

// The k-sigma ellipse of `e` as a closed polygon, data units.
std::vector<PlotPoint> ellipse_outline(const Ellipse& e, double k) {
  std::vector<PlotPoint> out;
  const double c = std::cos(e.angle), s = std::sin(e.angle);
  for (std::size_t i = 0; i < kEllipseVertices; ++i) {
    const double t = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(kEllipseVertices);
    const double u = k * e.major * std::cos(t), v = k * e.minor * std::sin(t);
    out.push_back({e.mean_a + u * c - v * s, e.mean_b + u * s + v * c});
  }
  return out;
}

// A closed path through the points, px.
template <class Map>
std::string closed_path(const std::vector<PlotPoint>& pts, const Map& at) {
  std::string d;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const PlotPoint p = at(pts[i]);
    put(d, "{}{},{}", i ? 'L' : 'M', px(p.x), px(p.y));
  }
  return d + "Z";
}
}  // namespace

PlotZone zone_outline(const HitZone& z) {
  PlotZone out{z.text, {}};
  switch (z.shape) {
    case HitZone::Shape::circle:
      for (std::size_t i = 0; i < kCircleVertices; ++i) {
        const double t = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(kCircleVertices);
        out.outline.push_back({z.cx + z.radius * std::cos(t), z.cz + z.radius * std::sin(t)});
      }
      break;
    case HitZone::Shape::rect: {
      const double w = 0.5 * z.width, h = 0.5 * z.height;
      out.outline = {{-w, -h}, {w, -h}, {w, h}, {-w, h}};
      break;
    }
    case HitZone::Shape::polygon:
      for (const auto& [x, zz] : z.vertices) out.outline.push_back({x, zz});
      break;
  }
  return out;
}

ScatterPlot samples_scatter(const std::vector<SampleRecord>& records, UnitSystem u, const std::vector<HitZone>& zones,
                            const std::string& where) {
  ScatterPlot plot;
  const bool target = std::any_of(records.begin(), records.end(), [](const SampleRecord& r) { return r.has_target; });
  DispersionAccumulator d;
  for (const SampleRecord& r : records) {
    if (!r.status) continue;
    // As SampleStatistics::add takes them for its ellipse.
    const double a = target ? r.target_windage : r.impact_x, b = target ? r.target_drop : r.impact_z;
    if (*r.status != (target ? Status::target : Status::impact) || !std::isfinite(a) || !std::isfinite(b)) continue;
    plot.points.push_back({a, b});
    d.add(a, b);
  }
  if (plot.points.empty()) {
    throw InputError(fmt::format("{}: none of its {} sample records {}: nothing to plot", where, records.size(),
                                 target ? "reached the target plane" : "landed (status impact)"));
  }
  plot.ellipse = d.ellipse();
  if (target) {
    const std::string_view unit = detail::small_length(u);
    plot.x_label = fmt::format("windage ({})", unit);
    plot.y_label = fmt::format("drop ({})", unit);
    plot.origin_name = "point of aim";
  } else {
    const std::string_view unit = unit_symbol(Dim::length, u);
    plot.x_label = fmt::format("downrange x ({})", unit);
    plot.y_label = fmt::format("lateral z ({})", unit);
    plot.origin_name = "pad (launch point)";
  }
  for (const HitZone& z : zones) {
    if (z.target != target) {
      throw InputError(fmt::format("--hit {}: a zone on the {}, but the samples of {} are on the {}", z.text,
                                   z.target ? "target plane" : "ground", where,
                                   target ? "target plane" : "ground (no target plane)"));
    }
    plot.zones.push_back(zone_outline(z));
  }
  return plot;
}

std::string write_scatter_svg(const ScatterPlot& plot, const PlotOptions& o) {
  PlotOptions opt = sized(o);
  opt.equal_scale = true;  // the ellipses' true shapes
  const Ellipse& e = plot.ellipse;
  const bool has_ellipse = std::isfinite(e.major) && std::isfinite(e.minor) && std::isfinite(e.angle) &&
                           std::isfinite(e.mean_a) && std::isfinite(e.mean_b);
  std::array<std::vector<PlotPoint>, 3> ellipses;
  if (has_ellipse) {
    for (std::size_t k = 0; k < ellipses.size(); ++k) ellipses[k] = ellipse_outline(e, static_cast<double>(k + 1));
  }

  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;  // the origin is always drawn
  const auto extend = [&](const PlotPoint& p) {
    if (!drawable(p)) return;
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  };
  for (const PlotPoint& p : plot.points) extend(p);
  for (const auto& el : ellipses)
    for (const PlotPoint& p : el) extend(p);
  for (const PlotZone& z : plot.zones)
    for (const PlotPoint& p : z.outline) extend(p);

  std::string out;
  const Canvas canvas = begin_picture(out, opt, xmin, xmax, ymin, ymax);
  const PlotFrame& f = canvas.f;
  const Scale &sx = canvas.sx, &sy = canvas.sy;
  const auto at = [&](const PlotPoint& p) { return PlotPoint{sx(p.x), sy(p.y)}; };

  for (std::size_t i = 0; i < plot.zones.size(); ++i) {
    out += "<path class=\"zone\" data-name=\"";
    xml(out, plot.zones[i].name);
    put(out, "\" fill=\"{}\" fill-opacity=\"0.08\" stroke=\"{}\" stroke-width=\"1.5\" stroke-dasharray=\"6 3\" d=\"{}\"/>\n",
        kZoneColour, kZoneColour, closed_path(plot.zones[i].outline, at));
  }
  std::vector<PlotPoint> placed;  // px, for the legend
  put(out, "<g class=\"samples\" fill=\"{}\" data-count=\"{}\">\n", kSampleColour, plot.points.size());
  for (const PlotPoint& p : plot.points) {
    if (!drawable(p)) continue;
    placed.push_back(at(p));
    put(out, "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"/>\n", px(placed.back().x), px(placed.back().y), kSampleRadius);
  }
  out += "</g>\n";
  if (has_ellipse) {
    for (std::size_t k = 0; k < ellipses.size(); ++k) {
      const double sigma = static_cast<double>(k + 1);
      put(out,
          "<path class=\"ellipse\" data-sigma=\"{}\" data-major=\"{}\" data-minor=\"{}\" fill=\"none\" stroke=\"{}\" "
          "stroke-width=\"{}\" d=\"{}\"/>\n",
          k + 1, sigma * e.major, sigma * e.minor, kSigmaColours[k], kLineWidth, closed_path(ellipses[k], at));
      for (const PlotPoint& p : ellipses[k]) placed.push_back(at(p));
    }
    const PlotPoint c = at({e.mean_a, e.mean_b});
    const double r = kMarker + 1.0;
    put(out,
        "<path class=\"centre\" data-x=\"{}\" data-y=\"{}\" stroke=\"#000000\" stroke-width=\"2\" "
        "d=\"M{},{}L{},{}M{},{}L{},{}\"/>\n",
        e.mean_a, e.mean_b, px(c.x - r), px(c.y - r), px(c.x + r), px(c.y + r), px(c.x - r), px(c.y + r), px(c.x + r),
        px(c.y - r));
  }
  const PlotPoint origin = at({0.0, 0.0});
  put(out, "<path class=\"origin\" d=\"{}\" fill=\"#000000\" stroke=\"#000000\" stroke-width=\"1\"/>\n",
      diamond(origin.x, origin.y));
  placed.push_back(origin);

  // Legend: a swatch (SVG, drawn at the row's centre (u, v)) and a label per row.
  struct Row {
    std::string swatch, label;
  };
  std::vector<Row> rows;
  rows.push_back({fmt::format("<circle cx=\"{{u}}\" cy=\"{{v}}\" r=\"{}\" fill=\"{}\"/>", kMarker - 1.0, kSampleColour),
                  fmt::format("{} samples", plot.points.size())});
  if (has_ellipse) {
    for (std::size_t k = 0; k < kSigmaColours.size(); ++k) {
      rows.push_back({fmt::format("<path d=\"M{{l}},{{v}}h24\" stroke=\"{}\" stroke-width=\"{}\"/>", kSigmaColours[k],
                                  kLineWidth),
                      fmt::format("{} \xCF\x83 ellipse", k + 1)});
    }
    rows.push_back({"<path d=\"M{l4},{vt}L{r4},{vb}M{l4},{vb}L{r4},{vt}\" stroke=\"#000000\" stroke-width=\"2\"/>",
                    "centre"});
  }
  rows.push_back({"<path d=\"{diamond}\" fill=\"#000000\"/>", plot.origin_name});
  for (const PlotZone& z : plot.zones) {
    rows.push_back({fmt::format("<path d=\"M{{l}},{{v}}h24\" stroke=\"{}\" stroke-width=\"1.5\" stroke-dasharray=\"6 3\"/>",
                                kZoneColour),
                    shorten(z.name, kLegendMaxChars)});
  }
  std::size_t widest = 0;
  for (const Row& r : rows) widest = std::max(widest, char_count(r.label));
  const double w = 8.0 + 24.0 + 6.0 + kCharWidth * static_cast<double>(widest) + 8.0;
  const double h = 6.0 + kLegendRow * static_cast<double>(rows.size()) + 4.0;
  const auto [lx, ly] = open_legend(out, f, w, h, placed);
  double y = ly + 6.0 + 0.5 * kLegendRow;
  for (const Row& r : rows) {
    const double u = lx + 20.0;
    out += fmt::format(fmt::runtime(r.swatch), fmt::arg("u", px(u)), fmt::arg("v", px(y)), fmt::arg("l", px(lx + 8.0)),
                       fmt::arg("l4", px(u - 4.0)), fmt::arg("r4", px(u + 4.0)), fmt::arg("vt", px(y - 4.0)),
                       fmt::arg("vb", px(y + 4.0)), fmt::arg("diamond", diamond(u, y)));
    put(out, "\n<text class=\"legend-label\" x=\"{}\" y=\"{}\">", px(lx + 38.0), px(y + 4.0));
    xml(out, r.label);
    out += "</text>\n";
    y += kLegendRow;
  }
  out += "</g>\n</svg>\n";
  return out;
}

std::string write_histogram_svg(const std::vector<double>& values, const PlotOptions& o) {
  const PlotOptions opt = sized(o);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t n = 0;
  for (double v : values) {
    if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    ++n;
  }
  if (n == 0) lo = 0.0, hi = 1.0;
  const int target = std::clamp(static_cast<int>(std::lround(std::sqrt(static_cast<double>(n)))), 5, 40);
  const Ticks bins = nice_ticks(lo, hi, target);
  const auto count = static_cast<std::size_t>(std::lround((bins.hi - bins.lo) / bins.step));
  std::vector<std::size_t> counts(std::max<std::size_t>(count, 1), 0);
  for (double v : values) {
    if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude) continue;
    const auto b = static_cast<std::size_t>(std::max(0.0, std::floor((v - bins.lo) / bins.step)));
    ++counts[std::min(b, counts.size() - 1)];
  }
  const std::size_t most = *std::max_element(counts.begin(), counts.end());
  std::string out;
  const Canvas canvas = begin_picture(out, opt, bins.lo, bins.lo + bins.step * static_cast<double>(counts.size()), 0.0,
                                      static_cast<double>(std::max<std::size_t>(most, 1)));
  const Scale &sx = canvas.sx, &sy = canvas.sy;
  put(out,
      "<path class=\"histogram\" data-count=\"{}\" data-bins=\"{}\" data-width=\"{}\" fill=\"{}\" stroke=\"{}\" "
      "stroke-width=\"1\" fill-opacity=\"0.6\" d=\"",
      n, counts.size(), bins.step, kSampleColour, kSampleColour);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] == 0) continue;
    const double a = bins.lo + bins.step * static_cast<double>(i);
    put(out, "M{},{}V{}H{}V{}Z", px(sx(a)), px(sy(0.0)), px(sy(static_cast<double>(counts[i]))), px(sx(a + bins.step)),
        px(sy(0.0)));
  }
  out += "\"/>\n</svg>\n";
  return out;
}

}  // namespace traj::io
