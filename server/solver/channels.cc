#include "solver/channels.h"

namespace swingplate {
namespace {

constexpr std::array<ChannelInfo, kNumChannels> kChannels = {{
    {"t", "s", "time"},
    {"phi1", "rad", "q1: angle of link 1 from the downward vertical"},
    {"L1", "m", "q2: deformed length of link 1, l1 + s1"},
    {"phi7", "rad", "q3: angle of the plate"},
    {"phi1_dot", "rad/s", "d phi1 / dt"},
    {"L1_dot", "m/s", "d L1 / dt"},
    {"phi7_dot", "rad/s", "d phi7 / dt"},
    {"phi1_ddot", "rad/s^2", "d^2 phi1 / dt^2"},
    {"L1_ddot", "m/s^2", "d^2 L1 / dt^2"},
    {"phi7_ddot", "rad/s^2", "d^2 phi7 / dt^2"},
    {"phi3", "rad", "angle of link 2 (eqs 1-2)"},
    {"phi5", "rad", "angle of link 3 (eqs 3-4)"},
    {"s1", "m", "deformation of member 1"},
    {"s2", "m", "deformation of member 2"},
    {"s3", "m", "deformation of member 3"},
    {"N1", "N", "O1: horizontal (y) force of the ground on link 1"},
    {"N2", "N", "O2: force along link 1 (member force, tension > 0, eq 12)"},
    {"N3", "N", "O3: horizontal (y) force of the ground on link 2"},
    {"N4", "N", "O4: force along link 2 (member force, tension > 0, eq 12)"},
    {"N5", "N", "O5: horizontal (y) force of the ground on link 3"},
    {"N6", "N", "O6: force along link 3 (member force, tension > 0, eq 12)"},
    {"T1", "N", "O1: vertical (x) force of the ground on link 1"},
    {"T2", "N", "O2: force of the plate on link 1 across the link"},
    {"T3", "N", "O3: vertical (x) force of the ground on link 2"},
    {"T4", "N", "O4: force of the plate on link 2 across the link"},
    {"T5", "N", "O5: vertical (x) force of the ground on link 3"},
    {"T6", "N", "O6: force of the plate on link 3 across the link"},
    {"M1", "N m", "friction torque in O1 (eq 11)"},
    {"M2", "N m", "friction torque in O2 (eq 11)"},
    {"M3", "N m", "friction torque in O3 (eq 11)"},
    {"M4", "N m", "friction torque in O4 (eq 11)"},
    {"M5", "N m", "friction torque in O5 (eq 11)"},
    {"M6", "N m", "friction torque in O6 (eq 11)"},
    {"kinetic_energy", "J", "T"},
    {"potential_energy", "J", "V (gravity and springs)"},
    {"friction_work", "J", "energy dissipated by hinge friction since t = 0"},
    {"damping_work", "J", "energy dissipated by the dashpots since t = 0"},
    {"energy_balance", "J", "T + V + dissipated work (constant up to integration error)"},
    {"friction_iterations", "1", "iterations of this sample's friction solve"},
}};

}  // namespace

const ChannelInfo& GetChannelInfo(int channel) {
  return kChannels.at(static_cast<size_t>(channel));
}

std::optional<int> FindChannel(std::string_view name) {
  for (int i = 0; i < kNumChannels; ++i) {
    if (kChannels[static_cast<size_t>(i)].name == name) return i;
  }
  return std::nullopt;
}

}  // namespace swingplate
