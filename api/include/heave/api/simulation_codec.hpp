#pragma once
// JSON mapping of the simulation endpoints (/simulate, /compare, /montecarlo): the request read into a
// mission (the plan body) and a SimulationConfig with field-level validation, the core's ConfigCheck
// fields mapped back to the JSON pointers the user wrote, the cost bounds of limits.hpp, and the writers
// of results. docs/simulation.md section 8 documents every field and default.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "heave/api/json_writer.hpp"
#include "heave/api/plan_codec.hpp"
#include "heave/simulation.hpp"

namespace heave::api {

// The uncertainty bounds the sliding-mode gain covers when the request names none: this fraction of the
// nominal inertia, drag and |net buoyancy| (and D = the disturbance's sure bound).
inline constexpr double kDefaultUncertaintyFraction = 0.3;
// The PID's triple pole when the request gives neither a bandwidth nor gains [rad/s].
inline constexpr double kDefaultPidBandwidth = 1.0;

enum class Endpoint { Simulate, Compare, MonteCarlo };

enum class ReferenceChoice { TimeOptimal, Quintic, FilteredStep, Step };
std::string_view name(ReferenceChoice r);  // "time_optimal", "quintic", "filtered_step", "step"

// The plan-body part: the vehicle is the nominal model, the thrust the designed bounds.
struct MissionRequest {
  HeaveModel model;
  Constraints constraints;
  VehicleForm vehicle_form;
  ThrustForm thrust_form;
  State start;
  std::optional<double> target_depth;  // [m]
  std::vector<Leg> legs;               // a schedule reference when not empty
  std::optional<double> arrive_by;     // [s]
  ReferenceChoice reference = ReferenceChoice::TimeOptimal;
  std::optional<EnvelopeRequest> envelope;  // the reference must stay inside; runs are reported against it
  EnergyRequest energy;                     // power model (metrics.energy_wh) and the reference's objective
};

// What the request gave itself rather than left to a default: to resolve the defaults, to point errors
// at the field the user wrote, and to echo the settings in request form.
struct SettingsForm {
  bool actuator_min = false, actuator_max = false;  // else the thrust's actuator limits (designed bounds)
  bool horizon = false;                             // else the reference's duration + settle_time_s
  std::optional<double> initial_depth, initial_velocity;  // "initial"; the reference's start otherwise
  bool has_initial = false;
  struct UncertaintyGiven {
    std::optional<double> inertia, drag, net_buoyancy, disturbance, inertia_max, eta;
  } uncertainty;
  std::optional<double> pid_bandwidth;                        // [rad/s]
  std::optional<double> pid_kp, pid_ki, pid_kd;               // explicit gains
  bool tracking_gain = false;                                 // tracking_gain_per_s given
};

struct SimulationRequest {
  MissionRequest mission;
  SimulationConfig config;  // nominal = mission.model; every default resolved by read_simulation
  SettingsForm form;
};

// Reads every field of a simulation body except "monte_carlo" into `req`, recording each problem in
// root.errors(); resolves the defaults when there is none. The caller reads its own fields and then
// calls root.no_other_fields().
void read_simulation(ObjectReader& root, Endpoint endpoint, SimulationRequest& req);
void read_controller(ObjectReader& root, SimulationRequest& req);  // "controller" (controller_codec.cpp)
void resolve_controller(SimulationRequest& req);                   // its defaults, once the rest is read

// The reference the request asks for (planned for the nominal model within the designed thrust), or
// the error naming the field at fault; then resolve_initial(req, reference).
std::variant<Reference, FieldError> make_reference(SimulationRequest& req);
// The true initial state from "initial", its missing parts from the reference's start; without
// "initial" the run starts at the reference.
void resolve_initial(SimulationRequest& req, const Reference& reference);

// The JSON pointer of the request field a core ConfigCheck field (a dotted path of SimulationConfig or
// MonteCarloConfig) refers to, as this request gave it; "" for a field the API does not know.
std::string config_pointer(std::string_view core_field, ReturnCode code, const SimulationRequest& req);
// The core's refusal as the request's field with a reason quoting the limit and the request's numbers.
FieldError config_error(std::string_view core_field, ReturnCode code, const SimulationRequest& req,
                        const Reference& reference);
// validate(reference, config) and the per-run cost bound of limits.hpp, mapped to the request.
// `run` names the run in the message when there are several ("the filtered_step run").
std::optional<FieldError> check_run(const SimulationRequest& req, const Reference& reference,
                                    const std::string& run = "");
// The request's cost against a bound: "this request needs 3.2e+07 plant steps (...); the limit is ...".
// Relative cost of one plant step of this configuration (1 + kSinusoidStepCost per sinusoid), and the
// weighted plant steps of one run: what the budgets of limits.hpp count.
double step_weight(const SimulationConfig& config);
double weighted_steps(const SimulationConfig& config, const Reference& reference);

FieldError cost_error(const SimulationRequest& req, const Reference& reference, std::int64_t runs,
                      std::int64_t limit, const std::string& run = "");

// The problem for a run the core loop found diverging (ReturnCode::SimulationDiverged: an RK4 step or an
// observer period too long for the vehicle's drag-to-inertia ratio): it names plant_step_s and says why.
FieldError diverged_error(const SimulationRequest& req);

// Writers: each writes one JSON value at the writer's position, except *_fields, which write fields
// into the object being written.
void write_model(JsonWriter& w, const HeaveModel& m);  // {inertia_kg, drag_kg_per_m, net_buoyancy_n}
void write_metrics(JsonWriter& w, const Metrics& m);
// `more` writes further fields into the sliding_mode object (the guarantee advice of /simulate, /compare).
void write_sliding_mode(JsonWriter& w, const SlidingModeReport& r, const std::function<void(JsonWriter&)>& more = {});
void write_grid(JsonWriter& w, const SimulationResult& r);
void write_series(JsonWriter& w, const TimeSeries& s);
void write_reference(JsonWriter& w, ReferenceChoice kind, const Reference& reference, const SimulationRequest& req);
// metrics, sliding_mode (sliding mode only), grid, disturbance_bound_n, series (when recorded).
void write_run_fields(JsonWriter& w, const SimulationResult& r, const std::function<void(JsonWriter&)>& more_sliding_mode = {});
// The mission fields of a request document: vehicle (coefficients), thrust (designed), start,
// target_depth_m or legs, max_speed_m_s, arrive_by_s, reference.
void write_mission_fields(JsonWriter& w, const MissionRequest& m, bool with_reference);
// Every simulation setting of a request document with its default resolved; `config` may differ from
// the request's (a Monte-Carlo run's truth and seeds). truth only when `with_truth`.
void write_settings_fields(JsonWriter& w, const SimulationConfig& config, const SettingsForm& form, bool with_truth);
void write_controller(JsonWriter& w, const SimulationConfig& config, const SettingsForm& form);

}  // namespace heave::api
