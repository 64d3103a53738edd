#include "convert/model_info.h"

#include "convert/field_paths.h"
#include "convert/parameter_specs.h"
#include "solver/channels.h"
#include "solver/parameters.h"

namespace swingplate::convert {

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
