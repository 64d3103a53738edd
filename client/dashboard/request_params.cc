#include "request_params.h"

#include <charconv>

#include "json_api.h"
#include "text/excerpt.h"

namespace swingplate::dashboard {

bool ParseCount(const httplib::Request& request, const char* name, uint64_t max, uint64_t* value,
                httplib::Response& response) {
  if (!request.has_param(name)) return true;
  const std::string text = request.get_param_value(name);
  uint64_t parsed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || parsed > max) {
    response.status = 400;
    response.set_content(FieldErrorJson(name, "must be a whole number from 0 to " +
                                                  std::to_string(max) + ", not " + Excerpt(text)),
                         "application/json");
    return false;
  }
  *value = parsed;
  return true;
}

}  // namespace swingplate::dashboard
