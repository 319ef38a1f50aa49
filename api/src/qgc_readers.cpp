// QGroundControl mission files: the JSON .plan (docs.qgroundcontrol.com, "Plan File Format") and the
// text QGC WPL 110 list (mavlink.io/en/file_formats). Both give MAVLink items, read the ArduSub way by
// read_mavlink_items(); this file only takes them out of their containers.
#include <cmath>

#include "heave/api/limits.hpp"
#include "heave/api/reader.hpp"
#include "mission_io.hpp"

namespace heave::api::missions {
namespace {

const char* const kDatum = "the home position, which ArduSub keeps at the water's surface: depth 0";
const char* const kSign = "MAVLink altitude is positive up: depth = -altitude (frames 3 and 6, relative to home)";

ImportedMission qgc_mission(std::string format) {
  ImportedMission m;
  m.format = std::move(format);
  m.datum = kDatum;
  m.sign_convention = kSign;
  return m;
}

std::optional<Problem> no_legs(const ImportedMission& m, std::size_t items) {
  if (!m.legs.empty()) return std::nullopt;
  std::vector<FieldError> errors{
      {"", "no item changes depth (" + std::to_string(items) + " items)", InputCode::NoDepthChange}};
  for (const ItemNote& s : m.skipped) errors.push_back({s.at.field(), s.item + ": " + s.text, InputCode::Skipped});
  return invalid_mission(std::move(errors));
}

// A number of a .plan item: a JSON number, or null (QGC writes NaN as null).
std::optional<double> plan_number(const Json& v) {
  if (v.is_null()) return std::nan("");
  if (!v.is_number()) return std::nullopt;
  return v.get<double>();
}

}  // namespace

ImportResult read_qgc_plan(std::string_view text) {
  Parsed parsed = parse_request(text);
  if (parsed.problem) return *parsed.problem;  // 400 malformed-json, or 422 a top level that is no object
  const Json& doc = parsed.doc;
  const Place root{0, 0, "/fileType"};
  if (!doc.contains("fileType") || doc["fileType"] != "Plan") {
    return invalid_mission(root, "a QGroundControl plan has \"fileType\": \"Plan\"",
                           doc.contains("fileType") ? InputCode::Choice : InputCode::Required);
  }
  if (!doc.contains("mission") || !doc["mission"].is_object()) {
    return invalid_mission(Place{0, 0, "/mission"}, "the plan has no mission object", InputCode::Required);
  }
  const Json& mission = doc["mission"];
  if (!mission.contains("items") || !mission["items"].is_array()) {
    return invalid_mission(Place{0, 0, "/mission/items"}, "the mission has no items array", InputCode::Required);
  }
  const Json& items = mission["items"];
  if (items.empty())
    return invalid_mission(Place{0, 0, "/mission/items"}, "the mission has no items", InputCode::NoDepthChange);
  if (items.size() > kMaxMissionItems) {
    return invalid_mission(Place{0, 0, "/mission/items"},
                           "more than " + std::to_string(kMaxMissionItems) +
                               " items, the limit of a mission file (got " + std::to_string(items.size()) + ")",
                           InputCode::TooManyItems);
  }
  ImportedMission m = qgc_mission("qgc-plan");
  if (mission.contains("plannedHomePosition")) {
    const Json& h = mission["plannedHomePosition"];
    if (!h.is_array() || h.size() != 3 || !h[0].is_number() || !h[1].is_number()) {
      return invalid_mission(Place{0, 0, "/mission/plannedHomePosition"}, "must be [latitude, longitude, altitude]",
                             InputCode::Type);
    }
    m.home = LatLon{h[0].get<double>(), h[1].get<double>()};
    if (h[2].is_number()) m.home_altitude_m = h[2].get<double>();
  }
  for (const char* key : {"firmwareType", "vehicleType"}) {
    if (mission.contains(key) && mission[key].is_number_integer())
      m.source.push_back({key, mission[key].get<long long>()});
  }
  if (doc.contains("groundStation") && doc["groundStation"].is_string()) {
    m.source.push_back({"ground_station", doc["groundStation"].get<std::string>().substr(0, 64)});
  }
  m.source.push_back({"items", static_cast<long long>(items.size())});

  std::vector<MavlinkItem> list;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string ptr = json_pointer("/mission/items", i);
    const Json& item = items[i];
    const Place at{i, 0, ptr};
    if (!item.is_object()) return invalid_mission(at, "a mission item must be an object", InputCode::Type);
    const std::string type = item.contains("type") && item["type"].is_string() ? item["type"].get<std::string>() : "";
    if (type == "ComplexItem") {
      const std::string kind = item.contains("complexItemType") && item["complexItemType"].is_string()
                                   ? item["complexItemType"].get<std::string>().substr(0, 64)
                                   : "unknown";
      m.skipped.push_back(
          {at, "ComplexItem " + kind,
           "QGroundControl generates its waypoints when it uploads the plan; the file holds only their pattern"});
      continue;
    }
    if (type != "SimpleItem")
      return invalid_mission(Place{i, 0, ptr + "/type"}, "must be \"SimpleItem\" or \"ComplexItem\"",
                             InputCode::Choice);
    MavlinkItem mi;
    mi.at = at;
    for (const char* key : {"command", "frame"}) {
      if (!item.contains(key) || !item[key].is_number_integer()) {
        return invalid_mission(Place{i, 0, ptr + "/" + key}, std::string(key) + " must be an integer",
                               item.contains(key) ? InputCode::Type : InputCode::Required);
      }
    }
    mi.command = item["command"].get<long long>();
    mi.frame = item["frame"].get<long long>();
    if (!item.contains("params") || !item["params"].is_array())
      return invalid_mission(Place{i, 0, ptr + "/params"}, "params must be an array", InputCode::Required);
    const Json& params = item["params"];
    // Version 2 items carry all seven params; older ones four params and a "coordinate" [lat, lon, alt].
    const bool coordinate = item.contains("coordinate");
    const std::size_t want = coordinate ? 4 : 7;
    if (params.size() != want) {
      return invalid_mission(Place{i, 0, ptr + "/params"},
                             "must hold " + std::to_string(want) + " values" +
                                 (coordinate ? " beside a coordinate" : "") + " (got " + std::to_string(params.size()) +
                                 ")",
                             InputCode::Size);
    }
    for (std::size_t k = 0; k < want; ++k) {
      const auto v = plan_number(params[k]);
      if (!v)
        return invalid_mission(Place{i, 0, json_pointer(ptr + "/params", k)}, "must be a number or null",
                               InputCode::Type);
      mi.param[k] = *v;
    }
    if (coordinate) {
      const Json& c = item["coordinate"];
      if (!c.is_array() || c.size() != 3)
        return invalid_mission(Place{i, 0, ptr + "/coordinate"}, "must be [latitude, longitude, altitude]",
                               InputCode::Type);
      for (std::size_t k = 0; k < 3; ++k) {
        const auto v = plan_number(c[k]);
        if (!v)
          return invalid_mission(Place{i, 0, json_pointer(ptr + "/coordinate", k)}, "must be a number",
                                 InputCode::Type);
        mi.param[4 + k] = *v;
      }
    }
    list.push_back(mi);
  }
  if (auto e = read_mavlink_items(list, m)) return *e;
  if (auto e = no_legs(m, items.size())) return *e;
  return m;
}

ImportResult read_qgc_wpl(std::string_view text) {
  auto split = split_lines(text);
  if (auto* p = std::get_if<Problem>(&split)) return *p;
  const std::vector<std::string_view>& lines = std::get<TextLines>(split).lines;
  const std::string_view header = lines.empty() ? std::string_view() : trim(lines[0]);
  if (!header.starts_with("QGC WPL")) {
    return invalid_mission(Place{0, 1, ""},
                           "a waypoint list starts with the line \"QGC WPL 110\" (got " + quote(header) + ")",
                           InputCode::Syntax);
  }
  if (trim(header.substr(7)) != "110") {
    return invalid_mission(
        Place{0, 1, ""},
        "only version 110 (item 0 is the home position, as QGroundControl and ArduPilot write it) is read, not " +
            quote(header),
        InputCode::Choice);
  }
  ImportedMission m = qgc_mission("qgc-wpl");
  std::vector<MavlinkItem> list;
  std::vector<long long> seen;
  std::size_t count = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string_view line = trim(lines[i]);
    const std::size_t ln = i + 1;
    if (line.empty() || line.front() == '#') continue;  // a comment, as pymavlink's mavwp reads them
    std::vector<std::string_view> f;
    // Fields are tab-separated; some writers use spaces, which are taken too.
    std::size_t pos = 0;
    while (pos < line.size()) {
      while (pos < line.size() && (line[pos] == '\t' || line[pos] == ' ')) ++pos;
      if (pos >= line.size()) break;
      std::size_t end = pos;
      while (end < line.size() && line[end] != '\t' && line[end] != ' ') ++end;
      f.push_back(line.substr(pos, end - pos));
      pos = end;
      if (f.size() > 12) break;
    }
    const Place at{count, ln, ""};
    if (f.size() != 12) {
      return invalid_mission(
          at,
          "an item has 12 fields: INDEX CURRENT FRAME COMMAND PARAM1..PARAM4 LAT LON ALT AUTOCONTINUE (got " +
              (f.size() > 12 ? std::string("more") : std::to_string(f.size())) + ")",
          InputCode::Syntax);
    }
    static const char* const names[12] = {"INDEX",  "CURRENT", "FRAME",    "COMMAND",   "PARAM1",   "PARAM2",
                                          "PARAM3", "PARAM4",  "LATITUDE", "LONGITUDE", "ALTITUDE", "AUTOCONTINUE"};
    double v[12];
    for (std::size_t k = 0; k < 12; ++k) {
      const auto n = parse_number(f[k]);
      const bool integral = k < 4 || k == 11;
      if (!n || (integral && (*n != std::floor(*n) || std::fabs(*n) > 1e9))) {
        return invalid_mission(at,
                               "field " + std::to_string(k + 1) + " (" + names[k] + ") " + quote(f[k]) + " is not " +
                                   (integral ? "an integer" : "a number"),
                               InputCode::Type);
      }
      v[k] = *n;
    }
    if (++count > kMaxMissionItems) {
      return invalid_mission(at,
                             "more than " + std::to_string(kMaxMissionItems) + " items, the limit of a mission file",
                             InputCode::TooManyItems);
    }
    const auto index = static_cast<long long>(v[0]);
    MavlinkItem mi;
    mi.at = Place{static_cast<std::size_t>(std::max(index, 0LL)), ln, ""};
    mi.frame = static_cast<long long>(v[2]);
    mi.command = static_cast<long long>(v[3]);
    for (std::size_t k = 0; k < 7; ++k) mi.param[k] = v[4 + k];
    for (const long long s : seen) {
      if (s == index) {
        m.notes.push_back({mi.at, "INDEX " + std::to_string(index),
                           "appears a second time: heave follows the order of the lines, as QGroundControl does"});
        break;
      }
    }
    seen.push_back(index);
    if (count == 1) {  // item 0: the home position
      m.home = LatLon{mi.param[4], mi.param[5]};
      m.home_altitude_m = mi.param[6];
      m.skipped.push_back(
          {mi.at, "home position", "item 0 of a QGC WPL 110 list is the home position, not a mission item"});
      continue;
    }
    list.push_back(mi);
  }
  if (count == 0) return invalid_mission(Place{0, 1, ""}, "the list has no items", InputCode::NoDepthChange);
  m.source.push_back({"items", static_cast<long long>(count)});
  if (auto e = read_mavlink_items(list, m)) return *e;
  if (auto e = no_legs(m, count)) return *e;
  return m;
}

}  // namespace heave::api::missions
