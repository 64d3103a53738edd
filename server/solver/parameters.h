// Parameters: the physical model of the swinging plate (docs/model.md, paper
// section 4), fully resolved: one value per link and per hinge, SI units,
// angles in radians.
//
// Geometry (x vertically DOWN, y horizontal): ground hinges O1 = (0, 0),
// O3 = (0, b1), O5 = (0, b1 + b2); plate hinges O2, O4, O6 collinear on the
// plate with O2O4 = b1, O4O6 = b2; the plate's mass centre S4 lies b3 along the
// plate and b4 normal to it from O2.
//
// Presets: kAsPrinted is the paper's section 4 exactly (J_k = 0.4167 kg m^2);
// kPaperReproduction uses J_k = 0.714 kg m^2 so that the equivalent inertia is
// the stated Je = 3005.892 kg m^2 (docs/model.md reading 2). The preset's initial
// condition rule (springs starting Dl short, reading 3) lives in scenario.h.
//
// Thread safety: plain values.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "status/problem_list.h"
#include "status/status.h"

namespace swingplate {

// One connecting member k = 1, 2, 3: a rigid body turning about its ground
// hinge, ending in a massless spring-dashpot (eq 12).
struct LinkParameters {
  double mass = 5.0;          // m_k [kg]
  double inertia = 0.4167;    // J_k, centroidal [kg m^2]
  double length = 1.0;        // l_k, natural length [m]
  double com_distance = 0.5;  // d_k, ground hinge to mass centre [m]
  double stiffness = 5e8;     // c_k [N/m]
  double viscosity = 0.0;     // beta_k [N s/m]
};

// One hinge j = 1..6 (O1..O6): friction law eq 11.
struct HingeParameters {
  double friction_radius = 0.025;  // r_j [m]
  double friction_torque = 0.0;    // M_j0 [N m], >= 0
};

// Which friction law the six hinges follow (docs/model.md "Friction laws").
enum class FrictionLawKind {
  kKineticCoulomb,  // eq 11: M_j = (r_j |F_j| + M_j0) sgn(thetadot_j), the paper's law
  // M_j = g(thetadot_j) (r_j |F_j| + M_j0) with a smooth g through zero
  // (stiction band |thetadot| < v_s, static peak mu_s / mu_d, back to the
  // dynamic value at v_t): the Adams-style regularised law.
  kRegularised,
  // Slips by eq 11; where the plate stops (phi1dot reverses, or creeps with
  // chattering signs) and the static capacities (static_ratio times the
  // dynamic ones) can hold it (solver/holding.h), it sticks: the run records
  // the rest state and ends there. Otherwise it slips on.
  kStickSlip,
};

// The law's parameters. r_j and M_j0 (HingeParameters) are the dynamic
// friction arm and preload (Adams: mu_d R_j and mu_d R_j F_preload); the
// static ones are static_ratio times them.
struct FrictionLawParameters {
  FrictionLawKind kind = FrictionLawKind::kKineticCoulomb;
  double static_ratio = 1.0;            // mu_s / mu_d, in [1, 100]
  double stiction_velocity = 1e-3;      // v_s [rad/s], > 0
  double transition_velocity = 1.5e-3;  // v_t [rad/s], >= v_s (Adams' default 1.5 v_s)
};

struct Parameters {
  std::array<LinkParameters, 3> links;
  double plate_mass = 3000.0;     // m4 [kg]
  double plate_inertia = 1250.0;  // J4 [kg m^2]
  double b1 = 1.0;                // O1O3 = O2O4 [m]
  double b2 = 1.0;                // O3O5 = O4O6 [m]
  double b3 = 1.0;                // along the plate, O2 to S4 [m]
  double b4 = 0.5;                // normal to the plate, O2 to S4 [m]
  double gravity = 9.81;          // g [m/s^2] (reading 1: 9.81, not 9.80665)
  std::array<HingeParameters, 6> hinges;
  FrictionLawParameters friction_law;

  // sum_k (J_k + m_k d_k^2) + m4 l1^2: the pendulum's equivalent inertia Je.
  double EquivalentInertia() const;
};

enum class Preset { kAsPrinted, kPaperReproduction };

// "as_printed" | "paper_reproduction"; the empty name means kAsPrinted.
Result<Preset> ParsePreset(std::string_view name);
std::string_view PresetName(Preset preset);

// Section 4 values with Dl = Db = 0, c = 5e8 N/m, D = 0.1, r = 0.025 m, M0 = 0.
Parameters PresetParameters(Preset preset);

// The paper's damping factor for three identical members (section 4):
// D = 3 beta / (2 sqrt(3 c m4))  <=>  beta = 2 D sqrt(3 c m4) / 3.
double ViscosityFromDampingFactor(double damping_factor, double stiffness, double plate_mass);
double DampingFactorFromViscosity(double viscosity, double stiffness, double plate_mass);

// Design variants of section 4: link 2 is Dl longer (l2 += Dl); the middle
// member is shifted by Db (b1 -= Db, b2 += Db).
void ApplyDesignVariant(Parameters* p, double delta_l, double delta_b);

// The largest magnitude any parameter may have (SI units): far beyond any
// mechanism, and small enough that the model's products of two or three of
// them (sqrt(3 c m4), m g l, ...) stay finite. Checked on the resolved values,
// so derived ones (l2 + Dl, a viscosity from D) are bounded too.
inline constexpr double kMaxParameterMagnitude = 1e15;

// Rejects non-finite, non-positive, too large (kMaxParameterMagnitude) and
// geometrically impossible values. The
// field names are the scenario API's paths (proto/swingplate/v1/scenario.proto)
// so that an error points at what the user typed. Every problem is reported
// (InvalidArguments, one per field; see status/problem_list.h).
Status ValidateParameters(const Parameters& p);
// The same checks, adding each problem to `problems`.
void ValidateParameters(const Parameters& p, ProblemList* problems);

}  // namespace swingplate
