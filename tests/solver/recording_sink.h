// RecordingSink: keeps every sample and event of a run (tests only).
#pragma once

#include <vector>

#include "solver/simulation.h"

namespace swingplate::testing {

class RecordingSink : public SampleSink {
 public:
  void OnSample(long /*index*/, const SampleValues& s) override { samples.push_back(s); }
  void OnEvent(const Event& e) override { events.push_back(e); }
  std::vector<SampleValues> samples;
  std::vector<Event> events;
};

}  // namespace swingplate::testing
