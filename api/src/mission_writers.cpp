// The mission writers (docs/missions.md section 4): MOOS-IvP .bhv + uTimerScript, QGC .plan, QGC WPL
// 110, set-point CSV. Each states its datum and sign convention and carries the planned times: comments
// in MOOS, a "heave" object in the .plan, and, when asked (comments = true), '#' lines in the WPL list and
// the CSV, whose usual readers (QGroundControl, a CSV header) refuse any extra line.
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "heave/api/json_writer.hpp"
#include "heave/api/reader.hpp"
#include "mission_io.hpp"

namespace heave::api::missions {
namespace {

std::string leg_line(std::size_t i, const PlannedLeg& l, const char* prefix) {
  std::string s = std::string(prefix) + "leg " + std::to_string(i + 1) + ": " + text_number(l.start_depth) + " m -> " +
                  text_number(l.target_depth) + " m, starts " + text_number(l.start_time) + " s, arrives " +
                  text_number(l.arrival_time) + " s, holds " + text_number(l.dwell) + " s, ends " +
                  text_number(l.end_time) + " s";
  if (l.max_speed) s += ", speed limit " + text_number(*l.max_speed) + " m/s";
  return s + "\n";
}

// MAVLink: the items of the mission, in order, as (command, frame, params[7]).
struct Item {
  int command;
  int frame;
  double param[7];
  int leg;  // the leg the item belongs to (-1: none)
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per leg: a DO_CHANGE_SPEED pair (climb and descent speed) when its limit differs from the previous
// leg's; a NAV_WAYPOINT at -depth holding the dwell, or at the surface NAV_LAND and a NAV_DELAY for the
// dwell (ArduSub reads altitude 0 on a waypoint as "keep the current depth").
std::vector<Item> mavlink_items(const PlannedMission& m) {
  std::vector<Item> out;
  std::optional<double> speed;
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const PlannedLeg& l = m.legs[i];
    const int leg = static_cast<int>(i);
    if (l.max_speed != speed) {
      const double v = l.max_speed ? *l.max_speed : -2.0;  // -2: back to the default speed
      out.push_back({178, 2, {2, v, -1, 0, 0, 0, 0}, leg});
      out.push_back({178, 2, {3, v, -1, 0, 0, 0, 0}, leg});
      speed = l.max_speed;
    }
    const LatLon p = l.horizontal.value_or(LatLon{});
    if (l.target_depth == 0) {
      out.push_back({21, 3, {0, 0, 0, kNaN, p.latitude_deg, p.longitude_deg, 0}, leg});
      if (l.dwell > 0) out.push_back({93, 2, {l.dwell, -1, -1, -1, 0, 0, 0}, leg});
    } else {
      out.push_back({16, 3, {l.dwell, 0, 0, kNaN, p.latitude_deg, p.longitude_deg, -l.target_depth}, leg});
    }
  }
  return out;
}

// The '#' lines of a WPL or CSV export with comments: the datum, the sign convention, the vehicle
// and duration, and each leg's planned times (with `item`, the WPL line index of its NAV item).
std::string comment_lines(const PlannedMission& m, const char* what, const char* datum, const char* sign,
                          const std::vector<long long>& item) {
  std::string s = std::string("# heave export: ") + what + "\n# datum: " + datum + "\n# sign: " + sign + "\n";
  s += "# planned by heave for " + m.vehicle + ": " + std::to_string(m.legs.size()) + " legs, " +
       text_number(m.duration) + " s\n";
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    std::string line = leg_line(i, m.legs[i], "# ");
    if (!item.empty()) {
      line.pop_back();
      line += ", item " + std::to_string(item[i]) + "\n";
    }
    s += line;
  }
  return s;
}

}  // namespace

std::string write_moos(const PlannedMission& m, const ExportOptions& o) {
  std::string s;
  s += "// heave export: MOOS-IvP. Datum: the sea surface; depths in metres, positive down (NAV_DEPTH, "
       "DESIRED_DEPTH).\n";
  s += "// Planned by heave for " + m.vehicle + ": " + std::to_string(m.legs.size()) + " legs, " +
       text_number(m.duration) + " s.\n";
  s += "// Times are from the start of the sequence, with the vehicle arriving at each depth at rest.\n";
  for (std::size_t i = 0; i < m.legs.size(); ++i) s += leg_line(i, m.legs[i], "// ");
  if (o.moos_part != "timer") {
    s += "\n// ---- BHV_GoToDepth, for the pHelmIvP .bhv file: each pair is depth,hold time at that depth ----\n";
    s += "Behavior = BHV_GoToDepth\n{\n";
    s += "  name          = heave_depth_schedule\n";
    s += "  pwt           = 100\n";
    s += "  depth         = ";
    for (std::size_t i = 0; i < m.legs.size(); ++i) {
      if (i > 0) s += ':';  // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "x" + string
      s += text_number(m.legs[i].target_depth);
      s += ',';
      s += text_number(m.legs[i].dwell);
    }
    s += "\n  repeat        = 0\n";
    s += "  capture_delta = " + text_number(o.capture_delta_m) + "\n}\n";
  }
  if (o.moos_part != "bhv") {
    s += "\n// ---- uTimerScript, for the .moos file: the planned depth as DESIRED_DEPTH set-points at " +
         text_number(o.rate_hz) + " Hz ----\n";
    s +=
        "// time = seconds since the script starts (unpause it when the dive begins); the depth helm behaviours must\n";
    s += "// not publish DESIRED_DEPTH at the same time.\n";
    s += "ProcessConfig = uTimerScript\n{\n";
    const std::string tick = text_number(std::max(4.0, std::ceil(o.rate_hz)));
    s += "  AppTick     = " + tick + "\n  CommsTick   = " + tick + "\n";
    s += "  script_name = heave_depth_reference\n  paused      = false\n  reset_max   = 0\n";
    for (const Sample& p : m.setpoints) {
      s += "  event = var=DESIRED_DEPTH, val=" + text_number(p.depth) + ", time=" + text_number(p.time) + "\n";
    }
    s += "}\n";
  }
  return s;
}

std::string write_qgc_plan(const PlannedMission& m, const ExportOptions& o) {
  using ojson = nlohmann::ordered_json;
  const auto number = [](double v) { return std::isnan(v) ? ojson(nullptr) : ojson(v); };
  ojson items = ojson::array();
  const std::vector<Item> list = mavlink_items(m);
  std::vector<long long> leg_item(m.legs.size(), 0);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Item& it = list[i];
    ojson params = ojson::array();
    for (const double p : it.param) params.push_back(number(p));
    ojson item = ojson::object();
    const bool nav = it.frame == 3;
    if (nav) {
      item["AMSLAltAboveTerrain"] = nullptr;
      item["Altitude"] = it.param[6];
      item["AltitudeMode"] = 1;
      leg_item[static_cast<std::size_t>(it.leg)] = static_cast<long long>(i);
    }
    item["autoContinue"] = true;
    item["command"] = it.command;
    item["doJumpId"] = i + 1;
    item["frame"] = it.frame;
    item["params"] = params;
    item["type"] = "SimpleItem";
    items.push_back(item);
  }
  ojson legs = ojson::array();
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const PlannedLeg& l = m.legs[i];
    ojson leg = {{"item", leg_item[i]},     {"target_depth_m", l.target_depth}, {"dwell_s", l.dwell},
                 {"start_s", l.start_time}, {"arrival_s", l.arrival_time},      {"end_s", l.end_time}};
    if (l.max_speed) leg["max_speed_m_s"] = *l.max_speed;
    legs.push_back(leg);
  }
  ojson doc = {
      {"fileType", "Plan"},
      {"geoFence", {{"circles", ojson::array()}, {"polygons", ojson::array()}, {"version", 2}}},
      {"groundStation", "heave"},
      {"heave",
       {{"datum", "the home position, at the water's surface (ArduSub): depth 0"},
        {"sign_convention", "MAVLink altitude is positive up: altitude = -depth, frame 3 (relative to home)"},
        {"vehicle", m.vehicle},
        {"duration_s", m.duration},
        {"legs", legs}}},
      {"mission",
       {{"cruiseSpeed", 1},
        {"firmwareType", 3},
        {"globalPlanAltitudeMode", 1},
        {"hoverSpeed", 1},
        {"items", items},
        {"plannedHomePosition", {o.home.latitude_deg, o.home.longitude_deg, 0}},
        {"vehicleType", 12},
        {"version", 2}}},
      {"rallyPoints", {{"points", ojson::array()}, {"version", 2}}},
      {"version", 1},
  };
  return doc.dump(4) + "\n";
}

std::string write_qgc_wpl(const PlannedMission& m, const ExportOptions& o) {
  // QGroundControl refuses any line that is not 12 tab-separated fields: '#' lines only when asked.
  std::string s = "QGC WPL 110\n";
  const auto row = [&](std::size_t index, int current, int frame, int command, const double* p, int autocontinue) {
    s += std::to_string(index);
    for (const int v : {current, frame, command}) {
      s += '\t';
      s += std::to_string(v);
    }
    for (int k = 0; k < 7; ++k) {
      s += '\t';
      s += std::isnan(p[k]) ? std::string("0") : text_number(p[k]);
    }
    s += '\t';
    s += std::to_string(autocontinue);
    s += '\n';
  };
  const std::vector<Item> list = mavlink_items(m);
  if (o.comments) {  // after the version line, which every reader wants first
    std::vector<long long> item(m.legs.size(), 0);
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (list[i].frame == 3) item[static_cast<std::size_t>(list[i].leg)] = static_cast<long long>(i) + 1;
    }
    s += comment_lines(m, "QGC WPL 110 for ArduSub (pymavlink/MAVProxy skip '#' lines; QGroundControl refuses them)",
                       "the home position, at the water's surface (ArduSub): depth 0",
                       "altitude = -depth [m], frame 3 (relative to home); MAVLink altitude is positive up", item);
  }
  const double home[7] = {0, 0, 0, 0, o.home.latitude_deg, o.home.longitude_deg, 0};
  row(0, 1, 0, 16, home, 1);
  for (std::size_t i = 0; i < list.size(); ++i) row(i + 1, 0, list[i].frame, list[i].command, list[i].param, 1);
  return s;
}

std::string write_setpoint_csv(const PlannedMission& m, const ExportOptions& o) {
  std::string s;
  if (o.comments) {
    s = comment_lines(
        m, "set-points (the header line follows these '#' lines)",
        "depth 0 is the request's depth 0 (the surface when the request's depths are from it)",
        "depth_m positive down; velocity_m_s, acceleration_m_s2 and thrust_n (the model's u) positive downward", {});
  }
  s += "time_s,depth_m,velocity_m_s,acceleration_m_s2,thrust_n\n";
  s.reserve(m.setpoints.size() * 64);
  for (const Sample& p : m.setpoints) {
    bool first = true;
    for (const double v : {p.time, p.depth, p.velocity, p.acceleration, p.thrust}) {
      if (!first) s += ',';
      first = false;
      s += format_exact(v + 0.0);  // + 0.0: -0 is written 0
    }
    s += '\n';
  }
  return s;
}

}  // namespace heave::api::missions
