// POST /api/v1/import and `heave import`: detect the format, read the file, answer the legs.
#include <cctype>

#include "heave/api/json_writer.hpp"
#include "heave/api/limits.hpp"
#include "heave/api/missions.hpp"
#include "mission_io.hpp"

namespace heave::api {
namespace {

using namespace missions;

// The format from the content: a JSON object is a .plan, "QGC WPL" opens a waypoint list, and a
// "Behavior =" or "ProcessConfig =" line marks a MOOS file.
std::string detect(std::string_view text) {
  std::string_view t = text;
  if (t.starts_with("\xEF\xBB\xBF")) t.remove_prefix(3);
  t = trim(t);
  while (!t.empty() && (t.front() == '\n')) t = trim(t.substr(1));
  if (t.starts_with("{")) return "qgc-plan";
  if (t.starts_with("QGC WPL")) return "qgc-wpl";
  std::size_t start = 0;
  std::size_t lines = 0;
  while (start < text.size() && lines++ < kMaxMissionLines) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = trim(text.substr(start, end - start));
    const std::size_t eq = line.find('=');
    if (eq != std::string_view::npos) {
      std::string key(trim(line.substr(0, eq)));
      for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (key == "behavior" || key == "processconfig") return "moos";
    }
    start = end + 1;
  }
  return "";
}

void write_place(JsonWriter& w, const Place& p) {
  w.field("index", static_cast<long long>(p.index));
  if (p.line > 0) w.field("line", static_cast<long long>(p.line));
  if (!p.pointer.empty()) w.field("pointer", p.pointer);
}

void write_notes(JsonWriter& w, std::string_view key, std::string_view text_key, const std::vector<ItemNote>& notes) {
  w.key(key).begin_array();
  for (const ItemNote& n : notes) {
    w.begin_object();
    write_place(w, n.at);
    w.field("item", n.item).field(text_key, n.text);
    w.end_object();
  }
  w.end_array();
}

std::string import_response(const ImportedMission& m) {
  JsonWriter w;
  w.begin_object();
  w.key("legs").begin_array();
  for (const ImportedLeg& leg : m.legs) {
    w.begin_object().field("target_depth_m", leg.target_depth).field("dwell_s", leg.dwell);
    if (leg.max_speed) w.field("max_speed_m_s", *leg.max_speed);
    w.end_object();
  }
  w.end_array();
  const bool horizontal = !m.legs.empty() && m.legs.front().horizontal.has_value();
  if (horizontal) {
    w.key("horizontal").begin_array();
    for (const ImportedLeg& leg : m.legs) {
      const LatLon p = leg.horizontal.value_or(LatLon{});
      w.begin_object().field("latitude_deg", p.latitude_deg).field("longitude_deg", p.longitude_deg).end_object();
    }
    w.end_array();
  }
  w.key("source").begin_object();
  w.field("format", m.format).field("datum", m.datum).field("sign_convention", m.sign_convention);
  for (const SourceField& f : m.source) {
    w.key(f.key);
    std::visit([&](const auto& v) { w.value(v); }, f.value);
  }
  if (m.home) {
    w.key("home")
        .begin_object()
        .field("latitude_deg", m.home->latitude_deg)
        .field("longitude_deg", m.home->longitude_deg);
    if (m.home_altitude_m) w.field("altitude_m", *m.home_altitude_m);
    w.end_object();
  }
  w.key("leg_items").begin_array();
  for (const ImportedLeg& leg : m.legs) {
    w.begin_object();
    write_place(w, leg.from);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  write_notes(w, "skipped", "reason", m.skipped);
  write_notes(w, "applied", "effect", m.applied);
  write_notes(w, "notes", "note", m.notes);
  w.end_object();
  return w.take();
}

Response import_as(std::string_view file, std::string format) {
  if (file.size() > kMaxMissionFileBytes) {
    return problem_response(Problem::of(413, ProblemType::PayloadTooLarge, "The mission file is too large",
                                        "the file has " + std::to_string(file.size()) + " bytes; the limit is " +
                                            std::to_string(kMaxMissionFileBytes) + " bytes"));
  }
  if (trim(file).empty()) return problem_response(invalid_mission(Place{}, "the file is empty", InputCode::Required));
  if (auto p = check_text(file)) return problem_response(*p);
  if (format.empty()) format = detect(file);
  ImportResult r;
  if (format == "moos")
    r = read_moos(file);
  else if (format == "qgc-plan")
    r = read_qgc_plan(file);
  else if (format == "qgc-wpl")
    r = read_qgc_wpl(file);
  else {
    return problem_response(invalid_mission(
        Place{},
        "not a mission format heave reads: not a QGroundControl .plan (a JSON object), a QGC WPL 110 list (its first "
        "line) or a MOOS-IvP .bhv (a \"Behavior =\" line); give the format to force one",
        InputCode::UnknownFormat));
  }
  if (const auto* p = std::get_if<Problem>(&r)) return problem_response(*p);
  return {200, "application/json", import_response(std::get<ImportedMission>(r))};
}

}  // namespace

Response handle_import(std::string_view file) { return import_as(file, ""); }

Response handle_import(std::string_view file, const QueryParams& query) {
  std::string format;
  for (const auto& [key, value] : query) {
    if (key == "format") {
      if (value != "moos" && value != "qgc-plan" && value != "qgc-wpl") {
        return problem_response(Problem::invalid(
            {{"format", "must be one of moos, qgc-plan, qgc-wpl (got " + quote(value) + ")", InputCode::Choice}}));
      }
      format = value;
    } else {
      return problem_response(
          Problem::invalid({{key, "is not a known parameter (known here: format)", InputCode::UnknownField}}));
    }
  }
  return import_as(file, format);
}

}  // namespace heave::api
