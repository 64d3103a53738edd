#include "sweep_plan.h"

#include <algorithm>
#include <limits>

namespace swingplate::cli {
namespace {

CliResult<uint64_t> AxisSize(const v1::Axis& axis) {
  switch (axis.values_case()) {
    case v1::Axis::kList:
      return static_cast<uint64_t>(axis.list().values_size());
    case v1::Axis::kLinear:
      return static_cast<uint64_t>(axis.linear().count());
    case v1::Axis::kLog:
      return static_cast<uint64_t>(axis.log().count());
    default:
      return UsageError("sweep axis '" + axis.field() + "' has no values (list, linear or log)");
  }
}

bool IsZip(const v1::SweepSpec& spec) { return spec.combination() == v1::COMBINATION_ZIP; }

}  // namespace

CliResult<uint64_t> CountPoints(const v1::SweepSpec& spec) {
  if (spec.scenarios_size() > 0) return static_cast<uint64_t>(spec.scenarios_size());
  if (spec.axes_size() == 0) return UsageError("the sweep has neither axes nor scenarios");
  uint64_t total = IsZip(spec) ? 0 : 1;
  for (const auto& axis : spec.axes()) {
    auto size = AxisSize(axis);
    if (!size.ok()) return size.error();
    if (*size == 0) return UsageError("sweep axis '" + axis.field() + "' has no values");
    if (IsZip(spec)) {
      if (total != 0 && *size != total) {
        return UsageError("zipped axes must be equally long ('" + axis.field() + "' has " +
                          std::to_string(*size) + " values, the first axis " +
                          std::to_string(total) + ")");
      }
      total = *size;
    } else {
      if (total > std::numeric_limits<uint64_t>::max() / *size) {
        return UsageError("the sweep has more than 2^64 - 1 points");
      }
      total *= *size;
    }
  }
  return total;
}

std::vector<SweepChunk> SplitSweep(uint64_t total, uint64_t max_points) {
  max_points = std::max<uint64_t>(max_points, 1);
  std::vector<SweepChunk> chunks;
  for (uint64_t begin = 0; begin < total; begin += std::min(max_points, total - begin)) {
    chunks.push_back({begin, std::min(max_points, total - begin)});
  }
  return chunks;
}

}  // namespace swingplate::cli
