#include "sweep_plan.h"

#include <algorithm>
#include <cmath>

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

v1::Axis ListAxis(const v1::Axis& axis, const std::vector<double>& values, uint64_t begin,
                  uint64_t end) {
  v1::Axis out;
  out.set_field(axis.field());
  for (uint64_t i = begin; i < end; ++i) out.mutable_list()->add_values(values[i]);
  return out;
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
      total *= *size;
    }
  }
  return total;
}

std::vector<double> AxisValues(const v1::Axis& axis) {
  std::vector<double> values;
  if (axis.has_list()) return {axis.list().values().begin(), axis.list().values().end()};
  const bool log = axis.has_log();
  const v1::Spacing& s = log ? axis.log() : axis.linear();
  for (uint32_t i = 0; i < s.count(); ++i) {
    const double fraction = s.count() == 1 ? 0.0 : static_cast<double>(i) / (s.count() - 1);
    // std::fma: the server's start + f * (stop - start), built with FMA
    // contraction (-march=x86-64-v3), rounds once; so does this, on any build.
    values.push_back(log ? s.start() * std::pow(s.stop() / s.start(), fraction)
                         : std::fma(fraction, s.stop() - s.start(), s.start()));
  }
  if (values.size() > 1) values.back() = s.stop();  // inclusive, exactly
  return values;
}

CliResult<std::vector<SweepChunk>> SplitSweep(const v1::SweepSpec& spec, uint64_t max_points) {
  auto total_or = CountPoints(spec);
  if (!total_or.ok()) return total_or.error();
  const uint64_t total = *total_or;
  max_points = std::max<uint64_t>(max_points, 1);
  std::vector<SweepChunk> chunks;
  if (total <= max_points) {
    chunks.push_back({spec, 0, total});
    return chunks;
  }
  v1::SweepSpec frame = spec;  // everything but the axes / scenarios
  frame.clear_axes();
  frame.clear_scenarios();

  if (spec.scenarios_size() > 0) {
    for (uint64_t begin = 0; begin < total; begin += max_points) {
      const uint64_t end = std::min(total, begin + max_points);
      SweepChunk chunk{frame, begin, end - begin};
      for (uint64_t i = begin; i < end; ++i)
        *chunk.spec.add_scenarios() = spec.scenarios(static_cast<int>(i));
      chunks.push_back(std::move(chunk));
    }
    return chunks;
  }

  std::vector<std::vector<double>> values;
  for (const auto& axis : spec.axes()) values.push_back(AxisValues(axis));
  const int axes = spec.axes_size();

  if (IsZip(spec)) {
    for (uint64_t begin = 0; begin < total; begin += max_points) {
      const uint64_t end = std::min(total, begin + max_points);
      SweepChunk chunk{frame, begin, end - begin};
      for (int a = 0; a < axes; ++a)
        *chunk.spec.add_axes() = ListAxis(spec.axes(a), values[a], begin, end);
      chunks.push_back(std::move(chunk));
    }
    return chunks;
  }

  // Cartesian: the split axis d is the first whose inner block (the product of
  // the later axes' sizes) fits into a chunk.
  std::vector<uint64_t> inner(axes, 1);
  for (int a = axes - 2; a >= 0; --a) inner[a] = inner[a + 1] * values[a + 1].size();
  int d = 0;
  while (inner[d] > max_points) ++d;
  const uint64_t split_size = values[d].size();
  const uint64_t per_chunk = std::max<uint64_t>(1, max_points / inner[d]);
  uint64_t outer = 1;
  for (int a = 0; a < d; ++a) outer *= values[a].size();
  for (uint64_t o = 0; o < outer; ++o) {
    // The leading axes' indices of outer block o (last of them fastest).
    std::vector<uint64_t> lead(d);
    uint64_t rest = o;
    for (int a = d - 1; a >= 0; --a) {
      lead[a] = rest % values[a].size();
      rest /= values[a].size();
    }
    for (uint64_t begin = 0; begin < split_size; begin += per_chunk) {
      const uint64_t end = std::min(split_size, begin + per_chunk);
      SweepChunk chunk{frame, (o * split_size + begin) * inner[d], (end - begin) * inner[d]};
      for (int a = 0; a < axes; ++a) {
        if (a < d) {
          *chunk.spec.add_axes() = ListAxis(spec.axes(a), values[a], lead[a], lead[a] + 1);
        } else if (a == d) {
          *chunk.spec.add_axes() = ListAxis(spec.axes(a), values[a], begin, end);
        } else {
          *chunk.spec.add_axes() = spec.axes(a);
        }
      }
      chunks.push_back(std::move(chunk));
    }
  }
  return chunks;
}

}  // namespace swingplate::cli
