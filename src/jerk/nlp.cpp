// The direct transcription of the jerk-limited problem, solved by Ipopt.
//
// Unknowns (scaled: length unit L = path length, time unit T = time_scale):
// per node i sdot_i, sddot_i; per stage k its duration h_k and jerk v_k, laid out
// [sdot_0, sddot_0, h_0, v_0, sdot_1, ...,  sdot_n, sddot_n]. Constraints per
// stage: the exact end state of constant jerk (3 equalities), the one-sided joint
// jerks at both ends (phi_sss of the stage's spline piece); per inner node (and
// per moving end): the joint accelerations and torques. Velocity limits and the
// profile bound sdot directly; an end at rest fixes sdot = sddot = 0 there, a
// moving end its speed (and its acceleration, where stated). Objective: sum h_k.
#include "jerk/detail.hpp"
#include "stop.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>

namespace twolink::jerk {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kNoBound = 1e20;  // above Ipopt's nlp_upper_bound_inf (1e19): no bound
constexpr int kStageRows = 7;      // 3 state equations, 2 joints x 2 ends of jerk
constexpr int kStageJacobian = 25;
constexpr int kBlockHessian = 6;
constexpr double kWarmMu = 1e-6;    // barrier parameter of a warm start: near the last solution's
constexpr double kWarmPush = 1e-6;  // how far a warm start is moved inside its bounds (relative) //
                                    // (sd,sd) (u,sd) (h,sd) (h,u) (h,h) (v,h) of one block

class Transcription : public Ipopt::TNLP {
 public:
  Transcription(const Problem& problem, const Grid& grid, const Tightening& tightening,
                const Iterate& start, double time_scale, const Multipliers* warm,
                std::chrono::steady_clock::time_point deadline)
      : deadline_(deadline), grid_(grid), tight_(tightening), start_(start), warm_(warm),
        n_(grid.stages()), ends_(problem.ends), first_(problem.ends.moving(0) ? 0 : 1),
        last_(problem.ends.moving(1) ? grid.stages() : grid.stages() - 1),
        torque_(problem.limits.torque.has_value()),
        length_(grid.nodes.back().s - grid.nodes.front().s), time_(time_scale),
        path_(grid, length_, time_) {
    const double T = time_;
    acc_ = problem.limits.acceleration * (T * T);
    jerk_ = problem.jerk * (T * T * T);
    if (torque_) torque_limit_ = *problem.limits.torque;
  }

  Iterate solution;
  Multipliers multipliers;
  Ipopt::SolverReturn status = Ipopt::UNASSIGNED;

  int node_rows() const { return torque_ ? 4 : 2; }
  Index idx(std::size_t i, int which) const {
    return static_cast<Index>(4 * i) + which;
  }  // 0 sd 1 u 2 h 3 v

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Index>(4 * n_ + 2);
    m = static_cast<Index>(kStageRows * n_ + node_rows() * row_nodes());
    nnz_jac = static_cast<Index>(kStageJacobian * n_) +
              static_cast<Index>(2 * node_rows()) * static_cast<Index>(row_nodes());
    nnz_h = static_cast<Index>(kBlockHessian * n_ + 2);
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    const double speed = time_ / length_, acceleration = time_ * time_ / length_;
    for (std::size_t i = 0; i <= n_; ++i) {
      const bool end = i == 0 || i == n_;
      xl[idx(i, 0)] = 0.0;
      xu[idx(i, 0)] = end ? 0.0 : grid_.nodes[i].cap * tight_.cap[i] * speed;
      xl[idx(i, 1)] = end ? 0.0 : -kNoBound;
      xu[idx(i, 1)] = end ? 0.0 : kNoBound;
      const std::size_t e = i == 0 ? 0 : 1;
      if (end && ends_.moving(e)) {
        xl[idx(i, 0)] = xu[idx(i, 0)] = ends_.sdot[e] * speed;
        const auto& a = ends_.sddot[e];
        xl[idx(i, 1)] = a ? *a * acceleration : -kNoBound;
        xu[idx(i, 1)] = a ? *a * acceleration : kNoBound;
      }
      if (i == n_) break;
      xl[idx(i, 2)] = 0.0;
      xu[idx(i, 2)] = kNoBound;
      xl[idx(i, 3)] = -kNoBound;
      xu[idx(i, 3)] = kNoBound;
    }
    for (std::size_t k = 0; k < n_; ++k) {
      Number* l = gl + kStageRows * k;
      Number* u = gu + kStageRows * k;
      for (int r = 0; r < 3; ++r) l[r] = u[r] = 0.0;
      for (int j = 0; j < 2; ++j) {
        const double jl = jerk_[j] * tight_.jerk[k][j];
        l[3 + j] = l[5 + j] = -jl;
        u[3 + j] = u[5 + j] = jl;
      }
    }
    for (std::size_t i = first_; i <= last_; ++i) {
      Number* l = gl + node_row(i);
      Number* u = gu + node_row(i);
      for (int j = 0; j < 2; ++j) {
        const double al = acc_[j] * tight_.acceleration[i][j];
        l[j] = -al;
        u[j] = al;
        if (torque_) {
          const double tl = torque_limit_[j] * tight_.torque[i][j];
          l[2 + j] = -tl - grid_.nodes[i].g[j];
          u[2 + j] = tl - grid_.nodes[i].g[j];
        }
      }
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool init_z, Number* z_l, Number* z_u, Index m,
                          bool init_lambda, Number* lambda) override {
    if (init_z || init_lambda) {
      if (!warm_ || warm_->z_lower.size() != static_cast<std::size_t>(n) ||
          warm_->lambda.size() != static_cast<std::size_t>(m))
        return false;
      if (init_z) {
        std::copy(warm_->z_lower.begin(), warm_->z_lower.end(), z_l);
        std::copy(warm_->z_upper.begin(), warm_->z_upper.end(), z_u);
      }
      if (init_lambda) std::copy(warm_->lambda.begin(), warm_->lambda.end(), lambda);
    }
    const double L = length_, T = time_;
    for (std::size_t i = 0; i <= n_; ++i) {
      x[idx(i, 0)] = start_.sdot[i] * T / L;
      x[idx(i, 1)] = start_.sddot[i] * T * T / L;
      if (i == n_) break;
      x[idx(i, 2)] = start_.h[i] / T;
      x[idx(i, 3)] = start_.v[i] * T * T * T / L;
    }
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = 0.0;
    for (std::size_t k = 0; k < n_; ++k) f += x[idx(k, 2)];
    return true;
  }

  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    std::fill(g, g + n, 0.0);
    for (std::size_t k = 0; k < n_; ++k) g[idx(k, 2)] = 1.0;
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    for (std::size_t k = 0; k < n_; ++k) {
      const double sd = x[idx(k, 0)], u = x[idx(k, 1)], h = x[idx(k, 2)], v = x[idx(k, 3)];
      const double sd1 = x[idx(k + 1, 0)], u1 = x[idx(k + 1, 1)];
      Number* r = g + kStageRows * k;
      r[0] = ((v * h / 6.0 + 0.5 * u) * h + sd) * h - grid_.step(k) / length_;
      r[1] = (0.5 * v * h + u) * h + sd - sd1;
      r[2] = u + v * h - u1;
      for (int j = 0; j < 2; ++j) {
        r[3 + j] =
            path_.d1[k][j] * v + 3.0 * path_.d2[k][j] * sd * u + path_.d3[k][j] * sd * sd * sd;
        r[5 + j] = path_.d1[k + 1][j] * v + 3.0 * path_.d2[k + 1][j] * sd1 * u1 +
                   path_.d3[k][j] * sd1 * sd1 * sd1;
      }
    }
    for (std::size_t i = first_; i <= last_; ++i) {
      const double sd = x[idx(i, 0)], u = x[idx(i, 1)];
      Number* r = g + node_row(i);
      for (int j = 0; j < 2; ++j) {
        r[j] = path_.d1[i][j] * u + path_.d2[i][j] * sd * sd;
        if (torque_) r[2 + j] = path_.A[i][j] * u + path_.B[i][j] * sd * sd;
      }
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* row, Index* col,
                  Number* val) override {
    Index e = 0;
    const auto put = [&](Index r, Index c, double value) {
      if (val)
        val[e] = value;
      else {
        row[e] = r;
        col[e] = c;
      }
      ++e;
    };
    const auto at = [&](Index i) { return x ? x[i] : 0.0; };
    for (std::size_t k = 0; k < n_; ++k) {
      const Index r = static_cast<Index>(kStageRows * k);
      const Index isd = idx(k, 0), iu = idx(k, 1), ih = idx(k, 2), iv = idx(k, 3),
                  isd1 = idx(k + 1, 0), iu1 = idx(k + 1, 1);
      const double sd = at(isd), u = at(iu), h = at(ih), v = at(iv), sd1 = at(isd1), u1 = at(iu1);
      put(r, isd, h);
      put(r, iu, 0.5 * h * h);
      put(r, ih, sd + u * h + 0.5 * v * h * h);
      put(r, iv, h * h * h / 6.0);
      put(r + 1, isd, 1.0);
      put(r + 1, iu, h);
      put(r + 1, ih, u + v * h);
      put(r + 1, iv, 0.5 * h * h);
      put(r + 1, isd1, -1.0);
      put(r + 2, iu, 1.0);
      put(r + 2, ih, v);
      put(r + 2, iv, h);
      put(r + 2, iu1, -1.0);
      for (int j = 0; j < 2; ++j) {
        const double d2 = path_.d2[k][j], d3 = path_.d3[k][j], e2 = path_.d2[k + 1][j];
        put(r + 3 + j, isd, 3.0 * d2 * u + 3.0 * d3 * sd * sd);
        put(r + 3 + j, iu, 3.0 * d2 * sd);
        put(r + 3 + j, iv, path_.d1[k][j]);
        put(r + 5 + j, iv, path_.d1[k + 1][j]);
        put(r + 5 + j, isd1, 3.0 * e2 * u1 + 3.0 * d3 * sd1 * sd1);
        put(r + 5 + j, iu1, 3.0 * e2 * sd1);
      }
    }
    for (std::size_t i = first_; i <= last_; ++i) {
      const Index r = node_row(i), isd = idx(i, 0), iu = idx(i, 1);
      const double sd = at(isd);
      for (int j = 0; j < 2; ++j) {
        put(r + j, isd, 2.0 * path_.d2[i][j] * sd);
        put(r + j, iu, path_.d1[i][j]);
        if (torque_) {
          put(r + 2 + j, isd, 2.0 * path_.B[i][j] * sd);
          put(r + 2 + j, iu, path_.A[i][j]);
        }
      }
    }
    return true;
  }

  bool eval_h(Index n, const Number* x, bool, Number sigma, Index, const Number* lambda, bool,
              Index nnz, Index* row, Index* col, Number* val) override {
    (void)n;
    (void)sigma;  // the objective is linear
    // Entry e of block b: (sd,sd) (u,sd) (h,sd) (h,u) (h,h) (v,h); the last block has the first
    // two.
    const auto entry = [](std::size_t b, int e) {
      return static_cast<Index>(kBlockHessian * b) + e;
    };
    if (!val) {
      static constexpr int kRow[kBlockHessian] = {0, 1, 2, 2, 2, 3};
      static constexpr int kCol[kBlockHessian] = {0, 0, 0, 1, 2, 2};
      for (std::size_t b = 0; b <= n_; ++b)
        for (int e = 0; e < (b == n_ ? 2 : kBlockHessian); ++e) {
          row[entry(b, e)] = idx(b, kRow[e]);
          col[entry(b, e)] = idx(b, kCol[e]);
        }
      return true;
    }
    std::fill(val, val + nnz, 0.0);
    for (std::size_t k = 0; k < n_; ++k) {
      const double sd = x[idx(k, 0)], u = x[idx(k, 1)], h = x[idx(k, 2)], v = x[idx(k, 3)];
      const double sd1 = x[idx(k + 1, 0)];
      const Number* l = lambda + kStageRows * k;
      val[entry(k, 2)] += l[0];
      val[entry(k, 3)] += l[0] * h + l[1];
      val[entry(k, 4)] += l[0] * (u + v * h) + l[1] * v;
      val[entry(k, 5)] += l[0] * 0.5 * h * h + l[1] * h + l[2];
      for (int j = 0; j < 2; ++j) {
        val[entry(k, 0)] += l[3 + j] * 6.0 * path_.d3[k][j] * sd;
        val[entry(k, 1)] += l[3 + j] * 3.0 * path_.d2[k][j];
        val[entry(k + 1, 0)] += l[5 + j] * 6.0 * path_.d3[k][j] * sd1;
        val[entry(k + 1, 1)] += l[5 + j] * 3.0 * path_.d2[k + 1][j];
      }
    }
    for (std::size_t i = first_; i <= last_; ++i) {
      const Number* l = lambda + node_row(i);
      for (int j = 0; j < 2; ++j) {
        val[entry(i, 0)] += l[j] * 2.0 * path_.d2[i][j];
        if (torque_) val[entry(i, 0)] += l[2 + j] * 2.0 * path_.B[i][j];
      }
    }
    return true;
  }

  // Ipopt cannot be unwound by an exception: it is asked to stop, and the
  // caller's check_stop after the solve ends the plan (or the deadline's
  // USER_REQUESTED_STOP the solve).
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    return !twolink::detail::stop_requested() && std::chrono::steady_clock::now() <= deadline_;
  }

  void finalize_solution(Ipopt::SolverReturn s, Index n, const Number* x, const Number* z_l,
                         const Number* z_u, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status = s;
    multipliers.z_lower.assign(z_l, z_l + n);
    multipliers.z_upper.assign(z_u, z_u + n);
    multipliers.lambda.assign(lambda, lambda + m);
    const double L = length_, T = time_;
    solution.sdot.resize(n_ + 1);
    solution.sddot.resize(n_ + 1);
    solution.h.resize(n_);
    solution.v.resize(n_);
    for (std::size_t i = 0; i <= n_; ++i) {
      solution.sdot[i] = x[idx(i, 0)] * L / T;
      solution.sddot[i] = x[idx(i, 1)] * L / (T * T);
      if (i == n_) break;
      solution.h[i] = x[idx(i, 2)] * T;
      solution.v[i] = x[idx(i, 3)] * L / (T * T * T);
    }
  }

 private:
  Index node_row(std::size_t i) const {
    return static_cast<Index>(kStageRows * n_ + node_rows() * (i - first_));
  }
  std::size_t row_nodes() const { return last_ + 1 - first_; }  // nodes with rows

  const std::chrono::steady_clock::time_point deadline_;
  const Grid& grid_;
  const Tightening& tight_;
  const Iterate& start_;
  const Multipliers* warm_;
  std::size_t n_;
  EndConditions ends_;
  std::size_t first_, last_;  // the first and last node with acceleration and torque rows
  bool torque_;
  double length_, time_;
  ScaledPath path_;
  Vec2 acc_, jerk_, torque_limit_{0.0, 0.0};
};

std::string describe(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS: return "Ipopt: optimal solution found";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "Ipopt: solved to acceptable level";
    case Ipopt::MAXITER_EXCEEDED: return "Ipopt: maximum number of iterations exceeded";
    case Ipopt::STOP_AT_TINY_STEP: return "Ipopt: search direction becomes too small";
    case Ipopt::LOCAL_INFEASIBILITY: return "Ipopt: converged to a locally infeasible point";
    case Ipopt::RESTORATION_FAILURE: return "Ipopt: restoration phase failed";
    case Ipopt::DIVERGING_ITERATES: return "Ipopt: iterates diverging";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "Ipopt: error in step computation";
    case Ipopt::USER_REQUESTED_STOP: return "Ipopt: stopped at the time limit";
    case Ipopt::INVALID_NUMBER_DETECTED:
      return "Ipopt: invalid number in the NLP function or derivative";
    default: return "Ipopt: failed (status " + std::to_string(static_cast<int>(s)) + ")";
  }
}

}  // namespace

void solve_nlp(const Problem& problem, const Grid& grid, const Tightening& tightening,
               const Iterate& start, double time_scale, const JerkSolverSettings& settings,
               const Multipliers* warm, NlpOutcome& out) {
  // Debian's Ipopt solves with sequential MUMPS, whose state is global: two solves
  // on two threads (plan_many) aborted the process ("MPI_ABORT called"). One at a
  // time; the interior point of ipm.cpp, the usual solver, runs in parallel.
  static std::mutex ipopt_mutex;
  const std::lock_guard lock(ipopt_mutex);
  Ipopt::SmartPtr<Transcription> nlp =
      new Transcription(problem, grid, tightening, start, time_scale, warm, settings.deadline);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  std::istringstream no_options_file("");
  out.reset();
  out.solver = JerkSolver::ipopt;
  if (app->Initialize(no_options_file) != Ipopt::Solve_Succeeded) {
    out.message = "Ipopt: initialisation failed";
    return;
  }
  app->Options()->SetNumericValue("tol", settings.tolerance);
  app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
  // Monotone barrier: about half the iterations of the adaptive one here (measured).
  app->Options()->SetStringValue("mu_strategy", "monotone");
  // AMD ordering: the fastest of MUMPS's orderings on this banded KKT system (measured).
  app->Options()->SetIntegerValue("mumps_pivot_order", 0);
  if (warm && !warm->empty()) {
    // The last solution with its multipliers, pushed only this little inside its bounds.
    app->Options()->SetStringValue("warm_start_init_point", "yes");
    app->Options()->SetNumericValue("warm_start_bound_push", kWarmPush);
    app->Options()->SetNumericValue("warm_start_slack_bound_push", kWarmPush);
    app->Options()->SetNumericValue("warm_start_mult_bound_push", kWarmPush);
    app->Options()->SetNumericValue("mu_init", kWarmMu);
  } else if (warm) {
    app->Options()->SetNumericValue("mu_init", kWarmMu);
  }
  app->OptimizeTNLP(nlp);
  twolink::detail::check_stop("in the jerk-limited solve (Ipopt)");
  out.x = nlp->solution;
  out.multipliers = std::move(nlp->multipliers);
  out.iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
  out.message = describe(nlp->status);
  out.status = nlp->status == Ipopt::SUCCESS                    ? JerkSolverStatus::converged
               : nlp->status == Ipopt::STOP_AT_ACCEPTABLE_POINT ? JerkSolverStatus::acceptable
                                                                : JerkSolverStatus::not_converged;
}

}  // namespace twolink::jerk
