// Query parameters of the gateway's HTTP API, checked: a bad one is answered
// with 400 naming it (the text echoed through Excerpt).
//
// Thread safety: pure functions.
#pragma once

#include <httplib.h>

#include <cstdint>
#include <string>

namespace swingplate::dashboard {

// `name` as a decimal count in [0, max]; absent leaves *value unchanged.
// Returns false after answering 400.
bool ParseCount(const httplib::Request& request, const char* name, uint64_t max, uint64_t* value,
                httplib::Response& response);

}  // namespace swingplate::dashboard
