#include "scenario_test_support.h"

#include <algorithm>
#include <cmath>

namespace swingplate::convert::testing {
namespace {

void ExpectClose(double a, double b, double relative, const std::string& what) {
  if (relative == 0.0) {
    EXPECT_EQ(a, b) << what;
  } else {
    EXPECT_LE(std::abs(a - b), relative * std::max(std::abs(a), std::abs(b)))
        << what << ": " << a << " vs " << b;
  }
}

}  // namespace

void ExpectSameScenario(const Scenario& a, const Scenario& b, double relative) {
  const Parameters& p = a.parameters;
  const Parameters& q = b.parameters;
  for (size_t k = 0; k < 3; ++k) {
    const std::string link = "link" + std::to_string(k + 1) + ".";
    ExpectClose(p.links[k].mass, q.links[k].mass, relative, link + "mass");
    ExpectClose(p.links[k].inertia, q.links[k].inertia, relative, link + "inertia");
    ExpectClose(p.links[k].length, q.links[k].length, relative, link + "length");
    ExpectClose(p.links[k].com_distance, q.links[k].com_distance, relative, link + "com_distance");
    ExpectClose(p.links[k].stiffness, q.links[k].stiffness, relative, link + "stiffness");
    ExpectClose(p.links[k].viscosity, q.links[k].viscosity, relative, link + "viscosity");
  }
  for (size_t j = 0; j < 6; ++j) {
    const std::string hinge = "hinge" + std::to_string(j + 1) + ".";
    ExpectClose(p.hinges[j].friction_radius, q.hinges[j].friction_radius, relative,
                hinge + "friction_radius");
    ExpectClose(p.hinges[j].friction_torque, q.hinges[j].friction_torque, relative,
                hinge + "friction_torque");
  }
  ExpectClose(p.plate_mass, q.plate_mass, relative, "plate_mass");
  ExpectClose(p.plate_inertia, q.plate_inertia, relative, "plate_inertia");
  ExpectClose(p.b1, q.b1, relative, "b1");
  ExpectClose(p.b2, q.b2, relative, "b2");
  ExpectClose(p.b3, q.b3, relative, "b3");
  ExpectClose(p.b4, q.b4, relative, "b4");
  ExpectClose(p.gravity, q.gravity, relative, "gravity");

  const InitialCondition& i = a.initial;
  const InitialCondition& j = b.initial;
  EXPECT_EQ(i.kind, j.kind);
  ExpectClose(i.phi1_0, j.phi1_0, relative, "initial.phi1_0");
  ExpectClose(i.l1_offset, j.l1_offset, relative, "initial.l1_offset");
  ExpectClose(i.phi7_offset, j.phi7_offset, relative, "initial.phi7_offset");
  for (int c = 0; c < 3; ++c) {
    ExpectClose(i.position[c], j.position[c], relative,
                "initial.position[" + std::to_string(c) + "]");
    ExpectClose(i.velocity[c], j.velocity[c], relative,
                "initial.velocity[" + std::to_string(c) + "]");
  }

  const SolverOptions& o = a.solver;
  const SolverOptions& r = b.solver;
  EXPECT_EQ(o.friction_method, r.friction_method);
  EXPECT_EQ(o.formulation, r.formulation);
  EXPECT_EQ(o.integrator, r.integrator);
  EXPECT_EQ(o.friction_max_iterations, r.friction_max_iterations);
  ExpectClose(o.friction_tolerance, r.friction_tolerance, relative, "solver.friction_tolerance");
  ExpectClose(o.step, r.step, relative, "solver.step");
  ExpectClose(o.relative_tolerance, r.relative_tolerance, relative, "solver.relative_tolerance");
  ExpectClose(o.absolute_tolerance, r.absolute_tolerance, relative, "solver.absolute_tolerance");
  ExpectClose(o.max_step, r.max_step, relative, "solver.max_step");
  ExpectClose(o.min_step, r.min_step, relative, "solver.min_step");
  EXPECT_EQ(o.max_step_attempts, r.max_step_attempts) << "solver.max_step_attempts";

  EXPECT_EQ(a.stop.kind, b.stop.kind);
  EXPECT_EQ(a.stop.semicycles, b.stop.semicycles);
  ExpectClose(a.stop.final_time, b.stop.final_time, relative, "stop.final_time");
  ExpectClose(a.stop.max_time, b.stop.max_time, relative, "stop.max_time");
}

}  // namespace swingplate::convert::testing
