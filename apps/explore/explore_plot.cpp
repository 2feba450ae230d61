#include "apps/explore/explore_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace hero::explore {
namespace {

constexpr double kWidth = 1000.0;     // px
constexpr double kMapHeight = 560.0;  // px, the top view's box at most
constexpr double kMargin = 40.0;      // px
constexpr double kLane = 26.0;        // px, one timeline lane

struct Colour {
  const char* key;
  const char* rgb;
};
// The tree's actions and the services, each a colour of its own.
constexpr Colour kActionColours[] = {
    {"ExploreGlobal", "#1f77b4"}, {"ReturnHome", "#17becf"},     {"NavigateTo", "#9edae5"},
    {"Takeoff", "#2ca02c"},       {"WallFollow", "#ff7f0e"},     {"Hover", "#ffbb78"},
    {"AltitudeHold", "#bcbd22"},  {"AttitudeLand", "#d62728"},   {"OpenLoopLand", "#8c564b"},
    {"Sleep", "#7f7f7f"},         {"WaitForQuality", "#c7c7c7"}, {"WaitLanded", "#e377c2"},
};
constexpr Colour kServiceColours[] = {
    {"Global", "#1f77b4"},   {"Local", "#ff7f0e"},        {"ZHold", "#bcbd22"},
    {"Attitude", "#d62728"}, {"OpenLoopLand", "#8c564b"},
};

const char* colourOf(const std::string& key, const Colour* begin, const Colour* end) {
  for (const Colour* c = begin; c != end; ++c) {
    if (key == c->key) return c->rgb;
  }
  return "#000000";
}
const char* actionColour(const std::string& a) {
  return colourOf(a, std::begin(kActionColours), std::end(kActionColours));
}
const char* serviceColour(const std::string& s) {
  return colourOf(s, std::begin(kServiceColours), std::end(kServiceColours));
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// XML text: the five characters that need escaping.
std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Mission-frame metres to top-view pixels (x right, y up on the page).
struct TopView {
  double min_x = 0.0, max_y = 0.0, scale = 1.0, left = kMargin, top = kMargin;
  double px(double x) const { return left + (x - min_x) * scale; }
  double py(double y) const { return top + (max_y - y) * scale; }
};

// Consecutive rows with the same key as one run [first, last].
template <typename Key>
std::vector<std::pair<std::size_t, std::size_t>> runsOf(const std::vector<ExploreRow>& rows,
                                                        Key key) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!runs.empty() && key(rows[runs.back().second]) == key(rows[i])) {
      runs.back().second = i;
    } else {
      runs.emplace_back(i, i);
    }
  }
  return runs;
}

}  // namespace

std::string reportSvg(const ExploreMission& mission, const ExploreResult& r) {
  // The top view's extent: the paths, with the walls seen within 6 m of them.
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
  double min_y = min_x, max_y = -min_x;
  const auto grow = [&](double x, double y, double margin) {
    min_x = std::min(min_x, x - margin);
    max_x = std::max(max_x, x + margin);
    min_y = std::min(min_y, y - margin);
    max_y = std::max(max_y, y + margin);
  };
  for (const ExploreRow& row : r.rows) grow(row.p_true.x(), row.p_true.y(), 6.0);
  if (r.rows.empty()) grow(0.0, 0.0, 6.0);
  const double range_x = std::max(max_x - min_x, 1.0), range_y = std::max(max_y - min_y, 1.0);
  TopView view;
  view.min_x = min_x;
  view.max_y = max_y;
  view.scale = std::min((kWidth - 2.0 * kMargin) / range_x, kMapHeight / range_y);
  const double map_bottom = view.top + range_y * view.scale;
  const double timeline_top = map_bottom + 70.0;
  const double height = timeline_top + 3.0 * (kLane + 18.0) + 90.0;

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(kWidth) << "\" height=\""
      << num(height) << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << num(kMargin) << "\" y=\"24\" font-size=\"16\">"
      << escaped(mission.sim.name) << ": tree " << escaped(r.tree_status) << ", "
      << num(r.sim_time_s) << " s, "
      << (r.crashed  ? "CRASHED"
          : r.landed ? "landed"
                     : "in the air")
      << ", map " << num(r.map_free_m3) << " m\u00b3 free, flown " << num(r.path_length_m)
      << " m</text>\n";

  // Walls: the map's occupied columns.
  svg << "<g id=\"walls\" fill=\"#999999\">\n";
  const double dot = std::clamp(0.4 * view.scale, 1.0, 3.0);
  for (const Eigen::Vector2f& p : r.map_occupied_xy) {
    if (p.x() < min_x || p.x() > max_x || p.y() < min_y || p.y() > max_y) continue;
    svg << "<rect x=\"" << num(view.px(p.x()) - 0.5 * dot) << "\" y=\""
        << num(view.py(p.y()) - 0.5 * dot) << "\" width=\"" << num(dot) << "\" height=\""
        << num(dot) << "\"/>\n";
  }
  svg << "</g>\n";

  // The estimated path (dashed), then the true path by action.
  svg << "<polyline id=\"estimate\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1\" "
         "stroke-dasharray=\"4,3\" points=\"";
  for (std::size_t i = 0; i < r.rows.size(); i += 5) {
    if (!r.rows[i].est_valid) continue;
    svg << num(view.px(r.rows[i].p_est.x())) << "," << num(view.py(r.rows[i].p_est.y())) << " ";
  }
  svg << "\"/>\n";
  std::set<std::string> actions_drawn;
  for (const auto& [first, last] :
       runsOf(r.rows, [](const ExploreRow& row) { return row.action; })) {
    const std::string& action = r.rows[first].action;
    actions_drawn.insert(action);
    svg << "<polyline class=\"path\" data-action=\"" << escaped(action)
        << "\" fill=\"none\" stroke-width=\"2.5\" stroke=\"" << actionColour(action)
        << "\" points=\"";
    const std::size_t end = std::min(last + 1, r.rows.size() - 1);
    for (std::size_t i = first; i <= end; ++i) {
      svg << num(view.px(r.rows[i].p_true.x())) << "," << num(view.py(r.rows[i].p_true.y())) << " ";
    }
    svg << "\"/>\n";
  }
  // The start, the touchdowns, a crash (world to mission frame: the first row is the start).
  svg << "<circle cx=\"" << num(view.px(0.0)) << "\" cy=\"" << num(view.py(0.0))
      << "\" r=\"6\" fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"2\"><title>start</title>"
      << "</circle>\n";
  const double c = std::cos(mission.sim.start_yaw_rad), s = std::sin(mission.sim.start_yaw_rad);
  const auto toMission = [&](const Eigen::Vector3d& p_world) {
    const double dx = p_world.x() - mission.sim.start_x_m, dy = p_world.y() - mission.sim.start_y_m;
    return Eigen::Vector2d(c * dx + s * dy, -s * dx + c * dy);
  };
  for (const sim::Touchdown& t : r.touchdowns) {
    const Eigen::Vector2d p = toMission(t.p_world);
    svg << "<path class=\"touchdown\" d=\"M" << num(view.px(p.x()) - 5) << " "
        << num(view.py(p.y()) - 5) << " l10 10 m0 -10 l-10 10\" stroke=\"#d62728\" "
        << "stroke-width=\"2\"><title>touchdown " << num(static_cast<double>(t.stamp_us) * 1e-6)
        << " s</title></path>\n";
  }
  if (r.crash) {
    const Eigen::Vector2d p = toMission(r.crash->p_world);
    svg << "<circle id=\"crash\" cx=\"" << num(view.px(p.x())) << "\" cy=\"" << num(view.py(p.y()))
        << "\" r=\"10\" fill=\"#d62728\"><title>crash</title></circle>\n";
  }
  // Scale bar: 10 m.
  svg << "<line x1=\"" << num(kMargin) << "\" y1=\"" << num(map_bottom + 20) << "\" x2=\""
      << num(kMargin + 10.0 * view.scale) << "\" y2=\"" << num(map_bottom + 20)
      << "\" stroke=\"black\" stroke-width=\"2\"/><text x=\"" << num(kMargin) << "\" y=\""
      << num(map_bottom + 36) << "\">10 m (top view, mission frame)</text>\n";

  // Timeline: best service, running action, dust.
  const double t_end = std::max(r.sim_time_s, 1.0);
  const double lane_w = kWidth - 2.0 * kMargin - 90.0;
  const double lane_x = kMargin + 90.0;
  const auto tx = [&](double t) { return lane_x + t / t_end * lane_w; };
  const auto lane = [&](int k) { return timeline_top + k * (kLane + 18.0); };
  const char* names[] = {"best service", "action", "dust"};
  for (int k = 0; k < 3; ++k) {
    svg << "<text x=\"" << num(kMargin) << "\" y=\"" << num(lane(k) + 17) << "\">" << names[k]
        << "</text>\n";
  }
  // One lane of bars, a bar per run of equal values; returns the values drawn.
  const auto bars = [&](int k, auto key, auto colour) {
    std::set<std::string> drawn;
    for (const auto& [first, last] : runsOf(r.rows, key)) {
      const std::string value = key(r.rows[first]);
      if (value.empty()) continue;
      drawn.insert(value);
      const double x0 = tx(r.rows[first].t_s);
      const double x1 = tx(last + 1 < r.rows.size() ? r.rows[last + 1].t_s : r.rows[last].t_s);
      svg << "<rect x=\"" << num(x0) << "\" y=\"" << num(lane(k)) << "\" width=\""
          << num(std::max(x1 - x0, 0.5)) << "\" height=\"" << num(kLane) << "\" fill=\""
          << colour(value) << "\"><title>" << escaped(value) << " " << num(r.rows[first].t_s) << "-"
          << num(r.rows[last].t_s) << " s</title></rect>\n";
    }
    return drawn;
  };
  const std::set<std::string> services_drawn = bars(
      0, [](const ExploreRow& row) { return row.best_service; }, serviceColour);
  bars(
      1, [](const ExploreRow& row) { return row.action; }, actionColour);
  svg << "<polyline id=\"dust\" fill=\"none\" stroke=\"#8c564b\" points=\"";
  for (std::size_t i = 0; i < r.rows.size(); i += 5) {
    svg << num(tx(r.rows[i].t_s)) << "," << num(lane(2) + kLane * (1.0 - r.rows[i].dust_density))
        << " ";
  }
  svg << "\"/>\n";
  for (double t = 0.0; t <= t_end; t += 20.0) {
    svg << "<text x=\"" << num(tx(t)) << "\" y=\"" << num(lane(3) + 2) << "\">" << num(t)
        << " s</text>\n";
  }

  // Legend: the colours drawn.
  double lx = kMargin;
  double ly = lane(3) + 30.0;
  const auto legend = [&](const std::string& label, const char* rgb) {
    if (lx > kWidth - 160.0) {  // next line
      lx = kMargin;
      ly += 20.0;
    }
    svg << "<rect x=\"" << num(lx) << "\" y=\"" << num(ly - 10) << "\" width=\"12\" height=\"12\""
        << " fill=\"" << rgb << "\"/><text x=\"" << num(lx + 16) << "\" y=\"" << num(ly) << "\">"
        << escaped(label) << "</text>\n";
    lx += 24.0 + 7.0 * static_cast<double>(label.size());
  };
  for (const std::string& a : actions_drawn) {
    if (!a.empty()) legend(a, actionColour(a));
  }
  lx += 20.0;
  for (const std::string& sname : services_drawn)
    legend(sname + " (service)", serviceColour(sname));
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace hero::explore
