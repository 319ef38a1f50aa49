// POST /api/v1/export and `heave export`: plan a /schedule or /plan request and write it as a mission
// file (docs/missions.md section 4).
#include <algorithm>
#include <cmath>

#include "heave/api/limits.hpp"
#include "heave/api/missions.hpp"
#include "heave/api/plan_codec.hpp"
#include "mission_io.hpp"

namespace heave::api {
namespace {

using namespace missions;
using Need = ObjectReader::Need;

std::optional<double> query_number(const std::string& key, const std::string& value, double lo, double hi, bool lo_open,
                                   const char* unit, std::vector<FieldError>& errors) {
  const auto v = parse_number(value);
  if (!v || (lo_open ? *v <= lo : *v < lo) || *v > hi) {
    errors.push_back({key,
                      "must be a number " + std::string(lo_open ? "above " : "from ") + format_number(lo) + " to " +
                          format_number(hi) + " " + unit + " (got " + quote(value) + ")",
                      v ? InputCode::Range : InputCode::Type});
    return std::nullopt;
  }
  return v;
}

std::variant<ExportOptions, Problem> read_options(const QueryParams& query) {
  ExportOptions o;
  std::vector<FieldError> errors;
  bool format = false;
  for (const auto& [key, value] : query) {
    if (key == "format") {
      format = true;
      if (value != "moos" && value != "qgc-plan" && value != "qgc-wpl" && value != "csv") {
        errors.push_back(
            {"format", "must be one of moos, qgc-plan, qgc-wpl, csv (got " + quote(value) + ")", InputCode::Choice});
      }
      o.format = value;
    } else if (key == "rate_hz") {
      if (auto v = query_number(key, value, 0, kMaxSetpointRateHz, true, "Hz", errors)) o.rate_hz = *v;
    } else if (key == "home_latitude_deg") {
      if (auto v = query_number(key, value, -90, 90, false, "degrees", errors)) o.home.latitude_deg = *v;
    } else if (key == "home_longitude_deg") {
      if (auto v = query_number(key, value, -180, 180, false, "degrees", errors)) o.home.longitude_deg = *v;
    } else if (key == "capture_delta_m") {
      if (auto v = query_number(key, value, 0, 1000, false, "m", errors)) o.capture_delta_m = *v;
    } else if (key == "comments") {
      if (value != "true" && value != "false") {
        errors.push_back({"comments", "must be true or false (got " + quote(value) + ")", InputCode::Choice});
      }
      o.comments = value == "true";
    } else if (key == "moos_part") {
      if (value != "both" && value != "bhv" && value != "timer") {
        errors.push_back(
            {"moos_part", "must be one of both, bhv, timer (got " + quote(value) + ")", InputCode::Choice});
      }
      o.moos_part = value;
    } else {
      errors.push_back({key,
                        "is not a known parameter (known here: format, rate_hz, home_latitude_deg, home_longitude_deg, "
                        "moos_part, capture_delta_m, comments)",
                        InputCode::UnknownField});
    }
  }
  if (!format) errors.push_back({"format", "is required: moos, qgc-plan, qgc-wpl or csv", InputCode::Required});
  if (!errors.empty()) return Problem::invalid(std::move(errors));
  return o;
}

// The optional "horizontal" list of an export body (one position per leg, as an import of a QGC file
// gives it); taken out of the document so that the rest is read as the /schedule or /plan request.
std::optional<std::vector<LatLon>> take_horizontal(Json& doc, std::vector<FieldError>& errors) {
  if (!doc.contains("horizontal")) return std::nullopt;
  Json h = std::move(doc["horizontal"]);
  doc.erase("horizontal");
  std::vector<LatLon> out;
  if (!h.is_array()) {
    errors.push_back(
        {"/horizontal", "must be an array of {latitude_deg, longitude_deg}, one per leg", InputCode::Type});
    return std::nullopt;
  }
  if (h.size() > static_cast<std::size_t>(kValidRange.max_legs)) {
    errors.push_back(
        {"/horizontal", "may have at most " + std::to_string(kValidRange.max_legs) + " items", InputCode::Size});
    return std::nullopt;
  }
  for (std::size_t i = 0; i < h.size(); ++i) {
    ObjectReader r(&h[i], json_pointer("/horizontal", i), errors);
    const auto lat = r.number("latitude_deg", Need::Required, {-90}, {90}, "degrees");
    const auto lon = r.number("longitude_deg", Need::Required, {-180}, {180}, "degrees");
    r.no_other_fields();
    if (lat && lon) out.push_back({*lat, *lon});
  }
  return out;
}

std::string vehicle_text(const HeaveModel& m, const Constraints& c) {
  return "a = " + format_number(m.inertia) + " kg, b = " + format_number(m.drag) +
         " kg/m, N = " + format_number(m.net_buoyancy) + " N, thrust [" + format_number(c.thrust.min) + ", " +
         format_number(c.thrust.max) + "] N";
}

template <class At>
std::optional<FieldError> add_setpoints(PlannedMission& m, const ExportOptions& o, const At& at) {
  const bool csv = o.format == "csv";
  const double steps = std::floor(m.duration * o.rate_hz);
  const double count = steps + 2 + (csv ? static_cast<double>(m.switch_times.size()) : 0.0);
  if (count > static_cast<double>(kMaxExportSetpoints)) {
    return FieldError{"rate_hz",
                      format_number(m.duration) + " s at " + format_number(o.rate_hz) + " Hz gives " +
                          format_number(count) + " set-points, more than the limit of " +
                          std::to_string(kMaxExportSetpoints) + " in one export",
                      InputCode::TooManySetpoints};
  }
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(count));
  const auto n = static_cast<long long>(steps);
  for (long long i = 0; i <= n; ++i) times.push_back(static_cast<double>(i) / o.rate_hz);
  times.push_back(m.duration);
  if (csv) times.insert(times.end(), m.switch_times.begin(), m.switch_times.end());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  while (!times.empty() && times.back() > m.duration) times.pop_back();
  for (const double t : times) {
    Sample s = at(t);
    s.time = t;
    m.setpoints.push_back(s);
  }
  return std::nullopt;
}

// One leg as the writers see it (its depths, dwell, planned times and speed limit, none when the plan
// has none), and the instants a CSV must hold: its start and each phase's end.
void add_leg(PlannedMission& m, const Plan& plan, double dwell, double start, double arrival, double end) {
  PlannedLeg p{plan.start().depth, plan.target_depth(), dwell, start, arrival, end, std::nullopt, std::nullopt};
  if (std::isfinite(plan.speed_limit())) p.max_speed = plan.speed_limit();
  m.legs.push_back(p);
  m.switch_times.push_back(start);
  for (const Phase& ph : plan.phases()) m.switch_times.push_back(start + ph.end_time);
}

}  // namespace

Response handle_export(std::string_view body, const QueryParams& query) {
  Parsed parsed = parse_request(body);  // first: a body that is no JSON is a 400 whatever the query
  if (parsed.problem) return problem_response(*parsed.problem);
  auto opts = read_options(query);
  if (auto* p = std::get_if<Problem>(&opts)) return problem_response(*p);
  const ExportOptions& o = std::get<ExportOptions>(opts);
  std::vector<FieldError> errors;
  const auto horizontal = take_horizontal(parsed.doc, errors);
  if (!errors.empty()) return problem_response(Problem::invalid(std::move(errors)));

  PlannedMission m;
  const bool schedule = parsed.doc.contains("legs");
  std::optional<Schedule> sched;
  std::optional<Plan> plan;
  if (schedule) {
    auto req = read_schedule_request(parsed.doc);
    if (auto* p = std::get_if<Problem>(&req)) return problem_response(*p);
    const ScheduleRequest& r = std::get<ScheduleRequest>(req);
    auto s = make_schedule(r);
    if (auto* e = std::get_if<FieldError>(&s)) return problem_response(Problem::invalid({*e}));
    sched = std::move(std::get<Schedule>(s));
    m.vehicle = vehicle_text(r.model, r.constraints);
    for (const ScheduledLeg& l : sched->legs()) {
      add_leg(m, l.plan, l.dwell, l.start_time, l.arrival_time(), l.end_time());
      m.switch_times.push_back(l.end_time());
    }
    m.duration = sched->duration();
  } else {
    auto req = read_plan_request(parsed.doc);
    if (auto* p = std::get_if<Problem>(&req)) return problem_response(*p);
    const PlanRequest& r = std::get<PlanRequest>(req);
    auto pl = make_plan(r);
    if (auto* e = std::get_if<FieldError>(&pl)) return problem_response(Problem::invalid({*e}));
    plan = std::get<Plan>(pl);
    m.vehicle = vehicle_text(r.model, r.constraints);
    add_leg(m, *plan, 0, 0, plan->duration(), plan->duration());
    m.duration = plan->duration();
  }

  if (horizontal) {
    if (horizontal->size() != m.legs.size()) {
      return problem_response(Problem::invalid(
          {{"/horizontal",
            "has " + std::to_string(horizontal->size()) + " positions for " + std::to_string(m.legs.size()) + " legs",
            InputCode::Size}}));
    }
    for (std::size_t i = 0; i < m.legs.size(); ++i) m.legs[i].horizontal = (*horizontal)[i];
  }
  if (o.format != "csv") {
    // The surface is depth 0 in the MOOS and ArduSub formats: a leg above it cannot be written.
    for (std::size_t i = 0; i < m.legs.size(); ++i) {
      if (m.legs[i].target_depth < 0) {
        const std::string field = schedule ? json_pointer("/legs", i) + "/target_depth_m" : "/target_depth_m";
        errors.push_back({field,
                          "depth " + format_number(m.legs[i].target_depth) +
                              " m is above the surface, which is depth 0 in the " + o.format +
                              " format (use csv for any reference level)",
                          InputCode::AboveSurface});
      }
    }
    if (!errors.empty()) return problem_response(Problem::invalid(std::move(errors)));
  }
  if (o.format == "csv" || (o.format == "moos" && o.moos_part != "bhv")) {
    const auto at = [&](double t) { return sched ? sched->at(t) : plan->at(t); };
    if (auto e = add_setpoints(m, o, at)) return problem_response(Problem::invalid({*e}));
  }
  if (o.format == "moos") return {200, "text/plain; charset=utf-8", write_moos(m, o)};
  if (o.format == "qgc-plan") return {200, "application/json", write_qgc_plan(m, o)};
  if (o.format == "qgc-wpl") return {200, "text/plain; charset=utf-8", write_qgc_wpl(m, o)};
  return {200, "text/csv; charset=utf-8", write_setpoint_csv(m, o)};
}

}  // namespace heave::api
