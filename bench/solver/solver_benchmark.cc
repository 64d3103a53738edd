// Solver benchmarks (issue 2 "Speed"): one first semicycle at paper settings
// (c = 5e8, Dl = +0.1 mm, D = 0.1, r = 0.025, friction tolerance 1e-9 N m)
// per friction method, where the time goes inside one evaluation, and the full
// reproduce run. Report medians: --benchmark_repetitions=9
// --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include "reproduction/paper_figures.h"
#include "solver/dynamics.h"
#include "solver/equations_of_motion.h"
#include "solver/friction.h"
#include "solver/kinematics.h"
#include "solver/simulation.h"

namespace swingplate {
namespace {

Scenario BenchScenario(FrictionMethod method,
                       DynamicsFormulation formulation = DynamicsFormulation::kLagrange) {
  Scenario s =
      reproduction::PaperScenario(Preset::kPaperReproduction, 5e8, 1e-4, 0.0, 0.1, 0.025, 0.0);
  s.solver.friction_method = method;
  s.solver.friction_tolerance = 1e-9;
  s.solver.formulation = formulation;
  return s;
}

void Semicycle(benchmark::State& state, FrictionMethod method, DynamicsFormulation formulation) {
  const Scenario s = BenchScenario(method, formulation);
  double evaluations = 0, iterations = 0, steps = 0;
  for (auto _ : state) {
    Result<Summary> out = Simulate(s);
    benchmark::DoNotOptimize(out);
    evaluations = double(out->stats.evaluations);
    iterations = double(out->stats.friction_iterations);
    steps = double(out->stats.steps);
  }
  state.counters["steps"] = steps;
  state.counters["evaluations"] = evaluations;
  state.counters["iterations_per_evaluation"] = iterations / evaluations;
}
BENCHMARK_CAPTURE(Semicycle, fixed_point, FrictionMethod::kFixedPoint,
                  DynamicsFormulation::kLagrange)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Semicycle, newton, FrictionMethod::kNewton, DynamicsFormulation::kLagrange)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Semicycle, fixed_point_newton_euler, FrictionMethod::kFixedPoint,
                  DynamicsFormulation::kNewtonEuler)
    ->Unit(benchmark::kMillisecond);

// Where the time of one evaluation goes, at a state in mid-swing.
struct MidSwing {
  Parameters p;
  Eigen::Vector3d q, qdot;
  MidSwing() {
    const Scenario s = BenchScenario(FrictionMethod::kFixedPoint);
    p = s.parameters;
    struct Grab : SampleSink {
      SampleValues v{};
      void OnSample(long i, const SampleValues& x) override {
        if (i == 500) v = x;
      }
    } grab;
    (void)Simulate(s, &grab);
    q = Eigen::Vector3d(grab.v[kPhi1], grab.v[kL1], grab.v[kPhi7]);
    qdot = Eigen::Vector3d(grab.v[kPhi1Dot], grab.v[kL1Dot], grab.v[kPhi7Dot]);
  }
};

// Issue 14 "Speed": a run of about 20 semicycles to rest per friction law
// (the parallelogram, r = 0, M0 = 60 N m, mu_s / mu_d = 1.2, RK4 at h = 1e-3;
// the paper's law cannot rest, it runs its 20 semicycles).
void RunToRest(benchmark::State& state, FrictionLawKind law) {
  Scenario s;
  s.parameters = PresetParameters(Preset::kAsPrinted);
  for (HingeParameters& h : s.parameters.hinges) h = {0.0, 60.0};  // r = 0, M0 = 60 N m
  s.parameters.friction_law.kind = law;
  s.parameters.friction_law.static_ratio = 1.2;
  s.stop.kind = law == FrictionLawKind::kKineticCoulomb ? StopCondition::Kind::kSemicycles
                                                        : StopCondition::Kind::kAtRest;
  s.stop.semicycles = 20;
  s.stop.max_time = 60.0;
  double semicycles = 0, steps = 0, rest_time = 0;
  for (auto _ : state) {
    Result<Summary> out = Simulate(s);
    benchmark::DoNotOptimize(out);
    semicycles = double(out->semicycle_count);
    steps = double(out->stats.steps);
    rest_time = out->rest.time;
  }
  state.counters["semicycles"] = semicycles;
  state.counters["steps"] = steps;
  state.counters["rest_time_s"] = rest_time;
}
BENCHMARK_CAPTURE(RunToRest, kinetic_coulomb_20_semicycles, FrictionLawKind::kKineticCoulomb)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(RunToRest, regularised, FrictionLawKind::kRegularised)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(RunToRest, stick_slip, FrictionLawKind::kStickSlip)
    ->Unit(benchmark::kMillisecond);

void Kinematics_(benchmark::State& state) {
  const MidSwing m;
  Kinematics k;
  for (auto _ : state) {
    EvaluateKinematics(m.p, m.q, m.qdot, &k, false);
    benchmark::DoNotOptimize(k);
  }
}
BENCHMARK(Kinematics_)->Name("Evaluation/kinematics");

void Loads(benchmark::State& state, DynamicsFormulation f) {
  const MidSwing m;
  Kinematics k;
  EvaluateKinematics(m.p, m.q, m.qdot, &k, false);
  AffineLoads loads;
  for (auto _ : state) {
    if (f == DynamicsFormulation::kLagrange) {
      LagrangeLoads(m.p, k, &loads);
    } else {
      NewtonEulerLoads(m.p, k, &loads);
    }
    benchmark::DoNotOptimize(loads);
  }
}
BENCHMARK_CAPTURE(Loads, lagrange, DynamicsFormulation::kLagrange)
    ->Name("Evaluation/affine_loads_lagrange");
BENCHMARK_CAPTURE(Loads, newton_euler, DynamicsFormulation::kNewtonEuler)
    ->Name("Evaluation/affine_loads_newton_euler");

void FrictionSolve(benchmark::State& state, FrictionMethod method, bool warm) {
  const MidSwing m;
  Kinematics k;
  EvaluateKinematics(m.p, m.q, m.qdot, &k, false);
  AffineLoads loads;
  LagrangeLoads(m.p, k, &loads);
  const FrictionLaw law = FrictionLaw::FromParameters(m.p);
  const FrictionSolver solver(law, method, 1e-9, 100);
  const Vector6 signs = FrictionSigns(k.theta_rate);
  FrictionSolution solution;
  solver.Solve(loads, signs, law.torque, &solution);
  // Warm start: a guess 1 N m off, as between consecutive RK stages.
  const Vector6 start = warm ? Vector6(solution.torques + Vector6::Constant(1.0)) : law.torque;
  for (auto _ : state) {
    solver.Solve(loads, signs, start, &solution);
    benchmark::DoNotOptimize(solution);
  }
  state.counters["iterations"] = solution.iterations;
}
BENCHMARK_CAPTURE(FrictionSolve, fixed_point_cold, FrictionMethod::kFixedPoint, false)
    ->Name("Evaluation/friction_fixed_point_cold");
BENCHMARK_CAPTURE(FrictionSolve, fixed_point_warm, FrictionMethod::kFixedPoint, true)
    ->Name("Evaluation/friction_fixed_point_warm");
BENCHMARK_CAPTURE(FrictionSolve, newton_warm, FrictionMethod::kNewton, true)
    ->Name("Evaluation/friction_newton_warm");

void FullEvaluation(benchmark::State& state) {
  const MidSwing m;
  const Scenario s = BenchScenario(FrictionMethod::kFixedPoint);
  EquationsOfMotion eom(m.p, s.solver);
  State y = State::Zero(), dydt;
  y.head<3>() = m.q;
  y.segment<3>(3) = m.qdot;
  for (auto _ : state) {
    benchmark::DoNotOptimize(eom.Evaluate(y, &dydt, false));
  }
}
BENCHMARK(FullEvaluation)->Name("Evaluation/equations_of_motion");

void Reproduce(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  long scenarios = 0;
  for (auto _ : state) {
    const paper::Reproduction r = reproduction::ComputeReproduction(25, threads);
    scenarios = r.scenarios;
    benchmark::DoNotOptimize(r);
  }
  state.counters["scenarios"] = double(scenarios);
}
BENCHMARK(Reproduce)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace swingplate

BENCHMARK_MAIN();
