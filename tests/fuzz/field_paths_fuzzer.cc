// libFuzzer target: field paths (convert/field_paths.h), as sweep axes and
// sensitivities use them. The input is text, one item a line:
//   scenario path or alias / a number (strtod) / a summary path /
//   optional base Scenario as JSON (the rest of the input).
// Properties: a canonical path is its own canonical path; a number that
// SetScenarioNumber accepts reads back unchanged (double fields; integer
// fields take integral values only); errors are InvalidArgument.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "convert/field_paths.h"
#include "convert/scenario_conversion.h"
#include "fuzz_support.h"
#include "solver/summary.h"

namespace swingplate::fuzz {
namespace {

// The next line of `rest` (without its '\n'); `rest` keeps what follows.
std::string_view NextLine(std::string_view* rest) {
  const size_t end = rest->find('\n');
  const std::string_view line = rest->substr(0, end);
  *rest = end == std::string_view::npos ? std::string_view() : rest->substr(end + 1);
  return line;
}

bool SameNumber(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void CheckError(const Status& s) {
  FUZZ_CHECK(s.code() == StatusCode::kInvalidArgument);
  FUZZ_CHECK(!s.message().empty());
}

void CheckScenarioPath(v1::Scenario base, std::string_view path, double value) {
  Result<std::string> canonical = convert::CanonicalScenarioPath(path, "field");
  if (!canonical.ok()) {
    CheckError(canonical.status());
    CheckError(convert::SetScenarioNumber(&base, path, value, "field"));
    return;
  }
  Result<std::string> again = convert::CanonicalScenarioPath(*canonical, "field");
  FUZZ_CHECK(again.ok() && *again == *canonical);
  // The unset (or preset) value: resolves the base, which may be invalid.
  if (Result<double> before = convert::GetScenarioNumber(base, *canonical); !before.ok()) {
    FUZZ_CHECK(!before.status().message().empty());
  }
  const Status set = convert::SetScenarioNumber(&base, *canonical, value, "field");
  if (!set.ok()) {
    CheckError(set);
    return;
  }
  Result<double> read = convert::GetScenarioNumber(base, *canonical);
  FUZZ_CHECK(read.ok());
  FUZZ_CHECK(SameNumber(*read, value));
}

void CheckSummaryPath(std::string_view path) {
  static const v1::Summary summary = convert::ToMessage(Summary{});
  Result<double> value = convert::GetSummaryNumber(summary, path, "output");
  if (!value.ok()) CheckError(value.status());
}

}  // namespace
}  // namespace swingplate::fuzz

SWINGPLATE_FUZZ_QUIET_PROTOBUF()

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace swingplate;
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  const std::string_view path = fuzz::NextLine(&rest);
  const std::string number(fuzz::NextLine(&rest));
  const std::string_view summary_path = fuzz::NextLine(&rest);
  v1::Scenario base;
  if (!rest.empty()) {
    Result<v1::Scenario> parsed = convert::ScenarioFromJson(rest);
    if (!parsed.ok()) return 0;
    base = *parsed;
  }
  fuzz::CheckScenarioPath(base, path, std::strtod(number.c_str(), nullptr));
  fuzz::CheckSummaryPath(summary_path);
  return 0;
}
