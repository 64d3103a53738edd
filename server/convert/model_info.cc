#include "convert/model_info.h"

#include <cmath>

#include "convert/field_paths.h"
#include "convert/parameter_specs.h"
#include "solver/channels.h"
#include "solver/parameters.h"

namespace swingplate::convert {

double TypicalScale(std::string_view canonical_path) {
  // Dl = +-0.1 mm is the paper's design variant (docs/model.md items 3-4);
  // Db and L1's offset shift the same lengths.
  constexpr double kDesignVariantM = 1e-4;
  for (std::string_view offset :
       {"model.delta_l_m", "model.delta_b_m", "initial.equilibrium.l1_offset_m"}) {
    if (canonical_path == offset) return kDesignVariantM;
  }
  const v1::Scenario as_printed;
  Result<double> value = GetScenarioNumber(as_printed, canonical_path);
  if (value.ok() && *value != 0 && std::isfinite(*value)) return std::abs(*value);
  return 1.0;
}

v1::ModelInfo BuildModelInfo() {
  v1::ModelInfo info;
  info.set_version("swingplate " SWINGPLATE_VERSION " (API swingplate.v1)");

  // Defaults are read from the resolved as-printed scenario, not restated, so
  // they are exactly what an empty scenario runs with.
  const v1::Scenario as_printed;
  for (const ParameterSpec& spec : ScenarioParameterSpecs()) {
    v1::ParameterInfo& p = *info.add_parameters();
    p.set_field(spec.path);
    p.set_unit(spec.unit);
    Result<double> value = GetScenarioNumber(as_printed, spec.path);
    p.set_default_value(value.ok() ? *value : 0.0);
    p.set_min(spec.min);
    p.set_max(spec.max);
    p.set_min_exclusive(spec.min_exclusive);
    p.set_typical_scale(TypicalScale(spec.path));
    p.set_description(spec.max_exclusive ? spec.description + " (the maximum is exclusive)"
                                         : spec.description);
  }

  v1::PresetInfo& printed = *info.add_presets();
  printed.set_name(std::string(PresetName(Preset::kAsPrinted)));
  printed.set_description(
      "the paper's section 4 values as printed (J1 = J2 = J3 = 0.4167 kg m^2) and the true static "
      "equilibrium "
      "as initial state; the default");
  v1::PresetInfo& reproduction = *info.add_presets();
  reproduction.set_name(std::string(PresetName(Preset::kPaperReproduction)));
  reproduction.set_description(
      "the setting that reproduces the paper's figures (docs/model.md readings 2-3): J_k = 0.714 "
      "kg m^2 "
      "from the "
      "stated Je = 3005.892 kg m^2, and every spring starting delta_l_m shorter than in static "
      "equilibrium "
      "(initial.equilibrium.start_short_by_delta_l defaults to true)");

  for (int c = 0; c < kNumChannels; ++c) {
    const ChannelInfo& ch = GetChannelInfo(c);
    v1::ChannelDescriptor& d = *info.add_channels();
    d.set_name(std::string(ch.name));
    d.set_unit(std::string(ch.unit));
    d.set_description(std::string(ch.description));
  }

  for (const auto& [alias, field] : ScenarioAliases()) {
    v1::FieldAlias& a = *info.add_aliases();
    a.set_alias(alias);
    a.set_field(field);
  }
  return info;
}

}  // namespace swingplate::convert
