#pragma once
// The collocation NLP as an Ipopt::TNLP (internal to bench/collocation; collocation.hpp is the
// interface).
//
// Variables, point by point (banded KKT matrix): x = [z_0 v_0 u_0  z_1 v_1 u_1 ... z_{P-1} v_{P-1}
// u_{P-1}  tf], P points (collocation.hpp). With f(v, u) = (u - N - b*v|v|)/a, every collocation
// row has the form
//
//     g_r(x) = sum_i c_ri * x_i  +  tf * sum_j w_rj * phi_r(p_j)
//
// with phi_r = v (rows of the z equation) or phi_r = f(v, u) (rows of the v equation), and constant
// coefficients c, w (the w carry the 1/N of h = tf/N and the quadrature weights):
//
//   trapezoidal, interval k (points k, k+1):
//     z_{k+1} - z_k - tf/(2N) (phi_k + phi_{k+1})
//   Hermite-Simpson (separated form), interval k (points a = 2k, m = 2k+1, b = 2k+2):
//     interpolation  x_m - (x_a + x_b)/2 - tf/(8N) (phi_a - phi_b)
//     Simpson        x_b - x_a - tf/(6N) (phi_a + 4 phi_m + phi_b)
//
// First derivatives of a row: c_ri for the linear part; tf*w for v_p (z rows); tf*w*f_v(v_p) for v_p
// and tf*w/a for u_p (v rows); sum_j w_rj*phi_r(p_j) for tf.
// Second derivatives (only v rows are nonlinear in the states; tf multiplies everything):
//   d2/dv_p^2  = tf*w*f_vv(v_p)        d2/dtf dv_p = w (z rows), w*f_v(v_p) (v rows)
//   d2/dtf du_p = w/a (v rows)         all others zero (f is linear in u; tf enters linearly)
// with f_v = -2 b |v| / a and f_vv = -2 b sign(v) / a. v|v| is C^1: f_vv jumps at v = 0, where we
// return 0 (the mean of the one-sided values). The Hessian of the Lagrangian therefore has three
// nonzeros per point: (v_p, v_p), (tf, v_p), (tf, u_p). The objective tf is linear.
//
// With an energy objective (Problem::energy) the objective is tf * sum_p W_p (h + P(u_p)) / 3600, W_p the
// method's quadrature weights over tau (trapezoidal 1/(2N) at the ends, 1/N inside; Hermite-Simpson
// 1/(6N) at the ends, 2/(6N) at inner nodes, 4/(6N) at midpoints), P(u) = c ((u^2 + eps^2)^0.75 - eps^1.5):
//   d/du_p = tf W_p P'(u_p) / 3600,  d/dtf = sum_p W_p (h + P(u_p)) / 3600,
//   d2/du_p^2 = tf W_p P''(u_p) / 3600,  d2/dtf du_p = W_p P'(u_p) / 3600,
//   P' = 1.5 c u s^-0.25,  P'' = 1.5 c (0.5 u^2 + eps^2) s^-1.25,  s = u^2 + eps^2;
// the Hessian gains one entry per point, (u_p, u_p), after the 3P entries of the constraints.
//
// Optionally (drag_smoothing = eps > 0) v|v| is replaced by the C^infinity v*sqrt(v^2 + eps^2), with
// f_v = -b (s + v^2/s)/a and f_vv = -b (3v/s - v^3/s^3)/a, s = sqrt(v^2 + eps^2). It adds drag
// (a force below b*eps^2/2) and so changes the problem; it is for experiments only.
#include <IpTNLP.hpp>

#include <cmath>
#include <vector>

#include "collocation.hpp"

namespace heave::collocation {

class CollocationNlp : public Ipopt::TNLP {
 public:
  CollocationNlp(const Problem& problem, const Trajectory& start, double drag_smoothing = 0.0);

  // Layout.
  int points() const { return points_; }
  int variables() const { return 3 * points_ + 1; }
  int rows() const { return static_cast<int>(rows_.size()); }
  int jacobian_nonzeros() const { return static_cast<int>(jac_row_.size()); }
  int hessian_nonzeros() const { return (problem_.energy ? 4 : 3) * points_; }
  static int z_index(int p) { return 3 * p; }
  static int v_index(int p) { return 3 * p + 1; }
  static int u_index(int p) { return 3 * p + 2; }
  int tf_index() const { return 3 * points_; }

  std::vector<double> pack(const Trajectory& t) const;
  Trajectory unpack(const double* x) const;
  void constraints(const double* x, double* g) const;
  double objective(const double* x) const;

  const Trajectory& solution() const { return solution_; }
  void set_hessian_fault(double fault) { hessian_fault_ = fault; }

  // Ipopt::TNLP
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number obj_value,
                         const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  struct Linear {
    int var = 0;
    double coef = 0;
    int pos = 0;  // index into the Jacobian values
  };
  struct Quadrature {
    int point = 0;
    double weight = 0;
    int v_pos = 0;   // Jacobian position of d/dv_point
    int u_pos = -1;  // of d/du_point (v rows only)
  };
  struct Row {
    bool velocity = false;  // phi = f(v, u) (true) or v (false)
    int n_linear = 0;
    Linear linear[3];
    int n_quadrature = 0;
    Quadrature quadrature[3];
    int tf_pos = 0;
  };

  void add_row(bool velocity, std::initializer_list<std::pair<int, double>> linear,
               std::initializer_list<std::pair<int, double>> quadrature);
  double drag(double v) const {  // v|v| or v*sqrt(v^2 + eps^2)
    return eps_ == 0 ? v * std::abs(v) : v * std::sqrt(v * v + eps_ * eps_);
  }
  double drag_v(double v) const {
    if (eps_ == 0) return 2.0 * std::abs(v);
    const double s = std::sqrt(v * v + eps_ * eps_);
    return s + v * v / s;
  }
  double drag_vv(double v) const {
    if (eps_ == 0) return v > 0 ? 2.0 : v < 0 ? -2.0 : 0.0;
    const double s = std::sqrt(v * v + eps_ * eps_);
    return 3.0 * v / s - v * v * v / (s * s * s);
  }
  double f(double v, double u) const { return (u - n_ - b_ * drag(v)) * inv_a_; }
  double f_v(double v) const { return -b_ * drag_v(v) * inv_a_; }
  double f_vv(double v) const { return -b_ * drag_vv(v) * inv_a_; }

  Problem problem_;
  Trajectory start_;
  Method method_;
  int intervals_;
  int points_;
  double inv_a_, b_, n_, eps_;
  std::vector<Row> rows_;
  std::vector<double> weights_;  // W_p, the quadrature weights over tau of the energy objective
  std::vector<int> jac_row_, jac_col_;
  double hessian_fault_ = 0;
  Trajectory solution_;
};

}  // namespace heave::collocation
