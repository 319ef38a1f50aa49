// The reference a simulation request asks for: the time-optimal plan or schedule through the /plan and
// /schedule code paths, or a baseline designed within the same thrust; and the true initial state.
#include "heave/api/simulation_codec.hpp"

namespace heave::api {

void resolve_initial(SimulationRequest& req, const Reference& reference) {
  SimulationConfig& c = req.config;
  c.start_at_reference = !req.form.has_initial;
  if (c.start_at_reference) return;
  c.initial.depth = req.form.initial_depth.value_or(reference.start_depth());
  c.initial.velocity = req.form.initial_velocity.value_or(reference.at(0.0).velocity);
}

std::variant<Reference, FieldError> make_reference(SimulationRequest& req) {
  const MissionRequest& m = req.mission;
  const auto design_error = [&](ReturnCode code) {
    return field_error(code, m.vehicle_form, m.thrust_form, m.model, m.constraints, "/target_depth_m");
  };
  std::optional<Reference> ref;
  switch (m.reference) {
    case ReferenceChoice::TimeOptimal:
      if (!m.legs.empty()) {
        ScheduleRequest s{.model = m.model, .constraints = m.constraints, .start = m.start, .legs = m.legs,
                          .samples = 0, .vehicle_form = m.vehicle_form, .thrust_form = m.thrust_form,
                          .envelope = m.envelope, .energy = {.power = m.energy.power}};
        auto schedule = make_schedule(s);
        if (auto* e = std::get_if<FieldError>(&schedule)) return *e;
        ref = Reference(std::get<Schedule>(schedule));
      } else {
        PlanRequest p{.model = m.model, .constraints = m.constraints, .start = m.start, .target_depth = *m.target_depth,
                      .arrive_by = m.arrive_by, .samples = 0, .vehicle_form = m.vehicle_form, .thrust_form = m.thrust_form,
                      .envelope = m.envelope, .energy = m.energy};
        auto plan = make_plan(p);
        if (auto* e = std::get_if<FieldError>(&plan)) return *e;
        ref = Reference(std::get<Plan>(plan));
      }
      break;
    case ReferenceChoice::Quintic: {
      const QuinticDesign q = fastest_quintic(m.model, m.constraints.thrust, m.start.depth, *m.target_depth);
      if (!q.ok()) return design_error(q.code);
      ref = Reference(q.reference);
      break;
    }
    case ReferenceChoice::FilteredStep: {
      const FilteredStepDesign f = fastest_filtered_step(m.model, m.constraints.thrust, m.start.depth, *m.target_depth,
                                                         req.config.metrics.arrival_tolerance);
      if (!f.ok()) return design_error(f.code);
      ref = Reference(f.reference);
      break;
    }
    case ReferenceChoice::Step: ref = Reference(StepReference{m.start.depth, *m.target_depth}); break;
  }
  if (m.envelope && m.reference != ReferenceChoice::TimeOptimal) {
    // The baselines run from rest monotonically from the start to the target.
    if (auto e = envelope_error(m.envelope->envelope, m.start.depth, *m.target_depth)) return *e;
  }
  resolve_initial(req, *ref);
  return std::move(*ref);
}

}  // namespace heave::api
