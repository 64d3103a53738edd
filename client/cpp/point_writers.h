// Point writers: sweep and job results, one row per point, as
//   csv    index, the axis values (canonical field paths), then SummaryColumns();
//   jsonl  one PointResult per line in the proto JSON mapping (every field);
//   table  aligned columns for a terminal (a few summary values).
// Points from concurrent calls arrive in any order; InIndexOrder() wraps a
// writer so rows come out by index as soon as their predecessors are there.
//
// Thread safety: not thread-safe; one writer per output, one caller at a time.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "cli_result.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::cli {

class PointWriter {
 public:
  virtual ~PointWriter() = default;
  virtual void Write(const v1::PointResult& point) = 0;
  virtual void Finish() {}
};

// `format`: csv, jsonl or table.
CliResult<std::unique_ptr<PointWriter>> MakePointWriter(const std::string& format,
                                                        std::ostream& out);

// Rows by index starting at `first_index`; Finish() writes any rows left (gaps skipped).
std::unique_ptr<PointWriter> InIndexOrder(std::unique_ptr<PointWriter> writer,
                                          uint64_t first_index = 0);

// CSV field quoting (RFC 4180).
std::string CsvField(const std::string& text);

}  // namespace swingplate::cli
