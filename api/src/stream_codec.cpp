#include "heave/api/stream_codec.hpp"

#include <cmath>
#include <optional>
#include <utility>

#include "heave/api/json_writer.hpp"
#include "heave/api/limits.hpp"
#include "heave/api/plan_codec.hpp"
#include "heave/api/reader.hpp"

namespace heave::api {

SetpointStream::SetpointStream(std::variant<Plan, Schedule> trajectory, double rate_hz, bool no_wait)
    : trajectory_(std::move(trajectory)), rate_hz_(rate_hz), no_wait_(no_wait) {
  duration_ = std::visit([](const auto& t) { return t.duration(); }, trajectory_);
  // i / rate < duration for i = 0 .. n - 1, then the arrival.
  const double regular = std::ceil(duration_ * rate_hz_);
  std::int64_t n = static_cast<std::int64_t>(regular);
  while (n > 0 && time(n - 1) >= duration_) --n;  // rounding of the product: at most one step
  while (time(n) < duration_) ++n;
  count_ = n + 1;
}

double SetpointStream::time(std::int64_t i) const {
  // i / rate (not i * (1 / rate)): whole rates give the double nearest i / rate.
  return static_cast<double>(i) / rate_hz_;
}

Sample SetpointStream::at(std::int64_t i) const {
  const double t = i + 1 >= count_ ? duration_ : time(i);
  Sample s = std::visit([t](const auto& traj) { return traj.at(t); }, trajectory_);
  s.time = t;
  return s;
}

std::string SetpointStream::line(const Sample& s) {
  JsonWriter w;
  w.begin_object();
  w.field("time_s", s.time).field("depth_m", s.depth).field("velocity_m_s", s.velocity);
  w.field("acceleration_m_s2", s.acceleration).field("thrust_n", s.thrust);
  w.end_object();
  return w.take();
}

std::string SetpointStream::header() const {
  JsonWriter w;
  w.begin_object();
  w.field("kind", std::holds_alternative<Plan>(trajectory_) ? "plan" : "schedule");
  w.field("duration_s", duration_).field("rate_hz", rate_hz_).field("count", static_cast<long long>(count_));
  w.field("no_wait", no_wait_);
  w.end_object();
  return w.take();
}

std::variant<SetpointStream, Problem> read_stream(std::string_view body, StreamTransport transport,
                                                  std::optional<double> rate_override,
                                                  std::optional<bool> no_wait_override) {
  Parsed parsed = parse_request(body);
  if (parsed.problem) return *parsed.problem;
  Json doc = std::move(parsed.doc);
  // The stream's own fields, read here; the rest is a plan or a schedule document.
  std::vector<FieldError> errors;
  Json own = Json::object();
  for (const char* key : {"rate_hz", "no_wait", "samples"}) {
    if (auto it = doc.find(key); it != doc.end()) {
      own[key] = std::move(*it);
      doc.erase(key);
    }
  }
  ObjectReader root(&own, "", errors);
  std::optional<double> rate =
      root.number("rate_hz", ObjectReader::Need::Optional, Bound::above(0), {kMaxSetpointRateHz}, "Hz");
  std::optional<bool> no_wait = root.boolean("no_wait", ObjectReader::Need::Optional);
  root.not_applicable("samples", "a stream's set-points follow from rate_hz");
  if (rate_override) {
    if (!(*rate_override > 0 && *rate_override <= kMaxSetpointRateHz)) {
      return Problem::invalid(
          {{"--rate", "must be above 0 and at most " + format_number(kMaxSetpointRateHz) + " Hz", InputCode::Range}});
    }
    rate = rate_override;
  }
  if (no_wait_override) no_wait = no_wait_override;

  // The plan or schedule document, read and planned as /plan or /schedule does; the stream's own
  // field errors come first, answered together with the document's.
  std::variant<Plan, Schedule> trajectory;
  const auto plan_into_trajectory = [&](auto read, auto make) -> std::optional<Problem> {
    auto req = read(doc);
    if (auto* p = std::get_if<Problem>(&req)) {
      errors.insert(errors.end(), p->errors.begin(), p->errors.end());
      return Problem::invalid(std::move(errors));
    }
    if (!errors.empty()) return Problem::invalid(std::move(errors));
    auto made = make(std::get<0>(req));
    if (auto* e = std::get_if<FieldError>(&made)) return Problem::invalid({*e});
    trajectory = std::get<0>(std::move(made));
    return std::nullopt;
  };
  if (auto refused = doc.contains("legs") ? plan_into_trajectory(read_schedule_request, make_schedule)
                                          : plan_into_trajectory(read_plan_request, make_plan)) {
    return std::move(*refused);
  }
  SetpointStream stream(std::move(trajectory), rate.value_or(kDefaultSetpointRateHz), no_wait.value_or(false));
  const std::string rate_field = rate_override ? "--rate" : "/rate_hz";
  if (stream.count() > kMaxStreamSetpoints) {
    return Problem::invalid({{rate_field,
                              "the stream would have " + std::to_string(stream.count()) + " set-points (" +
                                  format_number(stream.duration()) + " s at " + format_number(stream.rate_hz()) +
                                  " Hz); the limit is " + std::to_string(kMaxStreamSetpoints),
                              InputCode::TooManySetpoints}});
  }
  if (transport == StreamTransport::Http && stream.duration() > kMaxStreamDurationS) {
    return Problem::invalid(
        {{"",
          "the trajectory lasts " + format_number(stream.duration()) + " s; a stream over HTTP may last at most " +
              format_number(kMaxStreamDurationS) + " s",
          InputCode::TooExpensive}});
  }
  return stream;
}

}  // namespace heave::api
