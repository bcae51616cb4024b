#include <twolink/dynamics.hpp>
#include <twolink/simulation.hpp>

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace twolink {

namespace {

namespace odeint = boost::numeric::odeint;
using Ode = std::array<double, 4>;  // phi1, phi2, dphi1, dphi2

/// Integrator steps allowed per controller cycle (or output interval) before it
/// is taken to be stuck: a smooth arm needs a handful.
constexpr int kMaxStepsPerInterval = 100000;
/// Largest controller rate and output rate [Hz]: a cycle per microsecond.
constexpr double kMaxRate = 1e6;
/// Most samples a simulation writes (those of a plan's trajectory.csv).
constexpr double kMaxSamples = 1e7;
/// The planned tip path is searched for the nearest point this many samples either
/// side of the same time (2 s at 1 kHz): a tracking lag beyond it is measured by
/// tip_error, and the search stays linear in the samples.
constexpr std::size_t kPathWindow = 2000;

Vec2 phi_of(const Ode& x) { return {x[0], x[1]}; }
Vec2 dphi_of(const Ode& x) { return {x[2], x[3]}; }

void check(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

void validate(const SimulationOptions& o) {
  validate(o.real_arm);
  validate(o.planned_arm);
  check(std::isfinite(o.duration) && o.duration > 0.0,
        "simulate: the duration must be positive, got " + std::to_string(o.duration));
  check(
      std::isfinite(o.rate) && o.rate >= 0.0 && o.rate <= kMaxRate,
      "simulate.rate must be 0 (continuous) or a rate up to 1e6 Hz, got " + std::to_string(o.rate));
  check(std::isfinite(o.continuous_output_rate) && o.continuous_output_rate > 0.0 &&
            o.continuous_output_rate <= kMaxRate,
        "simulate: the output rate must be in (0, 1e6] Hz");
  const double rate = o.rate > 0.0 ? o.rate : o.continuous_output_rate;
  check(o.duration * rate <= kMaxSamples,
        "simulate: duration x rate must be at most 1e7 samples, got " +
            std::to_string(o.duration * rate));
  for (int j = 0; j < 2; ++j) {
    const std::string n = std::to_string(j + 1);
    check(std::isfinite(o.gains.kp[j]) && o.gains.kp[j] >= 0.0,
          "simulate.kp[" + std::to_string(j) + "] must be finite and >= 0, got " +
              std::to_string(o.gains.kp[j]));
    check(std::isfinite(o.gains.kd[j]) && o.gains.kd[j] >= 0.0,
          "simulate.kd[" + std::to_string(j) + "] must be finite and >= 0, got " +
              std::to_string(o.gains.kd[j]));
    if (o.torque_limit)
      check(std::isfinite((*o.torque_limit)[j]) && (*o.torque_limit)[j] > 0.0,
            "limits.torque of joint " + n + " must be positive");
  }
  check(std::isfinite(o.encoder_resolution) && o.encoder_resolution >= 0.0,
        "simulate.encoder_resolution must be finite and >= 0 [rad], got " +
            std::to_string(o.encoder_resolution));
  check(std::isfinite(o.tolerance) && o.tolerance > 0.0, "simulate: the tolerance must be > 0");
}

struct Controller {
  const Reference& reference;
  const SimulationOptions& o;

  Vec2 quantised(const Vec2& phi) const {
    if (o.encoder_resolution <= 0.0) return phi;
    return (phi / o.encoder_resolution).array().round().matrix() * o.encoder_resolution;
  }

  // The commanded torque from the measured state and the reference at t.
  Vec2 command(double t, const Vec2& phi_measured, const Vec2& dphi_measured) const {
    const JointState d = reference(t);
    Vec2 tau = o.gains.kp.cwiseProduct(d.phi - phi_measured) +
               o.gains.kd.cwiseProduct(d.dphi - dphi_measured);
    if (o.feedforward) tau += inverse_dynamics(o.planned_arm, d.phi, d.dphi, d.ddphi);
    return tau;
  }

  Vec2 saturate(const Vec2& tau) const {
    if (!o.torque_limit) return tau;
    return tau.cwiseMax(-*o.torque_limit).cwiseMin(*o.torque_limit);
  }

  bool saturated(const Vec2& tau) const {
    return o.torque_limit && (tau.cwiseAbs().array() > o.torque_limit->array()).any();
  }
};

// The planned tip path as a polyline, for the distance of an executed tip from it.
struct TipPath {
  std::vector<Vec2> points;
  double distance(const Vec2& p, std::size_t k) const {
    double best = std::numeric_limits<double>::infinity();
    const std::size_t from = k > kPathWindow ? k - kPathWindow : 0;
    const std::size_t to = std::min(points.size(), k + kPathWindow + 1);
    for (std::size_t i = from; i + 1 < to; ++i) {
      const Vec2 a = points[i], ab = points[i + 1] - points[i];
      const double len2 = ab.squaredNorm();
      const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, (a + u * ab - p).norm());
    }
    if (points.size() == 1) best = (points[0] - p).norm();
    return best;
  }
};

}  // namespace

ControllerGains critically_damped_gains(const ArmParams& arm, const Vec2& phi, double bandwidth) {
  if (!std::isfinite(bandwidth) || !(bandwidth > 0.0))
    throw InputError("simulate.bandwidth must be positive [rad/s], got " +
                     std::to_string(bandwidth));
  const Vec2 m = mass_matrix(arm, phi).diagonal();
  return {m * bandwidth * bandwidth, 2.0 * m * bandwidth};
}

Reference reference_of(const Result& result) {
  return [&result](double t) { return result.state(t); };
}

SimulationResult simulate(const Reference& reference, const SimulationOptions& o) {
  validate(o);
  const Controller ctl{reference, o};
  const JointState start = o.initial_state ? *o.initial_state : reference(0.0);
  Ode x{start.phi[0], start.phi[1], start.dphi[0], start.dphi[1]};

  // Sample times: every cycle, or the output rate; the end exactly (a whole number
  // of intervals is not assumed).
  const double rate = o.rate > 0.0 ? o.rate : o.continuous_output_rate;
  std::vector<double> times = sample_times(o.duration, rate);

  SimulationResult out;
  TipPath path;
  for (double t : times) path.points.push_back(forward_kinematics(o.planned_arm, reference(t).phi));
  const auto record = [&](double t, const Ode& s, const Vec2& cmd, const Vec2& applied) {
    SimulationSample r;
    r.t = t;
    r.phi = phi_of(s);
    r.dphi = dphi_of(s);
    r.tau_cmd = cmd;
    r.tau_applied = applied;
    r.tip = forward_kinematics(o.real_arm, r.phi);
    const JointState d = reference(t);
    r.error = d.phi - r.phi;
    r.tip_error = (forward_kinematics(o.planned_arm, d.phi) - r.tip).norm();
    r.path_distance = path.distance(r.tip, out.samples.size());
    r.saturated = ctl.saturated(cmd);
    out.samples.push_back(r);
  };

  auto stepper =
      odeint::make_controlled(o.tolerance, o.tolerance, odeint::runge_kutta_dopri5<Ode>());
  if (o.rate > 0.0) {
    // Zero-order hold: each cycle measures, commands, and holds its torque until the
    // next; integrate_adaptive ends each cycle exactly at the next sample time.
    Vec2 previous_measured = ctl.quantised(phi_of(x));
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double t = times[k];
      const Vec2 measured = ctl.quantised(phi_of(x));
      // With an encoder, the velocity is the difference of two readings.
      const Vec2 dmeasured = o.encoder_resolution > 0.0 && k > 0
                                 ? Vec2((measured - previous_measured) / (t - times[k - 1]))
                                 : dphi_of(x);
      previous_measured = measured;
      const Vec2 cmd = ctl.command(t, measured, dmeasured);
      const Vec2 applied = ctl.saturate(cmd);
      record(t, x, cmd, applied);
      if (k + 1 == times.size()) break;
      const auto rhs = [&](const Ode& s, Ode& ds, double) {
        const Vec2 dd = forward_dynamics(o.real_arm, phi_of(s), dphi_of(s), applied);
        ds = {s[2], s[3], dd[0], dd[1]};
      };
      const double h = times[k + 1] - t;
      // A step that cannot meet the tolerance throws odeint's step_adjustment_error.
      odeint::integrate_adaptive(stepper, rhs, x, t, times[k + 1], h);
    }
  } else {
    // Continuous: the controller inside the right-hand side.
    const auto torque = [&](double t, const Ode& s) {
      return ctl.saturate(ctl.command(t, ctl.quantised(phi_of(s)), dphi_of(s)));
    };
    const auto rhs = [&](const Ode& s, Ode& ds, double t) {
      const Vec2 dd = forward_dynamics(o.real_arm, phi_of(s), dphi_of(s), torque(t, s));
      ds = {s[2], s[3], dd[0], dd[1]};
    };
    const auto observe = [&](const Ode& s, double t) {
      const Vec2 cmd = ctl.command(t, ctl.quantised(phi_of(s)), dphi_of(s));
      record(t, s, cmd, ctl.saturate(cmd));
    };
    odeint::integrate_times(stepper, rhs, x, times.begin(), times.end(), 1.0 / rate, observe,
                            odeint::max_step_checker(kMaxStepsPerInterval));
  }

  out.cycles = out.samples.size();
  for (const auto& s : out.samples) {
    out.max_tip_error = std::max(out.max_tip_error, s.tip_error);
    out.max_path_distance = std::max(out.max_path_distance, s.path_distance);
    out.max_joint_error = out.max_joint_error.cwiseMax(s.error.cwiseAbs());
    if (s.saturated) ++out.saturated_cycles;
    for (int j = 0; j < 2; ++j)
      if (!std::isfinite(s.phi[j]) || !std::isfinite(s.dphi[j]))
        throw std::runtime_error("simulate: the arm's state left the finite numbers at t = " +
                                 std::to_string(s.t) + " s");
  }
  out.final_error = out.samples.back().error;
  out.final_tip_error = out.samples.back().tip_error;
  return out;
}

}  // namespace twolink
