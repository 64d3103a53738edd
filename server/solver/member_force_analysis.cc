#include "solver/member_force_analysis.h"

#include <algorithm>
#include <vector>

namespace swingplate {
namespace {

struct Extremum {
  double t, v;
};

// Linear interpolation through (t, v) points, constant beyond the ends.
double Envelope(const std::vector<Extremum>& pts, double t) {
  if (t <= pts.front().t) return pts.front().v;
  if (t >= pts.back().t) return pts.back().v;
  const auto hi = std::lower_bound(pts.begin(), pts.end(), t,
                                   [](const Extremum& e, double x) { return e.t < x; });
  const auto lo = hi - 1;
  const double w = (t - lo->t) / (hi->t - lo->t);
  return lo->v + w * (hi->v - lo->v);
}

}  // namespace

MemberForceAnalysis AnalyzeMemberForce(std::span<const double> time, std::span<const double> phi1,
                                       std::span<const double> values, size_t end, StopPoll* stop) {
  StopPoll never;
  StopPoll& poll = stop != nullptr ? *stop : never;
  MemberForceAnalysis a;
  const size_t n = std::min(end, values.size());
  if (n == 0) return a;
  a.end_value = values[n - 1];

  // Smooth tail: monotone fall back to the maximum, monotone rise back to its start.
  size_t i = n - 1;
  while (i > 0 && values[i - 1] >= values[i] && !poll.Tick()) --i;
  const size_t smooth_max = i;
  while (i > 0 && values[i - 1] <= values[i] && !poll.Tick()) --i;
  const size_t rise_start = i;

  if (poll.stopped()) return a;
  std::vector<Extremum> maxima, minima;
  for (size_t k = 1; k + 1 < n && !poll.Tick(); ++k) {
    const double d1 = values[k] - values[k - 1], d2 = values[k + 1] - values[k];
    if (d1 > 0 && d2 <= 0) maxima.push_back({time[k], values[k]});
    if (d1 < 0 && d2 >= 0) minima.push_back({time[k], values[k]});
  }
  if (poll.stopped()) return a;
  a.local_extrema = static_cast<int>(maxima.size() + minima.size());
  a.has_smooth_rise = 4 * (n - rise_start) >= n && rise_start > 0;

  if (a.has_smooth_rise || maxima.empty() || minima.empty()) {
    a.oscillation_end_time = time[rise_start];
    a.oscillation_end_phi1 = phi1[rise_start];
    a.oscillation_end_value = values[rise_start];
    a.maximum = values[smooth_max];
    a.maximum_phi1 = phi1[smooth_max];
    a.max_mean = a.maximum;
    a.end_mean = a.end_value;
    return a;
  }
  // Oscillating throughout: the interval extends to the end.
  a.oscillation_end_time = time[n - 1];
  a.oscillation_end_phi1 = phi1[n - 1];
  a.oscillation_end_value = values[n - 1];
  const size_t imax = static_cast<size_t>(
      std::max_element(values.begin(), values.begin() + static_cast<long>(n)) - values.begin());
  a.maximum = values[imax];
  a.maximum_phi1 = phi1[imax];
  // Mid-line and half-width of the envelopes, evaluated at every extremum.
  // Both lists are in time order: merged in linear time (the sorted times,
  // as a sort would give them, without an unpolled O(m log m) stretch).
  std::vector<Extremum> extrema(maxima.size() + minima.size());
  std::merge(maxima.begin(), maxima.end(), minima.begin(), minima.end(), extrema.begin(),
             [](const Extremum& x, const Extremum& y) { return x.t < y.t; });
  a.max_mean = -1e300;
  for (const Extremum& e : extrema) {
    if (poll.Tick()) return a;
    const double t = e.t;
    const double up = Envelope(maxima, t), low = Envelope(minima, t);
    if (0.5 * (up + low) > a.max_mean) {
      a.max_mean = 0.5 * (up + low);
      a.amplitude_at_max_mean = 0.5 * (up - low);
    }
  }
  const double t_end = extrema.back().t;
  a.end_mean = 0.5 * (Envelope(maxima, t_end) + Envelope(minima, t_end));
  a.end_amplitude = 0.5 * (Envelope(maxima, t_end) - Envelope(minima, t_end));
  return a;
}

}  // namespace swingplate
