// ModelInfo: it lists every numeric scenario field exactly once, its defaults
// are what an empty scenario resolves to, and its ranges are the ones the
// converter enforces (values at and beyond each bound are accepted or rejected
// as advertised, naming that field).
#include "convert/model_info.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "convert/field_paths.h"
#include "convert/scenario_conversion.h"

namespace swingplate::convert {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;

void CollectNumericPaths(const Descriptor& type, const std::string& prefix,
                         std::vector<std::string>* out) {
  for (int i = 0; i < type.field_count(); ++i) {
    const FieldDescriptor& f = *type.field(i);
    const std::string path = prefix + f.name();
    if (path == "provenance") continue;  // informational, not a parameter (scenario.proto)
    if (f.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      CollectNumericPaths(*f.message_type(), path + ".", out);
    } else if (f.cpp_type() != FieldDescriptor::CPPTYPE_STRING &&
               f.cpp_type() != FieldDescriptor::CPPTYPE_BOOL &&
               f.cpp_type() != FieldDescriptor::CPPTYPE_ENUM) {
      out->push_back(path);
    }
  }
}

std::map<std::string, v1::ParameterInfo> ParametersByField(const v1::ModelInfo& info) {
  std::map<std::string, v1::ParameterInfo> m;
  for (const v1::ParameterInfo& p : info.parameters())
    EXPECT_TRUE(m.emplace(p.field(), p).second) << p.field();
  return m;
}

TEST(ModelInfo, ListsEveryNumericScenarioFieldOnce) {
  std::vector<std::string> paths;
  CollectNumericPaths(*v1::Scenario::descriptor(), "", &paths);
  const v1::ModelInfo info = BuildModelInfo();
  const auto by_field = ParametersByField(info);
  EXPECT_EQ(paths.size(), by_field.size());
  EXPECT_EQ(paths.size(),
            73u);  // 8 model + 6 plate + 3 x 7 link + 6 x 2 hinge + 3 friction law + 6 + 6 initial
                   // + 8 solver + 3 stop
  for (const std::string& path : paths) {
    auto it = by_field.find(path);
    ASSERT_NE(it, by_field.end()) << path;
    EXPECT_FALSE(it->second.unit().empty()) << path;
    EXPECT_FALSE(it->second.description().empty()) << path;
    EXPECT_TRUE(CanonicalScenarioPath(path, path).ok()) << path;
  }
  EXPECT_EQ(by_field.at("initial.equilibrium.phi1_deg").unit(), "deg");
  EXPECT_EQ(by_field.at("model.stiffness_n_per_m").unit(), "N/m");
}

TEST(ModelInfo, DefaultsAreTheAsPrintedValues) {
  const auto p = ParametersByField(BuildModelInfo());
  EXPECT_EQ(p.at("model.stiffness_n_per_m").default_value(), 5e8);
  EXPECT_NEAR(p.at("model.damping_factor").default_value(), 0.1, 1e-15);
  EXPECT_NEAR(p.at("model.viscosity_n_s_per_m").default_value(), 141421.35623730952, 1e-8);
  EXPECT_EQ(p.at("model.friction_radius_m").default_value(), 0.025);
  EXPECT_EQ(p.at("model.friction_torque_nm").default_value(), 0.0);
  EXPECT_EQ(p.at("model.gravity_m_s2").default_value(), 9.81);
  EXPECT_EQ(p.at("model.friction_law.static_ratio").default_value(), 1.0);
  EXPECT_EQ(p.at("model.friction_law.stiction_velocity_rad_s").default_value(), 1e-3);
  EXPECT_EQ(p.at("model.friction_law.transition_velocity_rad_s").default_value(), 1.5e-3);
  EXPECT_EQ(p.at("model.delta_l_m").default_value(), 0.0);
  EXPECT_EQ(p.at("model.plate.mass_kg").default_value(), 3000.0);
  EXPECT_EQ(p.at("model.plate.inertia_kg_m2").default_value(), 1250.0);
  EXPECT_EQ(p.at("model.plate.b4_m").default_value(), 0.5);
  EXPECT_EQ(p.at("model.link2.inertia_kg_m2").default_value(), 0.4167);
  EXPECT_EQ(p.at("model.link3.com_distance_m").default_value(), 0.5);
  EXPECT_EQ(p.at("model.hinge6.friction_radius_m").default_value(), 0.025);
  EXPECT_EQ(p.at("initial.equilibrium.phi1_deg").default_value(), -30.0);
  EXPECT_EQ(p.at("initial.explicit_state.l1_m").default_value(), 1.0);
  EXPECT_EQ(p.at("solver.step_s").default_value(), 1e-3);
  EXPECT_EQ(p.at("solver.friction_tolerance_nm").default_value(), 1e-9);
  EXPECT_EQ(p.at("solver.friction_max_iterations").default_value(), 100.0);
  EXPECT_EQ(p.at("solver.max_step_attempts").default_value(), 1e8);
  EXPECT_EQ(p.at("stop.semicycles").default_value(), 1.0);
  EXPECT_EQ(p.at("stop.max_time_s").default_value(), 20.0);
}

// The value of `field` in a rejection of a scenario with only `path` = value.
std::string Rejects(const std::string& path, double value) {
  v1::Scenario m;
  if (path.rfind("stop.", 0) == 0) m.mutable_stop()->set_kind(v1::STOP_SEMICYCLES);
  EXPECT_TRUE(SetScenarioNumber(&m, path, value, path).ok()) << path;
  Result<Scenario> s = ResolveScenario(m);
  return s.ok() ? "(accepted)" : s.status().field();
}

TEST(ModelInfo, RangesAreTheEnforcedRules) {
  const v1::ModelInfo info = BuildModelInfo();
  int bounded = 0;
  for (const v1::ParameterInfo& p : info.parameters()) {
    SCOPED_TRACE(p.field());
    const bool integer = p.field() == "solver.friction_max_iterations" ||
                         p.field() == "stop.semicycles" || p.field() == "solver.max_step_attempts";
    EXPECT_EQ(Rejects(p.field(), p.default_value()), "(accepted)");
    if (std::isfinite(p.min())) {
      ++bounded;
      const double below =
          integer ? p.min() - 1 : p.min() - std::max(1e-6, 1e-6 * std::abs(p.min()));
      EXPECT_EQ(Rejects(p.field(), below), p.field());
      EXPECT_EQ(Rejects(p.field(), p.min()), p.min_exclusive() ? p.field() : "(accepted)");
    } else {
      EXPECT_EQ(p.min(), -INFINITY);
    }
    if (std::isfinite(p.max())) {
      const bool max_exclusive = p.description().find("maximum is exclusive") != std::string::npos;
      const double above =
          integer ? p.max() + 1 : p.max() + std::max(1e-6, 1e-6 * std::abs(p.max()));
      EXPECT_EQ(Rejects(p.field(), above), p.field());
      EXPECT_EQ(Rejects(p.field(), p.max()), max_exclusive ? p.field() : "(accepted)");
    } else {
      EXPECT_EQ(p.max(), INFINITY);
    }
    if (!integer) {  // SetScenarioNumber already refuses a NaN count
      EXPECT_EQ(Rejects(p.field(), NAN), p.field());
    }
  }
  EXPECT_GT(bounded, 50);
}

TEST(ModelInfo, PresetsChannelsAndAliases) {
  const v1::ModelInfo info = BuildModelInfo();
  EXPECT_FALSE(info.version().empty());
  ASSERT_EQ(info.presets_size(), 2);
  EXPECT_EQ(info.presets(0).name(), "as_printed");
  EXPECT_EQ(info.presets(1).name(), "paper_reproduction");
  for (const v1::PresetInfo& p : info.presets()) {
    EXPECT_TRUE(ParsePreset(p.name()).ok()) << p.name();
    EXPECT_FALSE(p.description().empty());
  }
  ASSERT_EQ(info.channels_size(), kNumChannels);
  EXPECT_EQ(info.channels(0).name(), "t");
  EXPECT_EQ(info.channels(0).unit(), "s");
  EXPECT_EQ(info.channels(kN2).name(), "N2");
  EXPECT_EQ(info.channels(kN2).unit(), "N");
  EXPECT_EQ(info.channels(kM1).unit(), "N m");
  for (int c = 0; c < kNumChannels; ++c)
    EXPECT_EQ(info.channels(c).description(), GetChannelInfo(c).description);
  const auto by_field = ParametersByField(info);
  ASSERT_EQ(static_cast<size_t>(info.aliases_size()), ScenarioAliases().size());
  for (const v1::FieldAlias& a : info.aliases())
    EXPECT_EQ(by_field.count(a.field()), 1u) << a.alias();
  EXPECT_FALSE(info.has_limits());
}

}  // namespace
}  // namespace swingplate::convert
