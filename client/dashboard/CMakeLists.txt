# swingplate-dashboard: the browser dashboard's gateway, a client of the
# public gRPC API (the proto stubs and client/cpp's connection library only).
# The page and the uPlot chart library (npm, pinned in package-lock.json,
# installed into node_modules/ by scripts/setup.sh) are compiled into the
# binary (embed_assets.cmake): nothing is read from disk at run time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib)
set(UPLOT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/uplot/dist)
if(NOT HTTPLIB_FOUND OR NOT EXISTS ${UPLOT_DIR}/uPlot.iife.min.js)
  message(WARNING "client/dashboard: needs libcpp-httplib-dev and client/dashboard/node_modules "
                  "(run scripts/setup.sh); swingplate-dashboard is not built")
  return()
endif()

set(WEB ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(ASSET_ENTRIES
  "/|html|${WEB}/index.html"
  "/app.css|css|${WEB}/app.css"
  "/app.js|js|${WEB}/app.js"
  "/api.js|js|${WEB}/api.js"
  "/form.js|js|${WEB}/form.js"
  "/charts.js|js|${WEB}/charts.js"
  "/mechanism.js|js|${WEB}/mechanism.js"
  "/run.js|js|${WEB}/run.js"
  "/sweep.js|js|${WEB}/sweep.js"
  "/jobs.js|js|${WEB}/jobs.js"
  "/vendor/uPlot.iife.min.js|js|${UPLOT_DIR}/uPlot.iife.min.js"
  "/vendor/uPlot.min.css|css|${UPLOT_DIR}/uPlot.min.css"
  "/vendor/uPlot.LICENSE|text|${UPLOT_DIR}/../LICENSE"
)
set(ASSET_FILES)
foreach(entry ${ASSET_ENTRIES})
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 2 file)
  list(APPEND ASSET_FILES ${file})
endforeach()
set(ASSETS_CC ${CMAKE_CURRENT_BINARY_DIR}/dashboard_assets.cc)
string(REPLACE ";" "," ASSET_ARG "${ASSET_ENTRIES}")
add_custom_command(
  OUTPUT ${ASSETS_CC}
  COMMAND ${CMAKE_COMMAND} "-DASSETS=${ASSET_ARG}" -DOUTPUT=${ASSETS_CC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${ASSET_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "embedding the dashboard's web assets"
  VERBATIM)

add_library(swingplate_dashboard STATIC
  ${ASSETS_CC}
  call_auth.cc
  decimator.cc
  gateway.cc
  job_results_csv.cc
  jobs_routes.cc
  json_api.cc
  request_params.cc
  simulate_events.cc
  sse.cc
)
target_include_directories(swingplate_dashboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swingplate_dashboard PUBLIC swingplate_connection swingplate_grpc_stubs swingplate_text
                      gRPC::grpc++ PkgConfig::HTTPLIB Threads::Threads)
target_compile_options(swingplate_dashboard PRIVATE ${SWINGPLATE_WARNINGS})

add_executable(swingplate-dashboard main.cc)
target_link_libraries(swingplate-dashboard PRIVATE swingplate_dashboard CLI11::CLI11)
target_compile_options(swingplate-dashboard PRIVATE ${SWINGPLATE_WARNINGS})
