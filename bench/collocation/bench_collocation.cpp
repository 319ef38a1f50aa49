// Direct collocation (IPOPT) against heave's closed form on the same minimum-time problems, in one
// run: solve time, iterations, the minimum time found and its error, NLP size and memory, and the
// closed-form planner's own time. Prints markdown. See docs/collocation.md.
//
//   build/bench/collocation/heave_bench_collocation            # the full study (~1-2 min)
//   build/bench/collocation/heave_bench_collocation --mesh 25,100 --filter ascent
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "collocation.hpp"
#include "replay.hpp"

namespace {

using namespace heave;
using namespace heave::collocation;

// Nanoseconds per TimeOptimalPlanner::plan call: best of 7 batches.
double time_planner(const Problem& p) {
  const TimeOptimalPlanner planner(p.model, p.constraints);
  volatile double sink = 0;
  double best = 1e300;
  constexpr int kCalls = 20000;
  for (int batch = 0; batch < 7; ++batch) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kCalls; ++i) {
      // Alternate the target by a femtometre so no call can be hoisted out of the loop.
      const PlanResult r = planner.plan(p.start, p.target + (i & 1) * 1e-15);
      sink = sink + r.plan.duration();
    }
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / kCalls);
  }
  return best;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

// Least-squares slope of log|e| against log N: the observed order of convergence.
double fitted_order(const std::vector<int>& n, const std::vector<double>& e) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!(std::isfinite(e[i]) && e[i] > 0)) return NAN;
    const double x = std::log(static_cast<double>(n[i])), y = std::log(e[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    ++k;
  }
  if (k < 2) return NAN;
  return -(k * sxy - sx * sy) / (k * sxx - sx * sx);
}

long peak_rss_kib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

struct Row {
  std::string problem, method, guess;
  int n = 0;
  SolveResult result;
  double closed = 0, rel_error = 0, plan_ns = 0;
  bool verified = false;
  double margin = 0;
};

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Direct collocation with IPOPT against heave's closed-form minimum time"};
  std::vector<int> meshes{25, 50, 100, 200, 400};
  std::string filter;
  double max_cpu = 5.0;
  bool full_table = true;
  SolveOptions options;
  cli.add_option("--mesh", meshes, "mesh sizes N (intervals)")->delimiter(',');
  cli.add_option("--filter", filter, "only problems whose name contains this");
  cli.add_option("--max-cpu", max_cpu, "IPOPT max_cpu_time per solve [s]");
  cli.add_option("--smooth-drag", options.drag_smoothing,
                 "replace v|v| by v*sqrt(v^2+eps^2) in the NLP (an experiment; changes the problem)");
  cli.add_option("--ipopt", options.extra, "more IPOPT options, ipopt.opt syntax (e.g. \"mu_strategy adaptive\")");
  cli.add_flag("!--no-table", full_table, "print the summaries only");
  CLI11_PARSE(cli, argc, argv);

  const std::vector<Guess> guesses{{GuessKind::Linear, 0.5}, {GuessKind::Linear, 1.0}, {GuessKind::Linear, 3.0},
                                   {GuessKind::Naive, 1.0}, {GuessKind::ClosedForm, 1.0}};
  const std::vector<Method> methods{Method::Trapezoidal, Method::HermiteSimpson};
  options.max_cpu_time = max_cpu;
  const std::string load_before = load_average();

  const auto start = std::chrono::steady_clock::now();
  std::vector<Row> rows;
  std::map<std::string, double> plan_ns;
  for (const Problem& p : problem_set()) {
    if (!filter.empty() && p.name.find(filter) == std::string::npos) continue;
    const PlanResult closed = TimeOptimalPlanner(p.model, p.constraints).plan(p.start, p.target);
    if (!closed.ok()) {
      std::fprintf(stderr, "closed form failed on %s\n", p.name.c_str());
      return 1;
    }
    const double ns = time_planner(p);
    plan_ns[p.name] = ns;
    for (Method method : methods) {
      for (int n : meshes) {
        for (const Guess& g : guesses) {
          Row r{p.name, std::string(name(method)), g.label(), n, {}, closed.plan.duration(), 0, ns, false, 0};
          r.result = solve(p, initial_guess(p, method, n, g, closed.plan), options);
          r.rel_error = (r.result.solution.tf - r.closed) / r.closed;
          if (r.result.converged) {
            const Verdict v = verify_against_closed_form(p, r.result.solution);
            r.verified = v.ok();
            r.margin = v.margin;
          }
          rows.push_back(r);
        }
      }
    }
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("# Direct collocation (IPOPT, MUMPS) vs heave's closed form\n\n");
  std::printf("IPOPT defaults except tol = %g, max_iter = %d, max_cpu_time = %g s; exact Hessian%s%s%s. "
              "Solve time is the wall time of OptimizeTNLP; heave's time is one TimeOptimalPlanner::plan "
              "call (best of 7 x 20000). Solve ms: wall time (process CPU time). Relative error = (tf_NLP - tf_closed)/tf_closed. Replay margin = "
              "t_stop - T*(z_stop) of the NLP's control replayed on the plant (RK4), >= 0 if no admissible "
              "control beats the closed form. dRSS = rise of the peak resident set during the solve (the "
              "first solve includes IPOPT's one-time start-up). Load average before/after: %s / %s.\n\n",
              options.tol, options.max_iter, options.max_cpu_time,
              options.drag_smoothing > 0 ? fmt("; drag smoothed, eps = %g m/s", options.drag_smoothing).c_str() : "",
              options.extra.empty() ? "" : "; extra options: ", options.extra.c_str(), load_before.c_str(),
              load_average().c_str());

  if (full_table) {
    std::printf("| problem | method | N | guess | status | iter | solve ms wall (CPU) | tf NLP (s) | tf closed (s) | rel. error "
                "| replay margin (s) | n / nnz(J) / nnz(H) | dRSS KiB | heave plan ns |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
      const SolveResult& s = r.result;
      std::printf("| %s | %s | %d | %s | %s | %d | %.1f (%.1f) | %s | %.6f | %s | %s | %d / %d / %d | %ld | %.0f |\n",
                  r.problem.c_str(), r.method.c_str(), r.n, r.guess.c_str(),
                  s.converged ? (s.status == 0 ? "ok" : "acceptable") : s.status_name.c_str(), s.iterations,
                  s.solve_ms, s.solve_cpu_ms, s.converged ? fmt("%.6f", s.solution.tf).c_str() : "-", r.closed,
                  s.converged ? fmt("%+.2e", r.rel_error).c_str() : "-",
                  s.converged ? (r.verified ? fmt("%+.1e", r.margin).c_str() : "no rest") : "-",
                  s.size.variables, s.size.jacobian_nonzeros, s.size.hessian_nonzeros, s.peak_rss_kib, r.plan_ns);
    }
    std::printf("\n");
  }

  // Convergence with N from the 1x linear guess (closed-form warm start when that failed).
  std::printf("## Error of the NLP's tf against the closed form, by mesh (guess lin 1x, else naive)\n\n"
              "Signed relative error; fitted order = least-squares slope of -log|error| against log N.\n\n");
  std::printf("| problem | method |");
  for (int n : meshes) std::printf(" N=%d |", n);
  std::printf(" fitted order |\n|---|---|");
  for (std::size_t i = 0; i < meshes.size(); ++i) std::printf("---|");
  std::printf("---|\n");
  for (const auto& [pname, ns] : plan_ns) {
    (void)ns;
    for (Method method : methods) {
      std::printf("| %s | %s |", pname.c_str(), std::string(name(method)).c_str());
      std::vector<double> errs;
      for (int n : meshes) {
        const Row* hit = nullptr;
        const Row* naive = nullptr;
        for (const Row& r : rows) {
          if (r.problem == pname && r.method == name(method) && r.n == n && r.guess == "lin 1x") hit = &r;
          if (r.problem == pname && r.method == name(method) && r.n == n && r.guess == "naive") naive = &r;
        }
        const bool fallback = !(hit && hit->result.converged) && naive && naive->result.converged;
        if (fallback) hit = naive;
        if (hit && hit->result.converged) {
          std::printf(" %+.2e%s |", hit->rel_error, fallback ? " (naive)" : "");
          errs.push_back(std::abs(hit->rel_error));
        } else {
          std::printf(" fail |");
          errs.push_back(NAN);
        }
      }
      const double order = fitted_order(meshes, errs);
      if (std::isfinite(order)) {
        std::printf(" %.1f |\n", order);
      } else {
        std::printf(" - |\n");
      }
    }
  }

  std::printf("\n## Convergence failures\n\n");
  int failures = 0, converged = 0, undercuts = 0, unverified = 0;
  double worst_undercut = 0, min_margin = 1e300;
  std::map<std::string, std::vector<const Row*>> failed;  // by problem, method, guess, status
  std::vector<std::string> failed_order;
  for (const Row& r : rows) {
    if (!r.result.converged) {
      ++failures;
      const std::string key = r.problem + ", " + r.method + ", guess " + r.guess + ": " + r.result.status_name;
      if (!failed.count(key)) failed_order.push_back(key);
      failed[key].push_back(&r);
      continue;
    }
    ++converged;
    if (r.rel_error < 0) {
      ++undercuts;
      worst_undercut = std::min(worst_undercut, r.rel_error);
    }
    if (!r.verified) ++unverified;
    else min_margin = std::min(min_margin, r.margin);
  }
  for (const std::string& key : failed_order) {
    std::string ns, its, ms;
    for (const Row* r : failed[key]) {
      ns += (ns.empty() ? "" : ",") + std::to_string(r->n);
      its += (its.empty() ? "" : ",") + std::to_string(r->result.iterations);
      ms += (ms.empty() ? "" : ",") + fmt("%.0f", r->result.solve_ms);
    }
    std::printf("- %s at N = %s (iterations %s; ms %s)\n", key.c_str(), ns.c_str(), its.c_str(), ms.c_str());
  }
  if (failures == 0) std::printf("none\n");
  std::printf("\n%d of %zu solves converged, %d failed.\n", converged, rows.size(), failures);

  std::printf("\n## Below the closed form?\n\n");
  std::printf("%d converged solves returned tf below the closed form (worst relative %+.2e); "
              "smallest replay margin %+.2e s (%d replays did not come to rest).\n",
              undercuts, worst_undercut, min_margin, unverified);

  std::printf("\n## Speed (converged solves)\n\n| problem | heave plan ns | NLP median ms wall (CPU) | NLP min ms "
              "| NLP max ms | NLP/closed form, median CPU | NLP/closed form, fastest |\n|---|---|---|---|---|---|---|\n");
  for (const auto& [pname, ns] : plan_ns) {
    std::vector<double> ms, cpu;
    for (const Row& r : rows) {
      if (r.problem == pname && r.result.converged) {
        ms.push_back(r.result.solve_ms);
        cpu.push_back(r.result.solve_cpu_ms);
      }
    }
    if (ms.empty()) continue;
    const double fastest = *std::min_element(ms.begin(), ms.end());
    std::printf("| %s | %.0f | %.1f (%.1f) | %.1f | %.1f | %.1e | %.1e |\n", pname.c_str(), ns, median(ms), median(cpu),
                fastest, *std::max_element(ms.begin(), ms.end()), median(cpu) * 1e6 / ns, fastest * 1e6 / ns);
  }
  for (Method method : methods) {
    for (int n : meshes) {
      std::vector<double> ms, cpu, it, rss;
      for (const Row& r : rows) {
        if (r.method == name(method) && r.n == n && r.result.converged) {
          ms.push_back(r.result.solve_ms);
          cpu.push_back(r.result.solve_cpu_ms);
          it.push_back(r.result.iterations);
          rss.push_back(static_cast<double>(r.result.peak_rss_kib));
        }
      }
      if (!ms.empty()) {
        const NlpSize sz = nlp_size(method, n);
        std::printf("\n- %s N=%d: median %.1f ms wall, %.1f ms CPU, %.0f iterations, peak RSS rise %.0f KiB over %zu "
                    "converged solves (n = %d, m = %d, nnz J = %d, nnz H = %d)",
                    std::string(name(method)).c_str(), n, median(ms), median(cpu), median(it), median(rss), ms.size(),
                    sz.variables, sz.constraints, sz.jacobian_nonzeros, sz.hessian_nonzeros);
      }
    }
  }
  std::printf("\n\nPeak resident set of the whole run: %ld KiB. Total run time %.1f s.\n", peak_rss_kib(), total_s);
  return 0;
}
