#include "solver/parameters.h"

#include <cmath>
#include <string>

#include "text/excerpt.h"

namespace swingplate {

double Parameters::EquivalentInertia() const {
  double je = plate_mass * links[0].length * links[0].length;
  for (const LinkParameters& l : links) je += l.inertia + l.mass * l.com_distance * l.com_distance;
  return je;
}

Result<Preset> ParsePreset(std::string_view name) {
  if (name.empty() || name == "as_printed") return Preset::kAsPrinted;
  if (name == "paper_reproduction") return Preset::kPaperReproduction;
  return Status::InvalidArgument(
      "preset",
      "unknown preset " + Excerpt(name) + "; expected \"as_printed\" or \"paper_reproduction\"");
}

std::string_view PresetName(Preset preset) {
  return preset == Preset::kPaperReproduction ? "paper_reproduction" : "as_printed";
}

double ViscosityFromDampingFactor(double damping_factor, double stiffness, double plate_mass) {
  return 2.0 * damping_factor * std::sqrt(3.0 * stiffness * plate_mass) / 3.0;
}

double DampingFactorFromViscosity(double viscosity, double stiffness, double plate_mass) {
  return 3.0 * viscosity / (2.0 * std::sqrt(3.0 * stiffness * plate_mass));
}

Parameters PresetParameters(Preset preset) {
  Parameters p;
  // Reading 2: the paper's figures fit Je = 3005.892 kg m^2, i.e. J_k such that
  // sum_k (J_k + m_k d_k^2) + m4 l1^2 = Je with three equal links:
  // J_k = (3005.892 - 3000) / 3 - 5 * 0.25 = 0.714 exactly (in decimals; the
  // expression in doubles gives 0.7139999999999418, which the API would then
  // report as the preset's value).
  const double link_inertia = preset == Preset::kPaperReproduction ? 0.714 : 0.4167;
  for (LinkParameters& l : p.links) {
    l.inertia = link_inertia;
    l.viscosity = ViscosityFromDampingFactor(0.1, l.stiffness, p.plate_mass);
  }
  return p;
}

void ApplyDesignVariant(Parameters* p, double delta_l, double delta_b) {
  p->links[1].length += delta_l;
  p->b1 -= delta_b;
  p->b2 += delta_b;
}

namespace {

// Adds a problem unless v is finite and satisfies `ok`.
void Check(double v, bool ok, const std::string& field, const char* rule, ProblemList* problems) {
  if (!std::isfinite(v)) {
    problems->Add(field, "must be a finite number");
  } else if (!ok) {
    problems->Add(field, rule);
  } else if (std::abs(v) > kMaxParameterMagnitude) {
    problems->Add(field, "must be <= 1e+15 in magnitude (the largest accepted)");
  }
}

}  // namespace

void ValidateParameters(const Parameters& p, ProblemList* problems) {
  for (int k = 0; k < 3; ++k) {
    const LinkParameters& l = p.links[static_cast<size_t>(k)];
    const std::string prefix = "model.link" + std::to_string(k + 1) + ".";
    Check(l.mass, l.mass > 0, prefix + "mass_kg", "must be > 0", problems);
    Check(l.inertia, l.inertia >= 0, prefix + "inertia_kg_m2", "must be >= 0", problems);
    Check(l.length, l.length > 0, prefix + "length_m", "must be > 0", problems);
    Check(l.com_distance, l.com_distance >= 0 && l.com_distance <= l.length,
          prefix + "com_distance_m", "must lie on the link: 0 <= d <= length", problems);
    Check(l.stiffness, l.stiffness > 0, prefix + "stiffness_n_per_m", "must be > 0", problems);
    Check(l.viscosity, l.viscosity >= 0, prefix + "viscosity_n_s_per_m", "must be >= 0", problems);
  }
  Check(p.plate_mass, p.plate_mass > 0, "model.plate.mass_kg", "must be > 0", problems);
  Check(p.plate_inertia, p.plate_inertia > 0, "model.plate.inertia_kg_m2", "must be > 0", problems);
  // One message for the plate's hinge spacing: the three rules share a cause.
  if (!(std::isfinite(p.b1 + p.b2) && p.b1 + p.b2 > 0)) {
    Check(p.b1 + p.b2, false, "model.plate.b2_m", "b1 + b2 (after delta_b_m) must be > 0",
          problems);
  } else {
    Check(p.b1, p.b1 > 0, "model.plate.b1_m",
          "b1 (after delta_b_m: b1 - Db) must be > 0, the hinges O1, O3, O5 in order", problems);
    Check(p.b2, p.b2 > 0, "model.plate.b2_m",
          "b2 (after delta_b_m: b2 + Db) must be > 0, the hinges O1, O3, O5 in order", problems);
  }
  Check(p.b3, true, "model.plate.b3_m", "", problems);
  Check(p.b4, true, "model.plate.b4_m", "", problems);
  Check(p.gravity, p.gravity > 0, "model.gravity_m_s2", "must be > 0", problems);
  for (int j = 0; j < 6; ++j) {
    const HingeParameters& h = p.hinges[static_cast<size_t>(j)];
    const std::string prefix = "model.hinge" + std::to_string(j + 1) + ".";
    Check(h.friction_radius, h.friction_radius >= 0, prefix + "friction_radius_m", "must be >= 0",
          problems);
    Check(h.friction_torque, h.friction_torque >= 0, prefix + "friction_torque_nm",
          "must be >= 0 (M_j0 is a magnitude, eq 11)", problems);
  }
  const FrictionLawParameters& f = p.friction_law;
  Check(f.static_ratio, f.static_ratio >= 1.0 && f.static_ratio <= 100.0,
        "model.friction_law.static_ratio", "must be in [1, 100] (mu_s >= mu_d)", problems);
  const bool stiction_ok = std::isfinite(f.stiction_velocity) && f.stiction_velocity > 0 &&
                           f.stiction_velocity <= 1000.0;
  Check(f.stiction_velocity, stiction_ok, "model.friction_law.stiction_velocity_rad_s",
        "must be in (0, 1000]", problems);
  if (stiction_ok)
    Check(f.transition_velocity, f.transition_velocity >= f.stiction_velocity,
          "model.friction_law.transition_velocity_rad_s",
          "must be >= model.friction_law.stiction_velocity_rad_s", problems);
}

Status ValidateParameters(const Parameters& p) {
  ProblemList problems;
  ValidateParameters(p, &problems);
  return problems.ToStatus();
}

}  // namespace swingplate
