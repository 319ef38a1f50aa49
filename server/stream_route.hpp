#pragma once
// POST /api/v1/stream: the set-points of a plan or schedule as server-sent events (text/event-stream),
// paced in real time (api/stream_codec.hpp has the document and its bounds):
//     event: start      data: {"kind", "duration_s", "rate_hz", "count", "no_wait"}
//     event: setpoint   data: {"time_s", "depth_m", "velocity_m_s", "acceleration_m_s2", "thrust_n"}   (count times)
//     event: end        data: {"count": set-points sent, "complete": true|false, "reason": "done"|"shutdown"}
// A refused request gets its problem document (422) before any event. At most `max_streams` streams
// run at once (each holds a worker thread for its duration, at most api::kMaxStreamDurationS); one more
// is answered 503 (service-unavailable) with a problem document. A stream ends early when the server
// stops (reason "shutdown", at stop(), after any drain delay) or when the client goes away.
#include "route.hpp"

namespace heave::server {

Route stream_route(int max_streams);

}  // namespace heave::server
