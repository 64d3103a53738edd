#include "service/call_guard.h"

#include <exception>
#include <new>
#include <string>

namespace swingplate::service {

grpc::Status StatusFromCurrentException(std::string_view where) noexcept {
  bool out_of_memory = false;
  try {
    std::string what = "unknown exception";
    try {
      throw;
    } catch (const std::bad_alloc&) {
      out_of_memory = true;
      what = "std::bad_alloc";
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    Log(LogLevel::kError, "exception", {{"where", std::string(where)}, {"what", what}});
    if (out_of_memory) {
      return grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED,
                          std::string(where) + ": the server ran out of memory for this request (" +
                              what + "); send a smaller request");
    }
    return grpc::Status(grpc::StatusCode::INTERNAL,
                        std::string(where) + ": internal error (" + what + ")");
  } catch (...) {
    // Building the message failed too: a short message fits std::string's
    // inline buffer, no allocation needed.
    return grpc::Status(
        out_of_memory ? grpc::StatusCode::RESOURCE_EXHAUSTED : grpc::StatusCode::INTERNAL,
        out_of_memory ? "out of memory" : "internal error");
  }
}

}  // namespace swingplate::service
