#include "simulate_events.h"

#include <charconv>
#include <cmath>
#include <cstring>

#include "json_api.h"
#include "sse.h"

namespace swingplate::dashboard {

void AppendJsonNumber(std::string* out, double value) {
  if (!std::isfinite(value)) {
    *out += "null";
    return;
  }
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  out->append(buf, ec == std::errc() ? end : buf);
}

std::string SimulateEvents::OnMessage(const swingplate::v1::SimulateResponse& message) {
  using R = swingplate::v1::SimulateResponse;
  switch (message.payload_case()) {
    case R::kHeader: {
      channels_ = static_cast<size_t>(message.header().channels_size());
      decimator_.emplace(max_points_, channels_);
      return SseEvent("header", R"({"header":)" + ToJson(message.header()) + R"(,"max_points":)" +
                                    std::to_string(max_points_) + R"(,"stride":1})");
    }
    case R::kBatch:
      return OnBatch(message.batch());
    case R::kEvent:
      return SseEvent("event", ToJson(message.event()));
    case R::kSummary: {
      std::string text;
      if (decimator_) {
        const Selection tail = decimator_->Tail();
        if (!tail.indices.empty()) text = SamplesEvent(tail);
      }
      return text + SseEvent("summary", ToJson(message.summary()));
    }
    default:
      return {};
  }
}

std::string SimulateEvents::OnBatch(const swingplate::v1::SampleBatch& batch) {
  const std::string& data = batch.data();
  if (!decimator_ || data.size() != size_t{8} * batch.count() * channels_) {
    return SseEvent("error", FieldErrorJson("batch", "a sample batch does not match its header"));
  }
  // Little-endian doubles on the wire; this gateway runs on little-endian
  // x86-64, so the bytes are the doubles (copied to align them).
  std::vector<double> values(static_cast<size_t>(batch.count()) * channels_);
  std::memcpy(values.data(), data.data(), data.size());
  std::vector<const double*> columns(channels_);
  for (size_t c = 0; c < channels_; ++c) columns[c] = values.data() + c * batch.count();
  const Selection selection = decimator_->Take(batch.first_sample(), batch.count(), columns);
  if (selection.indices.empty() && !selection.stride_changed) return {};
  return SamplesEvent(selection);
}

std::string SimulateEvents::SamplesEvent(const Selection& selection) const {
  std::string json;
  json.reserve(32 + selection.indices.size() * (8 + 20 * selection.columns.size()));
  json += R"({"i":[)";
  for (size_t n = 0; n < selection.indices.size(); ++n) {
    if (n) json += ',';
    json += std::to_string(selection.indices[n]);
  }
  json += R"(],"stride":)" + std::to_string(selection.stride);
  json += selection.stride_changed ? R"(,"stride_changed":true)" : R"(,"stride_changed":false)";
  json += R"(,"columns":[)";
  for (size_t c = 0; c < selection.columns.size(); ++c) {
    json += c ? ",[" : "[";
    for (size_t n = 0; n < selection.columns[c].size(); ++n) {
      if (n) json += ',';
      AppendJsonNumber(&json, selection.columns[c][n]);
    }
    json += ']';
  }
  json += "]}";
  return SseEvent("samples", json);
}

}  // namespace swingplate::dashboard
