// The collocation NLP (derivatives in collocation_nlp.hpp), initial guesses and the IPOPT driver.
#include "collocation.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <malloc.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "collocation_nlp.hpp"

namespace heave::collocation {

std::string_view name(Method method) {
  return method == Method::Trapezoidal ? "trapezoidal" : "hermite-simpson";
}

int point_count(Method method, int intervals) {
  return method == Method::Trapezoidal ? intervals + 1 : 2 * intervals + 1;
}

double Trajectory::tau(int p) const {
  const int divisions = method == Method::Trapezoidal ? intervals : 2 * intervals;
  return p == divisions ? 1.0 : static_cast<double>(p) / divisions;
}

double EnergyObjective::thruster_power(double u) const {
  return coefficient * (std::pow(u * u + smoothing * smoothing, 0.75) - std::pow(smoothing, 1.5));
}

namespace {

constexpr double kSecondsPerHour = 3600.0;

double thruster_power_du(const EnergyObjective& e, double u) {
  return 1.5 * e.coefficient * u * std::pow(u * u + e.smoothing * e.smoothing, -0.25);
}

double thruster_power_du2(const EnergyObjective& e, double u) {
  const double s = u * u + e.smoothing * e.smoothing;
  return 1.5 * e.coefficient * (0.5 * u * u + e.smoothing * e.smoothing) * std::pow(s, -1.25);
}

}  // namespace

std::vector<Problem> problem_set() {
  const HeaveModel remus{30.479 + 35.5, 131.0, 7.0};  // heave-model.md section 8
  const Constraints remus_thrust{{-30.0, 30.0}};
  const HeaveModel generic{150.0, 120.0, 10.0};
  const Constraints generic_thrust{{-70.0, 110.0}};
  return {
      {"remus 0 -> 0.5 m", remus, remus_thrust, {0, 0}, 0.5},
      {"remus 0 -> 2 m", remus, remus_thrust, {0, 0}, 2.0},
      {"remus 0 -> 10 m", remus, remus_thrust, {0, 0}, 10.0},
      {"remus 0 -> -2 m (ascent)", remus, remus_thrust, {0, 0}, -2.0},
      {"generic 0 -> 5 m", generic, generic_thrust, {0, 0}, 5.0},
      {"remus 0 -> 10 m, v_max 0.3 m/s", remus, Constraints{{-30.0, 30.0}, 0.3}, {0, 0}, 10.0},
      {"remus 0 @0.3 m/s -> 2 m", remus, remus_thrust, {0, 0.3}, 2.0},
      {"remus 1.9 @1.2 m/s -> 2 m (overshoot)", remus, remus_thrust, {1.9, 1.2}, 2.0},
  };
}

std::string Guess::label() const {
  switch (kind) {
    case GuessKind::Linear: {
      std::ostringstream s;
      s << "lin " << factor << "x";
      return s.str();
    }
    case GuessKind::Naive: return "naive";
    case GuessKind::ClosedForm: return "closed form";
  }
  return "?";
}

namespace {

Trajectory empty_trajectory(Method method, int intervals) {
  Trajectory t;
  t.method = method;
  t.intervals = intervals;
  const auto p = static_cast<std::size_t>(point_count(method, intervals));
  t.z.assign(p, 0.0);
  t.v.assign(p, 0.0);
  t.u.assign(p, 0.0);
  return t;
}

}  // namespace

Trajectory sample_plan(const Plan& plan, Method method, int intervals) {
  Trajectory t = empty_trajectory(method, intervals);
  t.tf = plan.duration();
  const int last = t.points() - 1;
  for (int p = 0; p <= last; ++p) {
    const auto i = static_cast<std::size_t>(p);
    const Sample s = plan.at(t.tau(p) * t.tf);
    t.z[i] = s.depth;
    t.v[i] = s.velocity;
    t.u[i] = s.thrust;
  }
  const auto end = static_cast<std::size_t>(last);
  t.z[end] = plan.target_depth();
  t.v[end] = 0.0;
  t.u[end] = plan.phases().empty() ? plan.model().net_buoyancy : plan.phases().back().thrust;
  return t;
}

Trajectory initial_guess(const Problem& problem, Method method, int intervals, const Guess& guess,
                         const Plan& closed_form) {
  if (guess.kind == GuessKind::ClosedForm) return sample_plan(closed_form, method, intervals);
  Trajectory t = empty_trajectory(method, intervals);
  if (guess.kind == GuessKind::Naive) {
    t.tf = 1.0;
    return t;
  }
  t.tf = guess.factor * closed_form.duration();
  for (int p = 0; p < t.points(); ++p) {
    const auto i = static_cast<std::size_t>(p);
    const double s = t.tau(p);
    t.z[i] = problem.start.depth + s * (problem.target - problem.start.depth);
    t.v[i] = (1.0 - s) * problem.start.velocity;
    t.u[i] = problem.model.net_buoyancy;
  }
  return t;
}

// ---------------------------------------------------------------------------------------------
// CollocationNlp

CollocationNlp::CollocationNlp(const Problem& problem, const Trajectory& start, double drag_smoothing)
    : problem_(problem),
      start_(start),
      method_(start.method),
      intervals_(start.intervals),
      points_(point_count(start.method, start.intervals)),
      inv_a_(1.0 / problem.model.inertia),
      b_(problem.model.drag),
      n_(problem.model.net_buoyancy),
      eps_(drag_smoothing) {
  if (start.points() != points_ || start.intervals < 1) throw std::invalid_argument("trajectory layout");
  const double n = intervals_;
  weights_.assign(static_cast<std::size_t>(points_), 0.0);
  for (int k = 0; k < intervals_; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (method_ == Method::Trapezoidal) {
      weights_[i] += 0.5 / n;
      weights_[i + 1] += 0.5 / n;
    } else {
      weights_[2 * i] += 1.0 / (6.0 * n);
      weights_[2 * i + 1] += 4.0 / (6.0 * n);
      weights_[2 * i + 2] += 1.0 / (6.0 * n);
    }
  }
  for (int k = 0; k < intervals_; ++k) {
    if (method_ == Method::Trapezoidal) {
      const int a = k, b = k + 1;
      const double w = -1.0 / (2.0 * n);
      add_row(false, {{z_index(b), 1.0}, {z_index(a), -1.0}}, {{a, w}, {b, w}});
      add_row(true, {{v_index(b), 1.0}, {v_index(a), -1.0}}, {{a, w}, {b, w}});
    } else {
      const int a = 2 * k, m = 2 * k + 1, b = 2 * k + 2;
      const double wi = 1.0 / (8.0 * n), ws = -1.0 / (6.0 * n);
      add_row(false, {{z_index(m), 1.0}, {z_index(a), -0.5}, {z_index(b), -0.5}}, {{a, -wi}, {b, wi}});
      add_row(true, {{v_index(m), 1.0}, {v_index(a), -0.5}, {v_index(b), -0.5}}, {{a, -wi}, {b, wi}});
      add_row(false, {{z_index(b), 1.0}, {z_index(a), -1.0}}, {{a, ws}, {m, 4.0 * ws}, {b, ws}});
      add_row(true, {{v_index(b), 1.0}, {v_index(a), -1.0}}, {{a, ws}, {m, 4.0 * ws}, {b, ws}});
    }
  }
}

void CollocationNlp::add_row(bool velocity, std::initializer_list<std::pair<int, double>> linear,
                             std::initializer_list<std::pair<int, double>> quadrature) {
  const int r = static_cast<int>(rows_.size());
  std::map<int, int> pos;  // column -> Jacobian position, unique within the row
  auto position = [&](int col) {
    auto [it, inserted] = pos.try_emplace(col, static_cast<int>(jac_row_.size()));
    if (inserted) {
      jac_row_.push_back(r);
      jac_col_.push_back(col);
    }
    return it->second;
  };
  Row row;
  row.velocity = velocity;
  for (const auto& [var, coef] : linear) row.linear[row.n_linear++] = {var, coef, position(var)};
  for (const auto& [point, weight] : quadrature) {
    Quadrature q{point, weight, position(v_index(point)), velocity ? position(u_index(point)) : -1};
    row.quadrature[row.n_quadrature++] = q;
  }
  row.tf_pos = position(tf_index());
  rows_.push_back(row);
}

std::vector<double> CollocationNlp::pack(const Trajectory& t) const {
  std::vector<double> x(static_cast<std::size_t>(variables()));
  for (int p = 0; p < points_; ++p) {
    const auto i = static_cast<std::size_t>(p);
    x[static_cast<std::size_t>(z_index(p))] = t.z[i];
    x[static_cast<std::size_t>(v_index(p))] = t.v[i];
    x[static_cast<std::size_t>(u_index(p))] = t.u[i];
  }
  x.back() = t.tf;
  return x;
}

Trajectory CollocationNlp::unpack(const double* x) const {
  Trajectory t = empty_trajectory(method_, intervals_);
  for (int p = 0; p < points_; ++p) {
    const auto i = static_cast<std::size_t>(p);
    t.z[i] = x[z_index(p)];
    t.v[i] = x[v_index(p)];
    t.u[i] = x[u_index(p)];
  }
  t.tf = x[tf_index()];
  return t;
}

void CollocationNlp::constraints(const double* x, double* g) const {
  const double tf = x[tf_index()];
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    double lin = 0, quad = 0;
    for (int i = 0; i < row.n_linear; ++i) lin += row.linear[i].coef * x[row.linear[i].var];
    for (int j = 0; j < row.n_quadrature; ++j) {
      const int p = row.quadrature[j].point;
      const double phi = row.velocity ? f(x[v_index(p)], x[u_index(p)]) : x[v_index(p)];
      quad += row.quadrature[j].weight * phi;
    }
    g[r] = lin + tf * quad;
  }
}

double CollocationNlp::objective(const double* x) const {
  if (!problem_.energy) return x[tf_index()];
  const EnergyObjective& e = *problem_.energy;
  double sum = 0;
  for (int p = 0; p < points_; ++p) {
    sum += weights_[static_cast<std::size_t>(p)] * (e.hotel + e.thruster_power(x[u_index(p)]));
  }
  return x[tf_index()] * sum / kSecondsPerHour;
}

bool CollocationNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                  Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = variables();
  m = rows();
  nnz_jac_g = jacobian_nonzeros();
  nnz_h_lag = hessian_nonzeros();
  index_style = C_STYLE;
  return true;
}

bool CollocationNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                     Ipopt::Number* g_l, Ipopt::Number* g_u) {
  constexpr double kNone = 2e19;  // beyond IPOPT's nlp_{lower,upper}_bound_inf (1e19): no bound
  const double vm = problem_.constraints.max_speed;
  const ThrustLimits& u = problem_.constraints.thrust;
  for (int p = 0; p < points_; ++p) {
    x_l[z_index(p)] = -kNone;
    x_u[z_index(p)] = kNone;
    x_l[v_index(p)] = std::isfinite(vm) ? -vm : -kNone;
    x_u[v_index(p)] = std::isfinite(vm) ? vm : kNone;
    x_l[u_index(p)] = u.min;
    x_u[u_index(p)] = u.max;
  }
  // Boundary conditions as fixed variables (IPOPT takes them out of the problem).
  x_l[z_index(0)] = x_u[z_index(0)] = problem_.start.depth;
  x_l[v_index(0)] = x_u[v_index(0)] = problem_.start.velocity;
  x_l[z_index(points_ - 1)] = x_u[z_index(points_ - 1)] = problem_.target;
  x_l[v_index(points_ - 1)] = x_u[v_index(points_ - 1)] = 0.0;
  x_l[tf_index()] = 1e-3;  // tf > 0; never active on these problems
  x_u[tf_index()] = problem_.energy ? problem_.energy->deadline : 1e5;
  (void)n;
  for (Ipopt::Index r = 0; r < m; ++r) g_l[r] = g_u[r] = 0.0;
  return true;
}

bool CollocationNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                        Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                                        Ipopt::Number*) {
  if (!init_x || init_z || init_lambda) return false;
  const std::vector<double> x0 = pack(start_);
  std::copy(x0.begin(), x0.end(), x);
  (void)n;
  return true;
}

bool CollocationNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  obj_value = objective(x);
  return true;
}

bool CollocationNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  std::fill(grad_f, grad_f + n, 0.0);
  if (!problem_.energy) {
    grad_f[tf_index()] = 1.0;
    return true;
  }
  const EnergyObjective& e = *problem_.energy;
  const double tf = x[tf_index()];
  double sum = 0;
  for (int p = 0; p < points_; ++p) {
    const double w = weights_[static_cast<std::size_t>(p)], u = x[u_index(p)];
    sum += w * (e.hotel + e.thruster_power(u));
    grad_f[u_index(p)] = tf * w * thruster_power_du(e, u) / kSecondsPerHour;
  }
  grad_f[tf_index()] = sum / kSecondsPerHour;
  return true;
}

bool CollocationNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  constraints(x, g);
  return true;
}

bool CollocationNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele_jac,
                                Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    std::copy(jac_row_.begin(), jac_row_.end(), iRow);
    std::copy(jac_col_.begin(), jac_col_.end(), jCol);
    return true;
  }
  std::fill(values, values + nele_jac, 0.0);
  const double tf = x[tf_index()];
  for (const Row& row : rows_) {
    for (int i = 0; i < row.n_linear; ++i) values[row.linear[i].pos] += row.linear[i].coef;
    double quad = 0;
    for (int j = 0; j < row.n_quadrature; ++j) {
      const Quadrature& q = row.quadrature[j];
      const double v = x[v_index(q.point)];
      if (row.velocity) {
        quad += q.weight * f(v, x[u_index(q.point)]);
        values[q.v_pos] += tf * q.weight * f_v(v);
        values[q.u_pos] += tf * q.weight * inv_a_;
      } else {
        quad += q.weight * v;
        values[q.v_pos] += tf * q.weight;
      }
    }
    values[row.tf_pos] += quad;
  }
  return true;
}

bool CollocationNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
                            const Ipopt::Number* lambda, bool, Ipopt::Index nele_hess, Ipopt::Index* iRow,
                            Ipopt::Index* jCol, Ipopt::Number* values) {
  // Entry 3p: (v_p, v_p); 3p+1: (tf, v_p); 3p+2: (tf, u_p); with an energy objective 3P+p: (u_p, u_p).
  // The minimum-time objective is linear: obj_factor appears only with an energy objective.
  if (values == nullptr) {
    for (int p = 0; p < points_; ++p) {
      iRow[3 * p] = v_index(p);
      jCol[3 * p] = v_index(p);
      iRow[3 * p + 1] = tf_index();
      jCol[3 * p + 1] = v_index(p);
      iRow[3 * p + 2] = tf_index();
      jCol[3 * p + 2] = u_index(p);
      if (problem_.energy) {
        iRow[3 * points_ + p] = u_index(p);
        jCol[3 * points_ + p] = u_index(p);
      }
    }
    return true;
  }
  std::fill(values, values + nele_hess, 0.0);
  const double tf = x[tf_index()];
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const double l = lambda[r];
    for (int j = 0; j < row.n_quadrature; ++j) {
      const Quadrature& q = row.quadrature[j];
      const int p = q.point;
      if (row.velocity) {
        const double v = x[v_index(p)];
        values[3 * p] += l * tf * q.weight * f_vv(v);
        values[3 * p + 1] += l * q.weight * f_v(v);
        values[3 * p + 2] += l * q.weight * inv_a_;
      } else {
        values[3 * p + 1] += l * q.weight;
      }
    }
  }
  if (problem_.energy) {
    // The objective's part: (u_p, u_p) and (tf, u_p).
    const EnergyObjective& e = *problem_.energy;
    for (int p = 0; p < points_; ++p) {
      const double w = weights_[static_cast<std::size_t>(p)] * obj_factor / kSecondsPerHour, u = x[u_index(p)];
      values[3 * points_ + p] += tf * w * thruster_power_du2(e, u);
      values[3 * p + 2] += w * thruster_power_du(e, u);
    }
  }
  values[3 * (points_ / 2) + 1] += hessian_fault_;  // (tf, v_mid): zero unless a fault is injected
  return true;
}

void CollocationNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x,
                                       const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                                       const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                                       const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  solution_ = unpack(x);
}

// ---------------------------------------------------------------------------------------------
// Driver

namespace {

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown";
}

// Peak resident set (Linux): /proc/self/clear_refs "5" resets VmHWM to the current VmRSS.
long proc_status_kib(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string k(key);
  while (std::getline(in, line)) {
    if (line.rfind(k, 0) == 0) return std::stol(line.substr(k.size()));
  }
  return -1;
}

bool reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_app(const SolveOptions& o) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", o.print_level);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetNumericValue("tol", o.tol);
  app->Options()->SetIntegerValue("max_iter", o.max_iter);
  app->Options()->SetNumericValue("max_cpu_time", o.max_cpu_time);
  std::istringstream option_file(o.extra);  // never read an ipopt.opt from the working directory
  if (app->Initialize(option_file) != Ipopt::Solve_Succeeded) throw std::runtime_error("IPOPT init");
  return app;
}

}  // namespace

NlpSize nlp_size(Method method, int intervals) {
  Trajectory t = empty_trajectory(method, intervals);
  const Problem p = problem_set().front();
  CollocationNlp nlp(p, t);
  return {nlp.variables(), nlp.rows(), nlp.jacobian_nonzeros(), nlp.hessian_nonzeros()};
}

double objective(const Problem& problem, const Trajectory& trajectory) {
  CollocationNlp nlp(problem, trajectory);
  const std::vector<double> x = nlp.pack(trajectory);
  return nlp.objective(x.data());
}

std::vector<double> defects(const Problem& problem, const Trajectory& trajectory) {
  CollocationNlp nlp(problem, trajectory);
  const std::vector<double> x = nlp.pack(trajectory);
  std::vector<double> g(static_cast<std::size_t>(nlp.rows()));
  nlp.constraints(x.data(), g.data());
  return g;
}

SolveResult solve(const Problem& problem, const Trajectory& start, const SolveOptions& options) {
  Ipopt::SmartPtr<CollocationNlp> nlp = new CollocationNlp(problem, start, options.drag_smoothing);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_app(options);
  SolveResult result;
  result.size = {nlp->variables(), nlp->rows(), nlp->jacobian_nonzeros(), nlp->hessian_nonzeros()};

  malloc_trim(0);
  const bool rss = reset_peak_rss();
  const long rss_before = proc_status_kib("VmRSS:");
  const double cpu0 = process_cpu_ms();
  const auto t0 = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  const auto t1 = std::chrono::steady_clock::now();
  result.solve_cpu_ms = process_cpu_ms() - cpu0;
  const long rss_peak = proc_status_kib("VmHWM:");
  if (rss && rss_before >= 0 && rss_peak >= 0) result.peak_rss_kib = rss_peak - rss_before;

  result.solve_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  result.status = static_cast<int>(status);
  result.status_name = status_name(status);
  result.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  result.solution = nlp->solution();
  if (result.solution.points() == nlp->points()) {
    for (double d : defects(problem, result.solution)) result.max_defect = std::max(result.max_defect, std::abs(d));
  } else {
    result.solution = start;  // IPOPT stopped before an iterate existed
    result.converged = false;
  }
  return result;
}

int derivative_check(const Problem& problem, const Trajectory& point, std::string* log, double hessian_fault,
                     double drag_smoothing) {
  Ipopt::SmartPtr<CollocationNlp> nlp = new CollocationNlp(problem, point, drag_smoothing);
  nlp->set_hessian_fault(hessian_fault);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("max_iter", 0);
  app->Options()->SetStringValue("derivative_test", "second-order");
  app->Options()->SetNumericValue("derivative_test_tol", 1e-4);         // IPOPT's default
  app->Options()->SetNumericValue("derivative_test_perturbation", 1e-8);  // IPOPT's default
  app->Options()->SetNumericValue("point_perturbation_radius", 0.0);    // check exactly at `point`
  std::ostringstream out;
  Ipopt::SmartPtr<Ipopt::StreamJournal> journal = new Ipopt::StreamJournal("capture", Ipopt::J_WARNING);
  journal->SetOutputStream(&out);
  journal->SetAllPrintLevels(Ipopt::J_WARNING);
  app->Jnlst()->AddJournal(Ipopt::GetRawPtr(journal));
  std::istringstream no_option_file;
  if (app->Initialize(no_option_file) != Ipopt::Solve_Succeeded) return -1;
  app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  const std::string text = out.str();
  if (log) *log = text;
  if (text.find("No errors detected by derivative checker") != std::string::npos) return 0;
  const std::string key = "Derivative checker detected ";
  const auto at = text.find(key);
  if (at == std::string::npos) return -1;
  return std::stoi(text.substr(at + key.size()));
}

}  // namespace heave::collocation
