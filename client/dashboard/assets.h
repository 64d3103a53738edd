// The dashboard's web assets (page, scripts, styles, the uPlot library),
// compiled into the binary by embed_assets.cmake. The gateway serves exactly
// these URL paths and never opens a file a request names.
//
// Thread safety: immutable after static initialization; any thread may read.
#pragma once

#include <string_view>
#include <vector>

namespace swingplate::dashboard {

struct Asset {
  std::string_view path;          // URL path, e.g. "/app.js" ("/" is the page)
  std::string_view content_type;  // e.g. "text/javascript; charset=utf-8"
  std::string_view bytes;
};

const std::vector<Asset>& Assets();

}  // namespace swingplate::dashboard
