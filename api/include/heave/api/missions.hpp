#pragma once
// Mission files in and out (docs/missions.md): the formats vehicle stacks run, read into heave's legs
// and written from a planned schedule.
//   import: MOOS-IvP .bhv (BHV_GoToDepth), QGroundControl .plan (JSON) and QGC WPL 110 text, with
//           ArduSub's conventions; the format is detected from the content unless `format` forces it.
//   export: the same three and a set-point CSV, from a /schedule or /plan request.
// Both are pure: a file (or request) in, a response out, like every other handler.
#include <string_view>

#include "heave/api/handlers.hpp"

namespace heave::api {

// POST /api/v1/import: `file` is the mission file; query `format` = moos | qgc-plan | qgc-wpl (optional).
// 200: {legs, source, skipped, applied, notes[, horizontal]}; 413 over kMaxMissionFileBytes; 422 a file
// that is not a mission it can read, with the line or JSON pointer at fault.
Response handle_import(std::string_view file, const QueryParams& query);
Response handle_import(std::string_view file);  // format detected (the fuzz target's entry)

// POST /api/v1/export: `body` is a /schedule or /plan request (plus optional `horizontal`); query
// `format` = moos | qgc-plan | qgc-wpl | csv (required), `rate_hz`, `home_latitude_deg`,
// `home_longitude_deg`, `moos_part`, `capture_delta_m`. 200 with the file as text.
Response handle_export(std::string_view body, const QueryParams& query);

}  // namespace heave::api
