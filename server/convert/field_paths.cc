#include "convert/field_paths.h"

#include <cctype>
#include <string>

#include "convert/field_reflection.h"
#include "convert/scenario_conversion.h"
#include "text/excerpt.h"

namespace swingplate::convert {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

// Uniform model values and the per-member field each one stands for.
struct UniformField {
  std::string_view path;
  std::string_view member_field;
  bool per_hinge;  // else per link
};
constexpr UniformField kUniformFields[] = {
    {"model.stiffness_n_per_m", "stiffness_n_per_m", false},
    {"model.viscosity_n_s_per_m", "viscosity_n_s_per_m", false},
    {"model.damping_factor", "damping_factor", false},
    {"model.friction_radius_m", "friction_radius_m", true},
    {"model.friction_torque_nm", "friction_torque_nm", true},
};

// Fields whose unset value means "no change" (0), independent of the preset:
// the resolved scenario folds them into other values.
constexpr std::string_view kZeroWhenUnset[] = {"model.delta_l_m", "model.delta_b_m",
                                               "initial.equilibrium.l1_offset_m",
                                               "initial.equilibrium.phi7_offset_deg"};

// Resolved values that include a design variant; their own default is the
// preset's value before the variant.
constexpr std::string_view kBeforeDesignVariant[] = {"model.link2.length_m", "model.plate.b1_m",
                                                     "model.plate.b2_m"};

bool StartsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}
bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

bool HasField(const Message& m, std::string_view name) {
  const FieldDescriptor* f = m.GetDescriptor()->FindFieldByName(std::string(name));
  return f != nullptr && m.GetReflection()->HasField(m, f);
}

// The value `path` has in the resolved scenario of `base` (ToMessage makes
// every field explicit). Member damping factors are derived from beta_k.
Result<double> ResolvedValue(const v1::Scenario& base, const std::string& path) {
  Result<Scenario> resolved = ResolveScenario(base);
  if (!resolved.ok()) return resolved.status();
  if (StartsWith(path, "model.link") && EndsWith(path, ".damping_factor")) {
    const int k = path[10] - '1';
    const LinkParameters& l = resolved->parameters.links[static_cast<size_t>(k)];
    return DampingFactorFromViscosity(l.viscosity, l.stiffness, resolved->parameters.plate_mass);
  }
  const v1::Scenario full = ToMessage(*resolved);
  Result<FieldChain> chain = ResolveNumericPath(*v1::Scenario::descriptor(), path, path);
  if (!chain.ok()) return chain.status();
  if (std::optional<double> v = ReadIfSet(full, *chain)) return *v;
  return Status::Internal("the resolved scenario has no value for " + path);
}

v1::Scenario PresetOnly(const v1::Scenario& m) {
  v1::Scenario p;
  p.set_preset(m.preset());
  return p;
}

// What an unset field means for this scenario: the value that, when set
// explicitly, leaves the resolved scenario unchanged (used as the base value
// of relative sensitivity steps).
Result<double> UnsetValue(const v1::Scenario& m, const std::string& path) {
  for (std::string_view z : kZeroWhenUnset)
    if (path == z) return 0.0;
  for (std::string_view b : kBeforeDesignVariant)
    if (path == b) return ResolvedValue(PresetOnly(m), path);
  for (const UniformField& u : kUniformFields) {
    if (path != u.path) continue;
    const int members = u.per_hinge ? 6 : 3;
    const bool damping = !u.per_hinge && u.member_field != "stiffness_n_per_m";
    for (int i = 1; i <= members; ++i) {
      const std::string member = (u.per_hinge ? "hinge" : "link") + std::to_string(i);
      const Message& msg = m.model().GetReflection()->GetMessage(
          m.model(), v1::Model::descriptor()->FindFieldByName(member));
      const bool own = damping
                           ? HasField(msg, "viscosity_n_s_per_m") || HasField(msg, "damping_factor")
                           : HasField(msg, u.member_field);
      if (!own) return ResolvedValue(m, "model." + member + "." + std::string(u.member_field));
    }
    // Every member has its own value: the uniform one has no effect.
    return ResolvedValue(PresetOnly(m), "model." + std::string(u.per_hinge ? "hinge1." : "link1.") +
                                            std::string(u.member_field));
  }
  v1::Scenario base = m;
  if (StartsWith(path, "initial.explicit_state.") && !m.initial().has_explicit_state()) {
    base.mutable_initial()->mutable_explicit_state();
  } else if (StartsWith(path, "initial.equilibrium.") && m.initial().has_explicit_state()) {
    base.mutable_initial()->mutable_equilibrium();
  }
  return ResolvedValue(base, path);
}

bool IsIndex(std::string_view s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& ScenarioAliases() {
  static const std::vector<std::pair<std::string, std::string>> aliases = {
      {"stiffness", "model.stiffness_n_per_m"},
      {"c", "model.stiffness_n_per_m"},
      {"damping", "model.damping_factor"},
      {"D", "model.damping_factor"},
      {"viscosity", "model.viscosity_n_s_per_m"},
      {"beta", "model.viscosity_n_s_per_m"},
      {"dl", "model.delta_l_m"},
      {"db", "model.delta_b_m"},
      {"r", "model.friction_radius_m"},
      {"m0", "model.friction_torque_nm"},
      {"g", "model.gravity_m_s2"},
      {"mass", "model.plate.mass_kg"},
      {"m4", "model.plate.mass_kg"},
      {"j4", "model.plate.inertia_kg_m2"},
      {"phi1", "initial.equilibrium.phi1_deg"},
      {"step", "solver.step_s"},
      {"h", "solver.step_s"},
      {"tolerance", "solver.friction_tolerance_nm"},
      {"semicycles", "stop.semicycles"},
      {"final_time", "stop.final_time_s"},
      {"max_time", "stop.max_time_s"},
  };
  return aliases;
}

Result<std::string> CanonicalScenarioPath(std::string_view path_or_alias,
                                          std::string_view field_name_for_errors) {
  std::string path(path_or_alias);
  for (const auto& [alias, canonical] : ScenarioAliases()) {
    if (alias == path_or_alias) {
      path = canonical;
      break;
    }
  }
  Result<FieldChain> chain =
      ResolveNumericPath(*v1::Scenario::descriptor(), path, field_name_for_errors);
  if (!chain.ok()) return chain.status();
  if (path.rfind("provenance.", 0) == 0) {
    return Status::InvalidArgument(std::string(field_name_for_errors),
                                   Excerpt(path) +
                                       " is informational (what a resolved scenario was asked "
                                       "for), not a parameter");
  }
  return path;
}

std::string ExclusiveScenarioField(std::string_view canonical_path) {
  constexpr std::string_view kViscosity = "viscosity_n_s_per_m";
  constexpr std::string_view kDamping = "damping_factor";
  const size_t dot = canonical_path.rfind('.');
  if (!StartsWith(canonical_path, "model.") || dot == std::string_view::npos) return "";
  const std::string_view leaf = canonical_path.substr(dot + 1);
  const std::string level(canonical_path.substr(0, dot + 1));
  if (leaf == kViscosity) return level + std::string(kDamping);
  if (leaf == kDamping) return level + std::string(kViscosity);
  return "";
}

Status SetScenarioNumber(v1::Scenario* scenario, std::string_view canonical_path, double value,
                         std::string_view field_name_for_errors) {
  const std::string name(field_name_for_errors.empty() ? canonical_path : field_name_for_errors);
  Result<std::string> path = CanonicalScenarioPath(canonical_path, name);
  if (!path.ok()) return path.status();
  Result<FieldChain> chain = ResolveNumericPath(*v1::Scenario::descriptor(), *path, name);
  if (!chain.ok()) return chain.status();
  if (Status s = WriteNumber(scenario, *chain, value, name); !s.ok()) return s;
  const std::string other = ExclusiveScenarioField(*path);
  if (!other.empty()) {
    Message* parent = scenario;
    for (size_t i = 0; i + 1 < chain->size(); ++i)
      parent = parent->GetReflection()->MutableMessage(parent, (*chain)[i]);
    const std::string leaf = other.substr(other.rfind('.') + 1);
    parent->GetReflection()->ClearField(parent, parent->GetDescriptor()->FindFieldByName(leaf));
  }
  return Status::Ok();
}

Result<double> GetScenarioNumber(const v1::Scenario& scenario, std::string_view canonical_path) {
  Result<std::string> path = CanonicalScenarioPath(canonical_path, canonical_path);
  if (!path.ok()) return path.status();
  Result<FieldChain> chain = ResolveNumericPath(*v1::Scenario::descriptor(), *path, *path);
  if (!chain.ok()) return chain.status();
  if (std::optional<double> v = ReadIfSet(scenario, *chain)) return *v;
  return UnsetValue(scenario, *path);
}

Result<double> GetSummaryNumber(const v1::Summary& summary, std::string_view path,
                                std::string_view field_name_for_errors) {
  const std::string name(field_name_for_errors.empty() ? path : field_name_for_errors);
  const std::string quoted = Quoted(path);
  std::vector<std::string> segments;
  for (size_t start = 0;;) {
    const size_t dot = path.find('.', start);
    segments.emplace_back(
        path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  const Message* current = &summary;
  for (size_t i = 0; i < segments.size(); ++i) {
    const bool last = i + 1 == segments.size();
    const FieldDescriptor* field = current->GetDescriptor()->FindFieldByName(segments[i]);
    if (field == nullptr) {
      return Status::InvalidArgument(name, "unknown summary field " + quoted + ": " +
                                               current->GetDescriptor()->name() + " has no field " +
                                               Excerpt(segments[i]));
    }
    const auto& r = *current->GetReflection();
    if (field->is_repeated()) {
      // The next segment selects an element: a channel name or an index.
      if (last) {
        return Status::InvalidArgument(
            name, quoted + ": \"" + segments[i] +
                      "\" is repeated; name an element (a channel such as N2, or an index)");
      }
      const std::string& key = segments[++i];
      const bool element_last = i + 1 == segments.size();
      const int size = r.FieldSize(*current, field);
      const int index = IsIndex(key) ? std::stoi(key) : -1;
      if (field->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE) {
        if (!IsNumericField(*field) || !element_last)
          return Status::InvalidArgument(name, quoted + " is not a numeric field");
        if (index < 0 || index >= size) {
          return Status::InvalidArgument(name, quoted + ": index " + Excerpt(key) +
                                                   " out of range (size " + std::to_string(size) +
                                                   ")");
        }
        return ReadRepeatedNumber(*current, *field, index);
      }
      const Message* element = nullptr;
      for (int e = 0; e < size && element == nullptr; ++e) {
        const Message& candidate = r.GetRepeatedMessage(*current, field, e);
        const FieldDescriptor* channel = candidate.GetDescriptor()->FindFieldByName("channel");
        if (channel != nullptr && candidate.GetReflection()->GetString(candidate, channel) == key)
          element = &candidate;
      }
      if (element == nullptr && index >= 0 && index < size)
        element = &r.GetRepeatedMessage(*current, field, index);
      if (element == nullptr) {
        return Status::InvalidArgument(name, quoted + ": this summary has no element " +
                                                 Excerpt(key) + " in " + segments[i - 1]);
      }
      if (element_last)
        return Status::InvalidArgument(name, quoted + " names a message, not a number");
      current = element;
      continue;
    }
    if (field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      if (last) return Status::InvalidArgument(name, quoted + " names a message, not a number");
      current = &r.GetMessage(*current, field);
      continue;
    }
    if (!IsNumericField(*field) || !last) {
      return Status::InvalidArgument(name, quoted + " is not a numeric field (it is a " +
                                               std::string(field->cpp_type_name()) + ")");
    }
    return ReadNumber(*current, *field);
  }
  return Status::InvalidArgument(name, "empty summary field path");
}

}  // namespace swingplate::convert
