// Channels: the quantities a time-history sample carries, with names and SI
// units. A sample is a flat array of kNumChannels doubles indexed by Channel,
// so that sinks, CSV writers and the streaming service select and pack columns
// without per-step allocation.
//
// Hinge forces (docs/model.md "Hinge forces"): for j = 1, 3, 5, N_j is the
// horizontal (y) and T_j the vertical (x) component of the force the ground
// exerts on the link; for j = 2, 4, 6 they are the components along and across
// the link of the force the plate exerts on it (N_2k = c_k s_k + beta_k sdot_k,
// eq 12, tension positive). M_j is the friction torque of eq 11.
//
// Thread safety: immutable tables; safe from any thread.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace swingplate {

enum Channel : int {
  kTime = 0,
  kPhi1,
  kL1,
  kPhi7,  // q
  kPhi1Dot,
  kL1Dot,
  kPhi7Dot,  // qdot
  kPhi1DDot,
  kL1DDot,
  kPhi7DDot,  // qddot
  kPhi3,
  kPhi5,  // link angles (eqs 1, 3)
  kS1,
  kS2,
  kS3,  // member deformations s_k = L_k - l_k
  kN1,
  kN2,
  kN3,
  kN4,
  kN5,
  kN6,  // hinge force components
  kT1,
  kT2,
  kT3,
  kT4,
  kT5,
  kT6,
  kM1,
  kM2,
  kM3,
  kM4,
  kM5,
  kM6,  // friction torques (eq 11)
  kKineticEnergy,
  kPotentialEnergy,  // T, V
  kFrictionWork,
  kDampingWork,         // dissipated since t = 0 (>= 0)
  kEnergyBalance,       // T + V + W_friction + W_damping
  kFrictionIterations,  // iterations of this sample's friction solve
  kNumChannels
};

struct ChannelInfo {
  std::string_view name;
  std::string_view unit;
  std::string_view description;
};

const ChannelInfo& GetChannelInfo(int channel);
std::optional<int> FindChannel(std::string_view name);

inline constexpr int kForceChannelFirst = kN1;  // N1..N6, T1..T6, M1..M6
inline constexpr int kForceChannelLast = kM6;

using SampleValues = std::array<double, kNumChannels>;

}  // namespace swingplate
