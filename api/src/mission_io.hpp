#pragma once
// Internals shared by the mission readers and writers (docs/missions.md): what a reader finds in a
// file, and the planned mission a writer writes.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "heave/api/problem.hpp"
#include "heave/schedule.hpp"

namespace heave::api::missions {

struct LatLon {
  double latitude_deg = 0;
  double longitude_deg = 0;
};

// Where in the file an item is: its index in the mission (as the format counts), the line (1-based, 0
// when the format has no lines) and, for JSON files, its pointer.
struct Place {
  std::size_t index = 0;
  std::size_t line = 0;
  std::string pointer;
  std::string field() const;  // the pointer, or "line N"
};

struct ImportedLeg {
  double target_depth = 0;           // [m] positive down from the surface
  double dwell = 0;                  // [s]
  std::optional<double> max_speed;   // [m/s], when the file sets one for this leg
  std::optional<LatLon> horizontal;  // kept for an export of the imported file
  Place from;
};

// An item that gives no leg: `skipped` when it has no effect on the legs, `applied` when it changes
// another leg (a speed limit, a delay added to a dwell); `notes` qualify a leg or the whole file.
struct ItemNote {
  Place at;
  std::string item;  // what the item is, e.g. "MAV_CMD_DO_SET_ROI (201)" or "BHV_Waypoint waypt_survey"
  std::string text;  // why it was skipped, what it changed, or the caveat
};

// A value of the `source` object.
struct SourceField {
  std::string key;
  std::variant<std::string, double, long long, bool> value;
};

struct ImportedMission {
  std::string format;               // moos | qgc-plan | qgc-wpl
  std::string datum;                // what depth 0 is
  std::string sign_convention;      // how the file's numbers become heave's depths
  std::vector<SourceField> source;  // format-specific facts (behaviour name, repeat, frame, ...)
  std::optional<LatLon> home;
  std::optional<double> home_altitude_m;
  std::vector<ImportedLeg> legs;
  std::vector<ItemNote> skipped, applied, notes;
};

// A reader's answer: the mission, or the problem naming the line or pointer at fault.
using ImportResult = std::variant<ImportedMission, Problem>;

Problem invalid_mission(std::vector<FieldError> errors);
Problem invalid_mission(const Place& at, std::string message, ErrorCode code);

ImportResult read_moos(std::string_view text);
ImportResult read_qgc_plan(std::string_view text);
ImportResult read_qgc_wpl(std::string_view text);

// One MAVLink mission item as the two QGC formats give it (params 5 to 7 are x/lat, y/lon, z/alt; NaN
// where the file has null), and the ArduSub reading of a list of them, shared by both readers.
struct MavlinkItem {
  Place at;
  long long command = 0;
  long long frame = 0;
  double param[7] = {0, 0, 0, 0, 0, 0, 0};
};
// Appends the legs, skipped/applied items and notes to `out`; or returns the problem of an item whose
// numbers heave refuses (a depth beyond the valid range, a negative hold time, ...).
std::optional<Problem> read_mavlink_items(std::span<const MavlinkItem> items, ImportedMission& out);

// ---- Writers ----

// One leg as planned: the request's leg, its times and speed limit, and its horizontal position.
struct PlannedLeg {
  double start_depth = 0;                                 // [m]
  double target_depth = 0;                                // [m]
  double dwell = 0;                                       // [s]
  double start_time = 0, arrival_time = 0, end_time = 0;  // [s] since the start of the mission
  std::optional<double> max_speed;                        // [m/s]
  std::optional<LatLon> horizontal;
};

struct ExportOptions {
  std::string format;  // moos | qgc-plan | qgc-wpl | csv
  double rate_hz = 10;
  LatLon home;
  std::string moos_part = "both";  // both | bhv | timer
  double capture_delta_m = 1;
  bool comments = true;  // qgc-wpl, csv: '#' lines with the datum, sign convention and planned times
};

struct PlannedMission {
  std::vector<PlannedLeg> legs;
  double duration = 0;               // [s]
  std::vector<double> switch_times;  // [s] every instant the designed thrust changes, and each arrival
  std::vector<Sample> setpoints;     // at the chosen rate (and, for the CSV, the switch instants)
  std::string vehicle;               // "a = .. kg, b = .. kg/m, N = .. N, thrust [u1, u2] N"
};

std::string write_moos(const PlannedMission& m, const ExportOptions& o);
std::string write_qgc_plan(const PlannedMission& m, const ExportOptions& o);
std::string write_qgc_wpl(const PlannedMission& m, const ExportOptions& o);
std::string write_setpoint_csv(const PlannedMission& m, const ExportOptions& o);

// A number as the text formats carry it: fixed notation, at most 9 decimals, no trailing zeros
// (reads back within 5e-10; MOOS's isNumber takes no exponent).
std::string text_number(double v);

// Text-file helpers of the readers.
struct TextLines {
  std::vector<std::string_view> lines;  // without their line ends
};
// Splits `text` into lines; refuses a file that is not text (a NUL or another control byte) or that
// has more than kMaxMissionLines lines.
std::variant<TextLines, Problem> split_lines(std::string_view text);
// Refuses a file that is not text: a NUL or another control byte than tab, line ends and form feeds.
std::optional<Problem> check_text(std::string_view text);
std::string_view trim(std::string_view s);
// A whole decimal number (optional sign, digits, point, exponent); no "inf", "nan" or hex.
std::optional<double> parse_number(std::string_view s);
// `s` cut to 60 characters for quoting in a message.
std::string quote(std::string_view s);

}  // namespace heave::api::missions
