// Point writers: sweep and job results, one row per point, as
//   csv    index, the axis values (canonical field paths), then SummaryColumns()
//          (or the --columns chosen among them). Headers follow the CSV
//          convention of every CSV the CLI writes (history too): a column's
//          name, then " [unit]" where it has a unit (axes: ModelInfo's
//          parameter units; summary values: the proto's units);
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
#include <vector>

#include "cli_result.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::cli {

class PointWriter {
 public:
  virtual ~PointWriter() = default;
  virtual void Write(const v1::PointResult& point) = 0;
  virtual void Finish() {}
};

struct PointWriterOptions {
  std::vector<std::string> columns;          // summary columns of the csv; empty = all
  std::map<std::string, std::string> units;  // axis field path -> unit, for the csv header
};

// `format`: csv, jsonl or table. An unknown column is a usage error listing the known ones.
CliResult<std::unique_ptr<PointWriter>> MakePointWriter(const std::string& format,
                                                        std::ostream& out,
                                                        const PointWriterOptions& options = {});

// "name" or "name [unit]": the CSV header convention.
std::string CsvHeader(const std::string& name, const std::string& unit);

// Rows by index starting at `first_index`; Finish() writes any rows left (gaps skipped).
std::unique_ptr<PointWriter> InIndexOrder(std::unique_ptr<PointWriter> writer,
                                          uint64_t first_index = 0);

// CSV field quoting (RFC 4180).
std::string CsvField(const std::string& text);

}  // namespace swingplate::cli
