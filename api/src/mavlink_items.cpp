// The ArduSub reading of MAVLink mission items, shared by the .plan and QGC WPL readers
// (docs/missions.md section 3). ArduSub (ArduSub/commands_logic.cpp, Sub::start_command) runs an item
// only in the frame "relative to home", with home at the water's surface, and refuses a positive
// altitude; a NAV item's altitude of exactly 0 keeps the current depth. So, per item:
//   NAV_WAYPOINT 16, NAV_SPLINE_WAYPOINT 82   leg to depth -alt, dwell param1 (the hold at the waypoint)
//   NAV_LOITER_TIME 19                        leg to -alt, dwell param1
//   NAV_LOITER_TURNS 18                       leg to -alt, dwell 0 (the turns take a time the file lacks)
//   NAV_LOITER_UNLIM 17                       leg to -alt, dwell 0; it never ends: later items are skipped
//   NAV_LAND 21, NAV_RETURN_TO_LAUNCH 20      leg to the surface (depth 0): ArduSub surfaces there
//   NAV_DELAY 93 (param1 >= 0)                adds param1 to the dwell of the previous leg
//   DO_CHANGE_SPEED 178                       param2 > 0 sets max_speed_m_s of the following legs;
//                                             -2 returns to no limit; -1 (no change) and 0 change nothing
// Everything else is skipped with its reason. Frames 3 and 6 (MAV_FRAME_GLOBAL_RELATIVE_ALT[_INT]) are
// read; a NAV item in another frame is skipped, as ArduSub refuses it ("BAD NAV AltFrame").
#include <cmath>
#include <string>

#include "heave/api/reader.hpp"
#include "heave/limits.hpp"
#include "mission_io.hpp"

namespace heave::api::missions {
namespace {

std::string command_name(long long c) {
  switch (c) {
    case 16: return "MAV_CMD_NAV_WAYPOINT (16)";
    case 17: return "MAV_CMD_NAV_LOITER_UNLIM (17)";
    case 18: return "MAV_CMD_NAV_LOITER_TURNS (18)";
    case 19: return "MAV_CMD_NAV_LOITER_TIME (19)";
    case 20: return "MAV_CMD_NAV_RETURN_TO_LAUNCH (20)";
    case 21: return "MAV_CMD_NAV_LAND (21)";
    case 22: return "MAV_CMD_NAV_TAKEOFF (22)";
    case 82: return "MAV_CMD_NAV_SPLINE_WAYPOINT (82)";
    case 93: return "MAV_CMD_NAV_DELAY (93)";
    case 112: return "MAV_CMD_CONDITION_DELAY (112)";
    case 115: return "MAV_CMD_CONDITION_YAW (115)";
    case 177: return "MAV_CMD_DO_JUMP (177)";
    case 178: return "MAV_CMD_DO_CHANGE_SPEED (178)";
    case 179: return "MAV_CMD_DO_SET_HOME (179)";
    case 201: return "MAV_CMD_DO_SET_ROI (201)";
    case 205: return "MAV_CMD_DO_MOUNT_CONTROL (205)";
    case 211: return "MAV_CMD_DO_GRIPPER (211)";
    default: return "MAV_CMD " + std::to_string(c);
  }
}

bool relative_frame(long long f) { return f == 3 || f == 6; }

// A hold or delay [s] from a param: NaN (null in a .plan) is none.
std::optional<Problem> read_seconds(const MavlinkItem& it, int param, double& out) {
  const double v = it.param[param];
  out = std::isnan(v) ? 0.0 : v;
  if (out < 0 || out > kValidRange.duration) {
    return invalid_mission(it.at,
                           command_name(it.command) + ": param" + std::to_string(param + 1) + " " + format_number(v) +
                               " s must be between 0 and " + format_number(kValidRange.duration) + " s",
                           InputCode::Range);
  }
  return std::nullopt;
}

}  // namespace

std::optional<Problem> read_mavlink_items(std::span<const MavlinkItem> items, ImportedMission& m) {
  std::optional<double> speed;
  std::optional<Place> unlimited;  // the NAV_LOITER_UNLIM that ends the mission
  for (const MavlinkItem& it : items) {
    const std::string what = command_name(it.command);
    if (unlimited) {
      m.skipped.push_back({it.at, what, "after the NAV_LOITER_UNLIM of " + unlimited->field() + ", which never ends"});
      continue;
    }
    const long long c = it.command;
    const bool depth_nav = c == 16 || c == 17 || c == 18 || c == 19 || c == 82;
    if (depth_nav || c == 20 || c == 21) {
      if (depth_nav && !relative_frame(it.frame)) {
        m.skipped.push_back({it.at, what,
                             "frame " + std::to_string(it.frame) +
                                 ": ArduSub runs navigation items only in frame 3 or 6 (altitude relative to "
                                 "home, at the surface) and refuses this one"});
        continue;
      }
      const double alt = it.param[6];
      const LatLon where{std::isnan(it.param[4]) ? 0.0 : it.param[4], std::isnan(it.param[5]) ? 0.0 : it.param[5]};
      double target = 0;
      if (depth_nav) {
        if (std::isnan(alt))
          return invalid_mission(it.at, what + ": the altitude is missing (null)", InputCode::Required);
        if (alt > 0) {
          m.skipped.push_back({it.at, what,
                               "altitude " + format_number(alt) +
                                   " m is above the surface: ArduSub refuses a positive altitude (BAD NAV ALT)"});
          continue;
        }
        if (alt == 0) {
          double hold = 0;
          if (c != 18) {
            if (auto e = read_seconds(it, 0, hold)) return e;
          }
          if (m.legs.empty()) {
            m.skipped.push_back(
                {it.at, what, "altitude 0: ArduSub keeps the vehicle's current depth, which the file does not give"});
          } else {
            m.legs.back().dwell += hold;
            m.applied.push_back({it.at, what,
                                 "altitude 0 keeps the depth of leg " + std::to_string(m.legs.size()) +
                                     "; its hold of " + format_number(hold) + " s is added to that leg's dwell"});
          }
          continue;
        }
        target = -alt;
        if (target > kValidRange.depth) {
          return invalid_mission(it.at,
                                 what + ": altitude " + format_number(alt) + " m is deeper than heave's range of " +
                                     format_number(kValidRange.depth) + " m",
                                 InputCode::Range);
        }
      }
      ImportedLeg leg;
      leg.target_depth = target;
      leg.from = it.at;
      leg.max_speed = speed;
      leg.horizontal = where;
      if (c == 16 || c == 82 || c == 19) {
        if (auto e = read_seconds(it, 0, leg.dwell)) return e;
      }
      if (m.legs.size() >= static_cast<std::size_t>(kValidRange.max_legs)) {
        return invalid_mission(
            it.at,
            "more than " + std::to_string(kValidRange.max_legs) + " depth changes, the limit of a schedule's legs",
            InputCode::TooManyLegs);
      }
      m.legs.push_back(leg);
      if (c == 18) {
        const double p1 = std::isnan(it.param[0]) ? 0.0 : it.param[0];
        m.notes.push_back({it.at, what,
                           "imported with dwell 0: ArduSub circles " + format_number(std::fmod(std::floor(p1), 256.0)) +
                               " turn(s) at this depth (the low byte of param1), for a time the file does not give"});
      } else if (c == 17) {
        unlimited = it.at;
        m.notes.push_back(
            {it.at, what, "imported with dwell 0: the vehicle loiters here until the mission is changed"});
      } else if (c == 20 || c == 21) {
        m.notes.push_back({it.at, what,
                           c == 21 ? "ArduSub surfaces (depth 0) at this position"
                                   : "ArduSub returns to home, at the surface (depth 0)"});
      }
    } else if (c == 93) {
      double delay = 0;
      if (std::isnan(it.param[0]) || it.param[0] < 0) {
        m.skipped.push_back({it.at, what, "a delay until a time of day (param1 -1), which heave cannot place"});
        continue;
      }
      if (auto e = read_seconds(it, 0, delay)) return e;
      if (m.legs.empty()) {
        m.skipped.push_back({it.at, what, "a delay before any depth change: the start state is the request's"});
      } else {
        m.legs.back().dwell += delay;
        m.applied.push_back(
            {it.at, what, "adds " + format_number(delay) + " s to the dwell of leg " + std::to_string(m.legs.size())});
      }
    } else if (c == 178) {
      const double v = it.param[1];
      if (std::isnan(v) || v == -1 || v == 0) {
        m.skipped.push_back(
            {it.at, what, "speed " + (std::isnan(v) ? std::string("null") : format_number(v)) + ": no change"});
      } else if (v == -2) {
        speed.reset();
        m.applied.push_back(
            {it.at, what, "speed -2: back to the vehicle's default, no speed limit on the following legs"});
      } else if (v > 0 && v <= kValidRange.velocity) {
        speed = v;
        m.applied.push_back({it.at, what,
                             "max_speed_m_s " + format_number(v) + " on the following legs (speed type " +
                                 format_number(it.param[0]) + "; heave has one limit on the heave speed, both ways)"});
      } else {
        return invalid_mission(it.at,
                               what + ": speed (param2) " + format_number(v) + " m/s must be above 0 and at most " +
                                   format_number(kValidRange.velocity) + " m/s, or -1 / -2",
                               InputCode::Range);
      }
    } else if (c == 22) {
      m.skipped.push_back({it.at, what, "ArduSub does not run a takeoff"});
    } else {
      m.skipped.push_back({it.at, what, "not a depth change"});
    }
  }
  return std::nullopt;
}

}  // namespace heave::api::missions
