// Scenarios and random states shared by the solver tests.
#pragma once

#include <random>

#include "reproduction/paper_figures.h"
#include "solver/parameters.h"
#include "solver/scenario.h"

namespace swingplate::testing {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The paper's section 4 setting: c, Dl, Db, D, r, M0 as given (the same
// scenarios the reproduce tool runs).
using reproduction::PaperScenario;

// A generic, asymmetric model: unequal links, offsets, per-hinge friction.
inline Parameters AsymmetricParameters() {
  Parameters p = PresetParameters(Preset::kAsPrinted);
  p.links[0] = {4.0, 0.3, 0.98, 0.45, 2e8, 3e4};
  p.links[1] = {6.0, 0.5, 1.03, 0.55, 3e8, 5e4};
  p.links[2] = {5.5, 0.45, 1.01, 0.4, 1e8, 1e4};
  p.b1 = 0.8;
  p.b2 = 1.3;
  p.b3 = 0.7;
  p.b4 = 0.35;
  for (int j = 0; j < 6; ++j) p.hinges[static_cast<size_t>(j)] = {0.02 + 0.005 * j, 10.0 * j};
  return p;
}

// g (m4 l1 + sum_k m_k d_k): the parallelogram pendulum's gravity torque about
// phi1 is this times sin(phi1) (docs/model.md "An analytic limit").
inline double PendulumMoment(const Parameters& p) {
  double k = p.plate_mass * p.links[0].length;
  for (const LinkParameters& l : p.links) k += l.mass * l.com_distance;
  return k * p.gravity;
}

// The parallelogram (Dl = Db = 0) with r = 0 and the preload M0 in every hinge.
inline Parameters PreloadParameters(double m0) {
  Parameters p = PresetParameters(Preset::kAsPrinted);
  for (HingeParameters& h : p.hinges) h = {0.0, m0};
  return p;
}

// A state near the working range: q = (phi1, L1, phi7), qdot.
struct RandomState {
  Eigen::Vector3d q, qdot, qddot;
};

inline RandomState MakeRandomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomState s;
  s.q = Eigen::Vector3d(0.6 * u(rng), 1.0 + 1e-3 * u(rng), 0.05 * u(rng));
  s.qdot = Eigen::Vector3d(1.5 * u(rng), 0.05 * u(rng), 0.3 * u(rng));
  s.qddot = Eigen::Vector3d(3.0 * u(rng), 5.0 * u(rng), 2.0 * u(rng));
  return s;
}

// DP45 at tight tolerances from rest, 50 ms: the friction sign switches
// reject steps (the step budget and cancellation tests need rejections).
inline Scenario RejectingDp45Scenario() {
  Scenario s = PaperScenario(Preset::kPaperReproduction, 5e8, 0.0, 0.0);
  s.solver.integrator = IntegratorKind::kDormandPrince45;
  s.solver.relative_tolerance = 1e-11;
  s.solver.absolute_tolerance = 1e-13;
  s.solver.step = 1e-4;
  s.stop.kind = StopCondition::Kind::kFinalTime;
  s.stop.final_time = 0.05;
  return s;
}

}  // namespace swingplate::testing
