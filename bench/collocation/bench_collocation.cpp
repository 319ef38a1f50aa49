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
  cli.add_option("--mesh", meshes, "mesh sizes N (intervals)")->delimiter(',');
  cli.add_option("--filter", filter, "only problems whose name contains this");
  cli.add_option("--max-cpu", max_cpu, "IPOPT max_cpu_time per solve [s]");
  cli.add_flag("!--no-table", full_table, "print the summaries only");
  CLI11_PARSE(cli, argc, argv);

  const std::vector<Guess> guesses{{GuessKind::Linear, 0.5}, {GuessKind::Linear, 1.0}, {GuessKind::Linear, 3.0},
                                   {GuessKind::Naive, 1.0}, {GuessKind::ClosedForm, 1.0}};
  const std::vector<Method> methods{Method::Trapezoidal, Method::HermiteSimpson};
  SolveOptions options;
  options.max_cpu_time = max_cpu;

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

  std::printf("# Direct collocation (IPOPT %s) vs heave's closed form\n\n", "3.11, MUMPS");
  std::printf("IPOPT defaults except tol = %g, max_iter = %d, max_cpu_time = %g s; exact Hessian. "
              "Solve time is the wall time of OptimizeTNLP; heave's time is one TimeOptimalPlanner::plan "
              "call (best of 7 x 20000). Relative error = (tf_NLP - tf_closed)/tf_closed. Replay margin = "
              "t_stop - T*(z_stop) of the NLP's control replayed on the plant (RK4), >= 0 if no admissible "
              "control beats the closed form. dRSS = rise of the peak resident set during the solve.\n\n",
              options.tol, options.max_iter, options.max_cpu_time);

  if (full_table) {
    std::printf("| problem | method | N | guess | status | iter | solve ms | tf NLP (s) | tf closed (s) | rel. error "
                "| replay margin (s) | n / nnz(J) / nnz(H) | dRSS KiB | heave plan ns |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
      const SolveResult& s = r.result;
      std::printf("| %s | %s | %d | %s | %s | %d | %.1f | %s | %.6f | %s | %s | %d / %d / %d | %ld | %.0f |\n",
                  r.problem.c_str(), r.method.c_str(), r.n, r.guess.c_str(),
                  s.converged ? (s.status == 0 ? "ok" : "acceptable") : s.status_name.c_str(), s.iterations,
                  s.solve_ms, s.converged ? fmt("%.6f", s.solution.tf).c_str() : "-", r.closed,
                  s.converged ? fmt("%+.2e", r.rel_error).c_str() : "-",
                  s.converged ? (r.verified ? fmt("%+.1e", r.margin).c_str() : "no rest") : "-",
                  s.size.variables, s.size.jacobian_nonzeros, s.size.hessian_nonzeros, s.peak_rss_kib, r.plan_ns);
    }
    std::printf("\n");
  }

  // Convergence with N from the 1x linear guess (closed-form warm start when that failed).
  std::printf("## Error of the NLP's tf against the closed form, by mesh (guess lin 1x)\n\n");
  std::printf("| problem | method |");
  for (int n : meshes) std::printf(" N=%d |", n);
  std::printf(" observed order (last doubling) |\n|---|---|");
  for (std::size_t i = 0; i < meshes.size(); ++i) std::printf("---|");
  std::printf("---|\n");
  for (const auto& [pname, ns] : plan_ns) {
    (void)ns;
    for (Method method : methods) {
      std::printf("| %s | %s |", pname.c_str(), std::string(name(method)).c_str());
      std::vector<double> errs;
      for (int n : meshes) {
        const Row* hit = nullptr;
        for (const Row& r : rows) {
          if (r.problem == pname && r.method == name(method) && r.n == n && r.guess == "lin 1x") hit = &r;
        }
        if (hit && hit->result.converged) {
          std::printf(" %+.2e |", hit->rel_error);
          errs.push_back(std::abs(hit->rel_error));
        } else {
          std::printf(" fail |");
          errs.push_back(NAN);
        }
      }
      const std::size_t k = errs.size();
      const bool doubling = k >= 2 && meshes[k - 1] == 2 * meshes[k - 2];
      if (doubling && std::isfinite(errs[k - 1]) && std::isfinite(errs[k - 2]) && errs[k - 1] > 0) {
        std::printf(" %.2f |\n", std::log2(errs[k - 2] / errs[k - 1]));
      } else {
        std::printf(" - |\n");
      }
    }
  }

  std::printf("\n## Convergence failures\n\n");
  int failures = 0, converged = 0, undercuts = 0, unverified = 0;
  double worst_undercut = 0, min_margin = 1e300;
  for (const Row& r : rows) {
    if (!r.result.converged) {
      ++failures;
      std::printf("- %s, %s, N=%d, guess %s: %s after %d iterations, %.0f ms\n", r.problem.c_str(), r.method.c_str(),
                  r.n, r.guess.c_str(), r.result.status_name.c_str(), r.result.iterations, r.result.solve_ms);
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
  if (failures == 0) std::printf("none\n");
  std::printf("\n%d of %zu solves converged, %d failed.\n", converged, rows.size(), failures);

  std::printf("\n## Below the closed form?\n\n");
  std::printf("%d converged solves returned tf below the closed form (worst relative %+.2e); "
              "smallest replay margin %+.2e s (%d replays did not come to rest).\n",
              undercuts, worst_undercut, min_margin, unverified);

  std::printf("\n## Speed\n\n| problem | heave plan ns | NLP median ms (converged) | NLP min ms | NLP max ms | "
              "median ratio NLP/closed |\n|---|---|---|---|---|---|\n");
  std::vector<double> all_ms;
  for (const auto& [pname, ns] : plan_ns) {
    std::vector<double> ms;
    for (const Row& r : rows) {
      if (r.problem == pname && r.result.converged) ms.push_back(r.result.solve_ms);
    }
    all_ms.insert(all_ms.end(), ms.begin(), ms.end());
    if (ms.empty()) continue;
    const double med = median(ms);
    std::printf("| %s | %.0f | %.1f | %.1f | %.1f | %.1e |\n", pname.c_str(), ns, med,
                *std::min_element(ms.begin(), ms.end()), *std::max_element(ms.begin(), ms.end()), med * 1e6 / ns);
  }
  for (Method method : methods) {
    for (int n : meshes) {
      std::vector<double> ms;
      for (const Row& r : rows) {
        if (r.method == name(method) && r.n == n && r.result.converged) ms.push_back(r.result.solve_ms);
      }
      if (!ms.empty()) {
        const NlpSize sz = nlp_size(method, n);
        std::printf("\n- %s N=%d: median %.1f ms over %zu converged solves (n = %d, m = %d, nnz J = %d, nnz H = %d)",
                    std::string(name(method)).c_str(), n, median(ms), ms.size(), sz.variables, sz.constraints,
                    sz.jacobian_nonzeros, sz.hessian_nonzeros);
      }
    }
  }
  std::printf("\n\nPeak resident set of the whole run: %ld KiB. Total run time %.1f s.\n", peak_rss_kib(), total_s);
  return 0;
}
