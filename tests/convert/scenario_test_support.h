// Test support for the converter suites: building messages from JSON text and
// comparing resolved solver scenarios field by field.
//
// Thread safety: test-only helpers; no shared state.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "convert/scenario_conversion.h"

namespace swingplate::convert::testing {

// Parses the JSON (failing the test if it does not parse).
inline v1::Scenario Message(std::string_view json) {
  Result<v1::Scenario> m = ScenarioFromJson(json);
  EXPECT_TRUE(m.ok()) << m.status().message();
  return m.ok() ? *m : v1::Scenario();
}

// Resolves the JSON, failing the test if it is rejected.
inline Scenario Resolve(std::string_view json) {
  Result<Scenario> s = ResolveScenario(Message(json));
  EXPECT_TRUE(s.ok()) << json << " -> " << s.status().message();
  return s.ok() ? *s : Scenario();
}

// The field path of the rejection (empty and a test failure if it was accepted).
inline std::string RejectedField(const v1::Scenario& m) {
  Result<Scenario> s = ResolveScenario(m);
  EXPECT_FALSE(s.ok()) << "accepted: " << m.ShortDebugString();
  if (s.ok()) return "";
  EXPECT_EQ(s.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.status().message().rfind(s.status().field() + ": ", 0), 0u) << s.status().message();
  return s.status().field();
}

// Compares every field. `relative` = 0 demands bit equality.
void ExpectSameScenario(const Scenario& a, const Scenario& b, double relative = 0.0);

}  // namespace swingplate::convert::testing
