// ModelInfo: what GetModelInfo answers, built from the converter's own tables:
// every numeric scenario field path (unit, as-printed default, valid range,
// description), the presets, the history channels and the field aliases. The
// server fills in its limits (left empty here).
//
// Thread safety: stateless; safe from any thread.
#pragma once

#include "swingplate/v1/service.pb.h"

namespace swingplate::convert {

v1::ModelInfo BuildModelInfo();

}  // namespace swingplate::convert
