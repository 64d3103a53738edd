// ModelInfo: what GetModelInfo answers, built from the converter's own tables:
// every numeric scenario field path (unit, as-printed default, valid range,
// description), the presets, the history channels and the field aliases. The
// server fills in its limits (left empty here).
//
// Thread safety: stateless; safe from any thread.
#pragma once

#include <string_view>

#include "swingplate/v1/service.pb.h"

namespace swingplate::convert {

v1::ModelInfo BuildModelInfo();

// ParameterInfo.typical_scale of a canonical scenario field path: the size of
// the values the parameter takes, which a sensitivity's relative step
// multiplies when the value is 0. The as-printed default where it is not 0;
// for the offsets that default to 0, the paper's design variants (Dl, Db,
// L1's offset: 0.1 mm, docs/model.md items 3-4); 1 (in the field's unit)
// for the rest.
double TypicalScale(std::string_view canonical_path);

}  // namespace swingplate::convert
