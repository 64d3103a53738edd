// CsvHistorySink: writes the per-step history of a run as CSV: the selected
// channels of every k-th sample, one row per sample, in full double precision
// (%.17g, so the text round-trips to the same doubles). The header row names
// each column "name [unit]". Rows are formatted into a buffer allocated once in
// the constructor: nothing is allocated per sample.
//
// Thread safety: a sink belongs to one run; Simulate() calls it from one thread.
#pragma once

#include <cstdio>
#include <string_view>
#include <vector>

#include "solver/simulation.h"
#include "status/status.h"

namespace swingplate::solve {

// "a,b,c" -> channel indices in that order; the empty list means every channel.
Result<std::vector<int>> ParseChannelList(std::string_view list);

class CsvHistorySink : public SampleSink {
 public:
  // `out` stays owned by the caller; `every` >= 1 keeps samples 0, k, 2k, ...
  CsvHistorySink(std::FILE* out, std::vector<int> channels, long every);

  void WriteHeader();
  void OnSample(long index, const SampleValues& sample) override;

  long rows_written() const { return rows_; }

 private:
  std::FILE* out_;
  std::vector<int> channels_;
  long every_;
  long rows_ = 0;
  std::vector<char> row_;  // one formatted row
};

}  // namespace swingplate::solve
