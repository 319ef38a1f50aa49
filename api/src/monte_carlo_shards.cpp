// Partial answers of Monte-Carlo shards and their merge; the format is in docs/simulation.md 8.3.
#include "heave/api/monte_carlo_shards.hpp"

#include <cmath>
#include <optional>

#include "heave/api/problem.hpp"
#include "heave/api/simulation_codec.hpp"

namespace heave::api {
namespace {

constexpr std::string_view kFormat = "heave-montecarlo-partial/1";

// A parsed JSON value written back through the JsonWriter (numbers keep every digit).
void write_json(JsonWriter& w, const Json& v) {
  switch (v.type()) {
    case Json::value_t::object:
      w.begin_object();
      for (const auto& [k, x] : v.items()) {
        w.key(k);
        write_json(w, x);
      }
      w.end_object();
      break;
    case Json::value_t::array:
      w.begin_array();
      for (const Json& x : v) write_json(w, x);
      w.end_array();
      break;
    case Json::value_t::string: w.value(v.get_ref<const std::string&>()); break;
    case Json::value_t::boolean: w.value(v.get<bool>()); break;
    case Json::value_t::number_integer: w.value(v.get<long long>()); break;
    case Json::value_t::number_unsigned: w.value(v.get<unsigned long long>()); break;
    case Json::value_t::number_float: w.value(v.get<double>()); break;
    default: w.null(); break;
  }
}

// The inverse of write_metrics (every field written; arrival_time_s only for a run that arrived,
// energy_wh only with a power model).
std::optional<Metrics> read_metrics(const Json& j) {
  if (!j.is_object()) return std::nullopt;
  Metrics m;
  const auto num = [&](const char* key, double& out) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_number()) return false;
    out = it->get<double>();
    return true;
  };
  const auto b = j.find("arrived");
  if (b == j.end() || !b->is_boolean()) return std::nullopt;
  m.arrived = b->get<bool>();
  if (m.arrived && !num("arrival_time_s", m.arrival_time)) return std::nullopt;
  if (!(num("reference_duration_s", m.reference_duration) && num("overshoot_m", m.overshoot) &&
        num("max_error_m", m.max_error) && num("rms_error_m", m.rms_error) &&
        num("steady_state_error_m", m.steady_state_error) && num("max_sliding_m_s", m.max_sliding) &&
        num("time_saturated_s", m.time_saturated) && num("chattering_n_per_s", m.chattering) &&
        num("thrust_impulse_n_s", m.thrust_impulse) && num("thrust_squared_n2_s", m.thrust_squared) &&
        num("max_velocity_estimate_error_m_s", m.max_velocity_estimate_error) &&
        num("shallowest_depth_m", m.shallowest_depth) && num("deepest_depth_m", m.deepest_depth))) {
    return std::nullopt;
  }
  // With a power model every run has its energy (write_metrics writes it then, and only then).
  if (j.contains("energy_wh")) {
    double e = 0;
    if (!num("energy_wh", e)) return std::nullopt;
    m.energy_wh = e;
  }
  return m;
}

constexpr const char* kBandKeys[3] = {"depth_m", "error_m", "thrust_applied_n"};

Response refuse(const std::string& field, const std::string& message) {
  return problem_response(Problem::invalid({FieldError{field, message, InputCode::InvalidPartial}}));
}

}  // namespace

std::string monte_carlo_partial(const MonteCarloRequest& req, const Json& request, const MonteCarloResult& r) {
  Json campaign = request;
  campaign["monte_carlo"].erase("shard");
  if (campaign["monte_carlo"].empty()) campaign.erase("monte_carlo");
  JsonWriter w;
  w.begin_object();
  w.key("partial").begin_object();
  w.field("format", kFormat);
  w.key("shard").begin_object();
  w.field("index", static_cast<long long>(r.shard.index)).field("count", static_cast<long long>(r.shard.count));
  w.end_object();
  w.field("first_run", static_cast<long long>(r.first_run)).field("runs", r.runs.size());
  w.field("total_runs", static_cast<long long>(r.total_runs)).field("threads", r.threads);
  w.end_object();
  w.key("request");
  write_json(w, campaign);
  // Every run of the shard, in index order.
  w.key("runs").begin_object();
  w.key("metrics").begin_array();
  for (const MonteCarloRun& run : r.runs) write_metrics(w, run.metrics);
  w.end_array();
  w.key("bound_held").begin_array();
  for (const MonteCarloRun& run : r.runs) w.value(run.bound_held);
  w.end_array();
  w.key("guarantee_applies").begin_array();
  for (const MonteCarloRun& run : r.runs) w.value(run.guarantee_applies);
  w.end_array();
  w.end_object();
  // Band samples: for each quantity and band time, the shard's runs in index order.
  w.key("bands").begin_object();
  w.key("time_s").numbers(r.bands.time);
  const std::size_t n = r.runs.size(), count = r.bands.size();
  for (std::size_t q = 0; q < 3; ++q) {
    w.key(kBandKeys[q]).begin_array();
    for (std::size_t j = 0; j < count; ++j) {
      w.numbers(std::span<const double>(r.band_samples.data() + (q * count + j) * n, n));
    }
    w.end_array();
  }
  w.end_object();
  w.end_object();
  (void)req;
  return w.take();
}

Response merge_montecarlo(std::span<const std::string> parts) {
  if (parts.empty()) return refuse("", "no partial results to merge");
  std::vector<Json> docs;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    Json d = Json::parse(parts[i], nullptr, false);
    const std::string where = "part " + std::to_string(i + 1);
    if (d.is_discarded() || !d.is_object() || !d.contains("partial") || !d["partial"].is_object() ||
        d["partial"].value("format", "") != kFormat) {
      return refuse("", where + " is not a partial Monte-Carlo result (" + std::string(kFormat) +
                            "; heave montecarlo FILE --shard I/K writes one)");
    }
    if (i > 0 && d["request"] != docs.front()["request"]) {
      return refuse("/request", where + " is of another campaign than part 1 (their requests differ)");
    }
    docs.push_back(std::move(d));
  }
  // The campaign, read and checked as POST /api/v1/montecarlo reads it, from the document parsed above.
  MonteCarloRequest req;
  SimulationRequest& sim = req.simulation;
  {
    std::vector<FieldError> errors;
    ObjectReader root(&docs.front()["request"], "", errors);
    read_simulation(root, Endpoint::MonteCarlo, sim);
    read_monte_carlo(root, req);
    root.no_other_fields();
    if (!errors.empty()) return problem_response(Problem::invalid(std::move(errors)));
  }
  auto made = make_reference(sim);
  if (auto* e = std::get_if<FieldError>(&made)) return problem_response(Problem::invalid({*e}));
  const Reference& ref = std::get<Reference>(made);
  req.config.base = sim.config;
  std::vector<MonteCarloResult> results(docs.size());
  for (std::size_t i = 0; i < docs.size(); ++i) {
    const Json& d = docs[i];
    const Json& p = d["partial"];
    MonteCarloResult& r = results[i];
    const std::string where = "part " + std::to_string(i + 1);
    try {
      r.shard = {p.at("shard").at("index").get<std::int64_t>(), p.at("shard").at("count").get<std::int64_t>()};
      r.first_run = p.at("first_run").get<std::int64_t>();
      r.total_runs = p.at("total_runs").get<std::int64_t>();
      r.threads = p.at("threads").get<int>();
      const Json& runs = d.at("runs");
      const Json& metrics = runs.at("metrics");
      const Json& held = runs.at("bound_held");
      const Json& applies = runs.at("guarantee_applies");
      if (!metrics.is_array() || held.size() != metrics.size() || applies.size() != metrics.size()) {
        return refuse("/runs", where + ": the run columns differ in length");
      }
      r.runs.resize(metrics.size());
      for (std::size_t k = 0; k < metrics.size(); ++k) {
        const std::optional<Metrics> m = read_metrics(metrics[k]);
        if (!m) return refuse("/runs/metrics/" + std::to_string(k), where + ": not a run's metrics");
        MonteCarloRun& run = r.runs[k];
        run.inputs = run_inputs(req.config, r.first_run + static_cast<std::int64_t>(k));
        run.metrics = *m;
        run.bound_held = held[k].get<bool>();
        run.guarantee_applies = applies[k].get<bool>();
      }
      const Json& bands = d.at("bands");
      r.bands.time = bands.at("time_s").get<std::vector<double>>();
      const std::size_t count = r.bands.size(), n = r.runs.size();
      r.band_samples.reserve(3 * count * n);
      for (const char* key : kBandKeys) {
        const Json& rows = bands.at(key);
        if (rows.size() != count) return refuse(std::string("/bands/") + key, where + ": not one row per band time");
        for (const Json& row : rows) {
          if (row.size() != n) return refuse(std::string("/bands/") + key, where + ": not one sample per run");
          for (const Json& x : row) r.band_samples.push_back(x.get<double>());
        }
      }
    } catch (const Json::exception& e) {
      return refuse("", where + ": " + e.what());
    }
  }
  MonteCarloResult merged = merge_monte_carlo(req.config, results);
  if (!merged.ok()) {
    return refuse("/partial/shard", "the parts are not the " + std::to_string(docs.size()) +
                                        " shards of one campaign of " + std::to_string(req.config.runs) +
                                        " runs, each once (shard 0 to " + std::to_string(docs.size() - 1) + ")");
  }
  // The worst run's guarantee report, by replaying it: simulate() gives every run's numbers exactly.
  const SimulationResult replay = simulate(ref, merged.worst.config);
  merged.worst.sliding_mode = replay.sliding_mode;
  return {200, "application/json", monte_carlo_response(req, ref, merged)};
}

}  // namespace heave::api
