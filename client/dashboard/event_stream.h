// ServeEventStream: answers one HTTP request with a server-streaming gRPC
// call relayed as Server-Sent Events (a chunked text/event-stream response).
//
// - The call is started and its first message awaited before the response
//   begins: a call the server rejects at once (INVALID_ARGUMENT with its
//   field violations, RESOURCE_EXHAUSTED, UNAUTHENTICATED, ...) is answered
//   with the matching HTTP status and the JSON error body (json_api.h).
// - Then every message becomes SSE text (`script.on_message`) written as one
//   chunk, and the call's end becomes the last events (`script.on_end`).
// - A closed browser connection is noticed within one `tick` while nothing
//   is due, or at the next write, and cancels the call (TryCancel): the
//   server stops the run within one solver step.
// - Back-pressure, not buffering: see stream_pump.h.
//
// Thread safety: called on an HTTP worker thread; the content provider runs
// on the same thread; the pump's reader thread is owned by the response.
#pragma once

#include <httplib.h>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "json_api.h"
#include "sse.h"
#include "stream_pump.h"

namespace swingplate::dashboard {

struct StreamSettings {
  std::chrono::milliseconds tick{20};          // how often an idle stream checks its browser
  std::chrono::milliseconds keepalive{15000};  // comment line after this much silence
  size_t queue_capacity = 4;                   // messages per stream (stream_pump.h)
};

template <typename Response>
struct StreamScript {
  std::function<std::string(Response&)> on_message;        // SSE text for one message
  std::function<std::string(const grpc::Status&)> on_end;  // the closing events
};

// Holds whatever must live exactly as long as the stream (a concurrency slot).
using StreamTicket = std::shared_ptr<void>;

template <typename Response>
void ServeEventStream(httplib::Response& res, std::unique_ptr<grpc::ClientContext> context,
                      typename StreamPump<Response>::Starter start, StreamScript<Response> script,
                      StreamTicket ticket, const StreamSettings& settings) {
  struct State {
    std::unique_ptr<StreamPump<Response>> pump;
    std::optional<Response> first;
    StreamScript<Response> script;
    StreamTicket ticket;
    std::chrono::steady_clock::time_point last_write = std::chrono::steady_clock::now();
  };
  auto state = std::make_shared<State>();
  state->pump = std::make_unique<StreamPump<Response>>(std::move(context), std::move(start),
                                                       settings.queue_capacity);
  state->first.emplace();
  if (state->pump->Pop(&*state->first, std::chrono::hours(24)) !=
      StreamPump<Response>::Next::kMessage) {
    const grpc::Status& status = state->pump->status();
    res.status = HttpStatusFor(status.error_code());
    res.set_content(ErrorJson(status), "application/json");
    return;
  }
  state->script = std::move(script);
  state->ticket = std::move(ticket);
  res.set_header("Cache-Control", "no-store");
  res.set_header("X-Accel-Buffering", "no");
  res.set_chunked_content_provider(
      "text/event-stream",
      [state, settings](size_t, httplib::DataSink& sink) {
        auto write = [&](const std::string& text) {
          state->last_write = std::chrono::steady_clock::now();
          if (text.empty() || sink.write(text.data(), text.size())) return true;
          state->pump->Cancel();  // the browser is gone
          return false;
        };
        if (state->first) {
          std::string text = state->script.on_message(*state->first);
          state->first.reset();
          return write(text);
        }
        Response message;
        switch (state->pump->Pop(&message, settings.tick)) {
          case StreamPump<Response>::Next::kMessage:
            return write(state->script.on_message(message));
          case StreamPump<Response>::Next::kTimeout:
            if (!sink.is_writable()) {
              state->pump->Cancel();
              return false;
            }
            if (std::chrono::steady_clock::now() - state->last_write > settings.keepalive) {
              return write(SseComment("keepalive"));
            }
            return true;
          case StreamPump<Response>::Next::kEnd:
            if (!write(state->script.on_end(state->pump->status()))) return false;
            sink.done();
            return true;
        }
        return false;
      },
      [state](bool) { state->pump->Cancel(); });
}

// The closing events every stream uses: "end" after OK, else "error" with the
// JSON error body.
inline std::string EndEvents(const grpc::Status& status) {
  if (status.ok()) return SseEvent("end", R"({"code":"OK"})");
  return SseEvent("error", ErrorJson(status));
}

}  // namespace swingplate::dashboard
