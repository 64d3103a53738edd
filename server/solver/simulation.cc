#include "solver/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "solver/equations_of_motion.h"
#include "solver/equilibrium.h"
#include "solver/holding.h"
#include "solver/integrators.h"
#include "solver/member_force_analysis.h"
#include "solver/stop_poll.h"
#include "solver/work_bound.h"

namespace swingplate {

std::string_view RunStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kFrictionLocking:
      return "friction_locking";
    case RunStatus::kNonConvergence:
      return "non_convergence";
    case RunStatus::kInvalid:
      return "invalid";
    case RunStatus::kCancelled:
      return "cancelled";
    case RunStatus::kTimeLimit:
      return "time_limit";
    case RunStatus::kStepLimit:
      return "step_limit";
  }
  return "unknown";
}

Result<InitialState> ComputeInitialState(const Scenario& s) {
  if (Status st = ValidateScenario(s); !st.ok()) return st;
  InitialState init;
  const InitialCondition& ic = s.initial;
  if (ic.kind == InitialCondition::Kind::kExplicit) {
    init.position = ic.position;
    init.equilibrium_position = ic.position;
  } else {
    Result<StaticEquilibrium> eq = SolveStaticEquilibrium(s.parameters, ic.phi1_0);
    if (!eq.ok()) return eq.status();
    init.equilibrium_position = Eigen::Vector3d(ic.phi1_0, eq->l1, eq->phi7);
    init.holding_force = eq->force;
    init.equilibrium_residual = eq->residual;
    init.iterations = eq->iterations;
    // Reading 3 (paper-reproduction preset): l1_offset = -Dl.
    init.position = init.equilibrium_position + Eigen::Vector3d(0.0, ic.l1_offset, ic.phi7_offset);
  }
  init.velocity = ic.velocity;
  return init;
}

namespace {

// |phi1 - phi1(0)| [rad] from which phi1dot = 0 ends the first semicycle
// (0.0057 deg; the paper's runs that stop early have moved by degrees).
constexpr double kSwingBegun = 1e-4;

// The regularised law's rest: |phi1dot| inside the stiction band this long.
constexpr double kRestDwell = 0.1;  // [s]

// Collects the per-sample values the summary needs, within the measured
// interval. The series live in per-thread buffers that keep their capacity
// from run to run: optimisation loops and sweeps call Simulate thousands of
// times, and a fresh reservation per run (20 s at h = 1e-3 is 0.8 MB) cost
// page faults and heap trimming on every call. Buffers that grew past
// kRetainedSamples are released at the end of the run.
class SummaryRecorder {
 public:
  explicit SummaryRecorder(size_t expected_samples) : series_(ThreadSeries()) {
    series_.Clear();
    series_.Reserve(std::min(expected_samples, kRetainedSamples));
  }
  ~SummaryRecorder() {
    if (series_.time.capacity() > kRetainedSamples) series_ = Series{};
  }
  SummaryRecorder(const SummaryRecorder&) = delete;
  SummaryRecorder& operator=(const SummaryRecorder&) = delete;

  void Add(const SampleValues& s, bool flip) {
    // The 18 force channels' extremes as separate arrays with branch-free
    // updates, so the compiler vectorizes them (this runs every step).
    const double* v = &s[kForceChannelFirst];
    const double t = s[kTime];
    if (series_.time.empty()) {
      for (size_t c = 0; c < kForceChannels; ++c) {
        min_[c] = max_[c] = v[c];
        time_of_min_[c] = time_of_max_[c] = t;
      }
    }
    for (size_t c = 0; c < kForceChannels; ++c) {
      const bool lower = v[c]<min_[c], higher = v[c]> max_[c];
      min_[c] = lower ? v[c] : min_[c];
      time_of_min_[c] = lower ? t : time_of_min_[c];
      max_[c] = higher ? v[c] : max_[c];
      time_of_max_[c] = higher ? t : time_of_max_[c];
      end_[c] = v[c];
    }
    max_phi1_dot_ = std::max(max_phi1_dot_, std::abs(s[kPhi1Dot]));
    series_.time.push_back(s[kTime]);
    series_.phi1.push_back(s[kPhi1]);
    series_.member[0].push_back(s[kN2]);
    series_.member[1].push_back(s[kN4]);
    series_.member[2].push_back(s[kN6]);
    series_.flip.push_back(flip ? 1 : 0);
  }

  // The member analysis asks `poll` as it goes (StopPoll); a stop leaves
  // the members incomplete and the caller reports the run cancelled. A null
  // `poll` skips the member analysis.
  void Finish(Summary* out, StopPoll* poll) const {
    if (!series_.time.empty()) {
      for (size_t c = 0; c < kForceChannels; ++c) {
        out->forces[c] = {min_[c], max_[c], end_[c], time_of_min_[c], time_of_max_[c]};
      }
    }
    out->max_phi1_dot = max_phi1_dot_;
    if (poll == nullptr) return;
    // Reading 4: the end value is the last sample before the first step, in
    // the second half of the interval, whose stages saw a friction sign flip.
    const size_t count = series_.time.size();
    size_t end = count;
    for (size_t i = count / 2; i < count; ++i) {
      if (series_.flip[i]) {
        end = i;
        break;
      }
    }
    for (size_t m = 0; m < 3 && !poll->stopped(); ++m)
      out->members[m] =
          AnalyzeMemberForce(series_.time, series_.phi1, series_.member[m], end, poll);
  }

 private:
  struct Series {
    std::vector<double> time, phi1;
    std::array<std::vector<double>, 3> member;
    std::vector<char> flip;
    void Clear() {
      for (auto* v : {&time, &phi1, &member[0], &member[1], &member[2]}) v->clear();
      flip.clear();
    }
    void Reserve(size_t n) {
      for (auto* v : {&time, &phi1, &member[0], &member[1], &member[2]}) v->reserve(n);
      flip.reserve(n);
    }
  };
  static constexpr size_t kRetainedSamples = 1 << 16;
  static Series& ThreadSeries() {
    thread_local Series series;
    return series;
  }

  Series& series_;
  static constexpr size_t kForceChannels = kForceChannelLast - kForceChannelFirst + 1;
  double min_[kForceChannels] = {}, max_[kForceChannels] = {}, end_[kForceChannels] = {};
  double time_of_min_[kForceChannels] = {}, time_of_max_[kForceChannels] = {};
  double max_phi1_dot_ = 0.0;
};

RunStatus StatusOf(FrictionOutcome o) {
  return o == FrictionOutcome::kLocking ? RunStatus::kFrictionLocking : RunStatus::kNonConvergence;
}

std::string DescribeFailure(FrictionOutcome o, const FrictionSolution& f, double t) {
  std::string what =
      o == FrictionOutcome::kLocking
          ? "kinetic friction locking: the friction system (eqs 11-14) has no unique solution"
          : "friction iteration did not converge";
  return what + " at t = " + std::to_string(t) + " s after " + std::to_string(f.iterations) +
         " iterations (last correction " + std::to_string(f.last_correction) +
         " N m, contraction bound " + std::to_string(f.contraction_bound) + ")";
}

// Records the rest state at (t, y) with the holding test there; the kinetic
// energy left is absorbed by the sticking hinges (added to the friction work,
// so that T + V + W = E(0) still holds with T = 0).
void EnterRest(const Parameters& p, double t, const State& y, double kinetic_energy,
               RestState* rest) {
  const HoldingTest h = EvaluateHolding(p, y.head<3>(), p.friction_law.static_ratio);
  rest->at_rest = true;
  rest->time = t;
  rest->phi1 = y[0];
  rest->driving_torque = h.driving_torque;
  rest->static_capacity = h.static_capacity;
  rest->holding_margin = h.margin;
  rest->absorbed_energy = kinetic_energy;
}

}  // namespace

Result<Summary> Simulate(const Scenario& scenario, SampleSink* sink) {
  const auto wall_start = std::chrono::steady_clock::now();
  Result<InitialState> initial = ComputeInitialState(scenario);
  if (!initial.ok() && initial.status().code() == StatusCode::kInvalidArgument)
    return initial.status();
  Summary summary;
  if (!initial.ok()) {
    summary.status = RunStatus::kNonConvergence;
    summary.message = initial.status().message();
    return summary;
  }
  summary.initial = *initial;

  const Parameters& p = scenario.parameters;
  const SolverOptions& opt = scenario.solver;
  const StopCondition& stop = scenario.stop;
  const bool adaptive = opt.integrator == IntegratorKind::kDormandPrince45;
  const double t_limit =
      stop.kind == StopCondition::Kind::kFinalTime ? stop.final_time : stop.max_time;
  const FrictionLawKind law = p.friction_law.kind;
  const bool stick_slip = law == FrictionLawKind::kStickSlip;
  // Whether the static friction can hold the plate at y (stick-slip only).
  const auto can_stick = [&](const State& at) {
    return stick_slip && EvaluateHolding(p, at.head<3>(), p.friction_law.static_ratio).holds;
  };
  const int reversals_wanted = stop.kind == StopCondition::Kind::kFirstSemicycle ? 1
                               : stop.kind == StopCondition::Kind::kSemicycles
                                   ? stop.semicycles
                                   : std::numeric_limits<int>::max();
  const double nominal_step = adaptive ? std::min(opt.step, opt.max_step) : opt.step;
  SummaryRecorder recorder(
      static_cast<size_t>(std::min(t_limit / (adaptive ? opt.max_step : opt.step), 4.0e6)) + 4);

  EquationsOfMotion eom(p, opt);
  FrictionOutcome failure = FrictionOutcome::kConverged;
  // The link angles phi3, phi5 (atan2) are only needed for delivered samples.
  const bool angles = sink != nullptr && sink->NeedsLinkAngles();
  auto f = [&](const State& y, State* dydt, bool sample_point) {
    failure = eom.Evaluate(y, dydt, sample_point && angles, sample_point);
    return failure == FrictionOutcome::kConverged;
  };

  State y = State::Zero();
  y.head<3>() = summary.initial.position;
  y.segment<3>(3) = summary.initial.velocity;
  State k1;
  double t = 0.0;
  long n = 0;
  SampleValues sample{};
  // A stop request (sink->ShouldStop()) is asked before every step attempt,
  // DP45's retries included, and during the summary's post-processing: a
  // cancelled call or an expired deadline ends the run within one attempt.
  const auto stop_requested = [&] { return sink != nullptr && sink->ShouldStop(); };
  const auto cancelled = [&](double when, const char* where) {
    summary.status = RunStatus::kCancelled;
    summary.message = std::string("cancelled ") + where + " at t = " + std::to_string(when) + " s";
    summary.failure_time = when;
  };
  const auto fail = [&](double when) {
    summary.status = StatusOf(failure);
    summary.message = DescribeFailure(failure, eom.last().friction, when);
    summary.failure_time = when;
    if (sink) {
      sink->OnEvent({failure == FrictionOutcome::kLocking ? Event::Kind::kFrictionLocking
                                                          : Event::Kind::kNonConvergence,
                     when, n, 0, 0.0});
    }
  };

  if (!f(y, &k1, true)) {
    fail(0.0);
  } else {
    FillSample(p, t, y, eom.last(), &sample);
    if (sink) sink->OnSample(0, sample);
    const double energy0 = sample[kEnergyBalance];
    double max_energy_error = 0.0;
    // Direction of the swing: towards the bottom, or as the initial velocity says.
    double direction = summary.initial.velocity[0] != 0.0
                           ? (summary.initial.velocity[0] > 0 ? 1.0 : -1.0)
                           : (y[0] < 0 ? 1.0 : -1.0);
    const double phi1_start = y[0];
    int reversals = 0;
    // Sticking (docs/model.md reading 5): with Coulomb friction a plate that comes
    // to rest does not reverse cleanly; phi1dot creeps near zero while the
    // friction signs chatter between RK stages. A creep below 1 % of the
    // swing's peak rate, with sign flips, held for 50 ms, is a stop.
    double peak_rate = 0.0;
    double creep_time = 0.0;
    const bool kinetic_law = law != FrictionLawKind::kRegularised;
    double band_time = 0.0;  // regularised law: time inside the stiction band
    // Dissipated works at the last semicycle end (per-semicycle energies).
    double friction_work_at_end = 0.0, damping_work_at_end = 0.0;
    // Ends the run at rest at (when, at): status OK, whatever the stop kind
    // (a held plate stays held: nothing in the model changes the loads).
    const auto rest_at = [&](double when, const State& at) {
      EnterRest(p, when, at, KineticEnergy(p, eom.last().kinematics, at.segment<3>(3)),
                &summary.rest);
      summary.status = RunStatus::kOk;
      summary.message.clear();
      summary.failure_time = 0.0;
    };
    Vector6 signs = eom.last().signs;
    double h = nominal_step;
    State y_next, k_next;
    std::uint64_t attempts = 0;  // against opt.max_step_attempts (see SolverOptions)
    bool budget_spent = false;
    while (true) {
      if (stop_requested()) {
        cancelled(t, "before a step");
        break;
      }
      if (ReachedTimeLimit(t, t_limit, nominal_step)) {
        if (stop.kind != StopCondition::Kind::kFinalTime) {
          summary.status = RunStatus::kTimeLimit;
          summary.message =
              "the stop condition was not reached before max_time_s = " + std::to_string(t_limit) +
              " s";
          summary.failure_time = t;
        }
        break;
      }
      double step = std::min(h, t_limit - t);
      bool ok = false;
      bool stop_in_step = false;  // asked between DP45 retries
      eom.BeginStep();
      if (!adaptive) {
        budget_spent = attempts == opt.max_step_attempts;
        if (!budget_spent) {
          ++attempts;
          ok = RungeKutta4Step(f, step, y, k1, &y_next, &k_next);
        }
      } else {
        bool at_min_step = false;
        for (bool retry = false;; retry = true) {
          if ((budget_spent = attempts == opt.max_step_attempts)) break;
          if (retry && (stop_in_step = stop_requested())) break;
          ++attempts;
          double err = 0.0;
          eom.BeginAttempt();
          ok = DormandPrinceStep(f, step, y, k1, opt.relative_tolerance, opt.absolute_tolerance,
                                 &y_next, &k_next, &err);
          const double factor =
              ok ? std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.2), 0.2, 5.0) : 0.25;
          if (ok && err <= 1.0) {
            h = std::min(step * factor, opt.max_step);
            break;
          }
          if (ok && at_min_step && eom.SignsChangedInStep()) {
            // A friction sign switches within min_step: the torques jump
            // there (eq 11), the error estimate is O(1) at any step size,
            // and the step is taken over the switch with an error of
            // O(min_step x the jump); reported in the statistics.
            ++summary.stats.switch_steps;
            h = std::min(step * 5.0, opt.max_step);
            break;
          }
          ++summary.stats.rejected_steps;
          if (at_min_step) {
            ok = false;  // rejected at min_step: never accept a rejected step
            break;
          }
          step *= ok ? std::min(factor, 0.9) : 0.25;
          if (step < opt.min_step) {
            step = std::min(opt.min_step, t_limit - t);  // one last attempt at min_step
            at_min_step = true;
          }
        }
      }
      if (stop_in_step) {
        cancelled(t, "between step attempts");
        break;
      }
      if (budget_spent) {
        summary.status = RunStatus::kStepLimit;
        summary.message =
            "the step budget solver.max_step_attempts = " + std::to_string(opt.max_step_attempts) +
            " attempts ran out at t = " + std::to_string(t) + " s, before the stop condition";
        summary.failure_time = t;
        break;
      }
      if (!ok && failure == FrictionOutcome::kLocking && can_stick(y)) {
        // Stick-slip: the kinetic system locks where the static friction holds.
        eom.Evaluate(y, &k_next, false, true);  // the state's own kinematics for the energy
        rest_at(t, y);
        break;
      }
      if (!ok) {
        if (adaptive && failure == FrictionOutcome::kConverged) {
          summary.status = RunStatus::kNonConvergence;
          summary.message =
              "adaptive step size fell below min_step at t = " + std::to_string(t) + " s";
          summary.failure_time = t;
        } else {
          fail(t);
        }
        break;
      }
      const double phi1dot_prev = y[3], phi1_prev = y[0], phi1ddot_prev = k1[3];
      const double friction_work_prev = y[6], damping_work_prev = y[7];
      const double previous_time = sample[kTime], previous_phi1 = sample[kPhi1];
      y = y_next;
      k1 = k_next;
      ++n;
      // Fixed steps: t = n h exactly (no drift from summing h); adaptive or a
      // shortened last step: accumulate.
      t = TimeAfterStep(!adaptive, n, t, step, opt.step);
      FillSample(p, t, y, eom.last(), &sample);
      if (sink) sink->OnSample(n, sample);
      max_energy_error = std::max(max_energy_error, std::abs(sample[kEnergyBalance] - energy0));
      const Vector6& new_signs = eom.last().signs;
      if (sink) {
        for (int j = 0; j < 6; ++j)
          if (new_signs[j] != signs[j])
            sink->OnEvent({Event::Kind::kFrictionSignChange, t, n, j + 1, new_signs[j]});
      }

      // End of a semicycle: phi1dot leaves the swing direction.
      peak_rate = std::max(peak_rate, std::abs(y[3]));
      // (A regularised law has no sign chatter to detect: it creeps smoothly.)
      const bool creeping =
          kinetic_law && std::abs(y[3]) < 0.01 * peak_rate && eom.SignsChangedInStep();
      creep_time =
          creeping ? creep_time + step : (std::abs(y[3]) < 0.01 * peak_rate ? creep_time : 0.0);
      if (creep_time >= 0.05 && can_stick(y)) {
        rest_at(t, y);
        break;
      }
      if (law == FrictionLawKind::kRegularised) {
        band_time = std::abs(y[3]) < p.friction_law.stiction_velocity ? band_time + step : 0.0;
        if (band_time >= kRestDwell && !summary.rest.at_rest) {
          EnterRest(p, t, y, 0.0, &summary.rest);  // creeping, not stuck: nothing absorbed
          if (stop.kind == StopCondition::Kind::kAtRest) break;
        }
      }
      if (creep_time >= 0.05) {
        const bool before_bottom = phi1_start != 0.0 && y[0] * phi1_start > 0.0;
        summary.status = RunStatus::kFrictionLocking;
        summary.message = std::string("kinetic friction locking: the plate sticks at phi1 = ") +
                          std::to_string(y[0] * 180.0 / 3.14159265358979323846) + " deg" +
                          (before_bottom ? " before reaching the bottom" : "") +
                          " (phi1dot creeps at " + std::to_string(y[3]) +
                          " rad/s while the friction signs chatter)";
        summary.failure_time = t;
        if (reversals == 0) {
          summary.phi1_tau = summary.phi1_last_step = y[0];
          summary.tau = summary.tau_last_step = t;
          summary.delta_phi1 =
              100.0 * (std::abs(phi1_start) - std::abs(y[0])) / std::abs(phi1_start);
        }
        if (sink) sink->OnEvent({Event::Kind::kFrictionLocking, t, n, 0, y[0]});
        break;
      }
      // The first reversal counts once the swing has begun. In the first
      // instants the members' vibration (700-900 rad/s; resolved by small
      // steps, damped away by the paper's h = 1e-3) can carry phi1dot across
      // zero around the still tiny rate of the swing: the plate has moved by
      // ~1e-7 rad and has neither turned nor stopped.
      const bool swing_begun = reversals > 0 || std::abs(y[0] - phi1_start) >= kSwingBegun;
      const bool reversal = swing_begun && phi1dot_prev * direction > 0 && y[3] * direction <= 0;
      if (reversal) {
        const QuinticHermite hermite{step, phi1_prev, phi1dot_prev, phi1ddot_prev,
                                     y[0], y[3],      k1[3]};
        const double theta = y[3] == 0.0 ? 1.0 : hermite.RateRoot();
        const double t_end = t - step + theta * step;
        const double phi1_end = hermite.Value(theta);
        summary.semicycle_end_times.push_back(t_end);
        summary.semicycle_end_phi1.push_back(phi1_end);
        const double friction_work = friction_work_prev + theta * (y[6] - friction_work_prev);
        const double damping_work = damping_work_prev + theta * (y[7] - damping_work_prev);
        if (summary.semicycles.size() < kMaxRecordedSemicycles) {
          summary.semicycles.push_back({t_end, phi1_end, friction_work - friction_work_at_end,
                                        damping_work - damping_work_at_end});
        }
        ++summary.semicycle_count;
        friction_work_at_end = friction_work;
        damping_work_at_end = damping_work;
        if (sink) sink->OnEvent({Event::Kind::kSemicycleEnd, t_end, n, 0, phi1_end});
        if (reversals == 0) {
          summary.semicycle_complete = true;
          summary.tau = t_end;
          summary.tau_last_step = previous_time;
          summary.phi1_tau = phi1_end;
          summary.phi1_last_step = previous_phi1;
          summary.delta_phi1 =
              100.0 * (std::abs(phi1_start) - std::abs(phi1_end)) / std::abs(phi1_start);
          // Reading 5: stopping on the starting side = the plate stopped
          // before reaching the bottom (kinetic friction locking).
          if (phi1_start != 0.0 && phi1_end * phi1_start >= 0.0 &&
              summary.initial.velocity.isZero()) {
            summary.status = RunStatus::kFrictionLocking;
            summary.message = "kinetic friction locking: the plate stopped at phi1 = " +
                              std::to_string(phi1_end * 180.0 / 3.14159265358979323846) +
                              " deg before reaching the bottom";
            summary.failure_time = t_end;
          }
        }
        ++reversals;
        direction = -direction;
        // Stick-slip: the plate is at rest here; it sticks if the static
        // friction holds it, else it slips on (docs/model.md "Stick-slip").
        State at_end = y;
        at_end[0] = phi1_end;
        if (can_stick(at_end)) {
          rest_at(t_end, at_end);
          break;
        }
        if (reversals >= reversals_wanted || summary.status != RunStatus::kOk) break;
      }
      recorder.Add(sample, eom.SignsChangedInStep());
      signs = new_signs;
    }
    summary.stats.energy_balance_error = max_energy_error;
  }
  // A cancelled run's summary skips the member analysis (it would describe a
  // run that did not end); a stop during it ends the run cancelled.
  StopPoll poll(stop_requested);
  recorder.Finish(&summary, summary.status == RunStatus::kCancelled ? nullptr : &poll);
  if (poll.stopped()) cancelled(t, "in the summary's post-processing");
  summary.stats.steps = n;
  summary.stats.final_time = t;
  summary.stats.evaluations = eom.evaluations();
  summary.stats.friction_iterations = eom.iterations();
  summary.stats.max_friction_iterations = eom.max_iterations();
  summary.stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace swingplate
