#include "point_writers.h"

#include <cstdio>
#include <vector>

#include "number_format.h"
#include "scenario_input.h"
#include "summary_columns.h"

namespace swingplate::cli {
namespace {

// The value of `field` among the point's parameters, or "".
std::string ParameterText(const v1::PointResult& point, const std::string& field) {
  for (const auto& p : point.parameters()) {
    if (p.field() == field) return FormatDouble(p.value());
  }
  return {};
}

class CsvPointWriter : public PointWriter {
 public:
  CsvPointWriter(std::ostream& out, std::vector<const SummaryColumn*> columns,
                 std::map<std::string, std::string> units)
      : out_(out), columns_(std::move(columns)), units_(std::move(units)) {}
  void Write(const v1::PointResult& point) override {
    if (!header_written_) {
      for (const auto& p : point.parameters()) fields_.push_back(p.field());
      out_ << "index";
      for (const auto& f : fields_) {
        const auto unit = units_.find(f);
        out_ << "," << CsvField(CsvHeader(f, unit == units_.end() ? "" : unit->second));
      }
      for (const auto* c : columns_) out_ << "," << CsvField(CsvHeader(c->name, c->unit));
      out_ << "\n";
      header_written_ = true;
    }
    out_ << point.index();
    for (const auto& f : fields_) out_ << "," << ParameterText(point, f);
    for (const auto* c : columns_) out_ << "," << CsvField(c->text(point.summary()));
    out_ << "\n";
  }
  void Finish() override { out_.flush(); }

 private:
  std::ostream& out_;
  std::vector<const SummaryColumn*> columns_;
  std::map<std::string, std::string> units_;
  bool header_written_ = false;
  std::vector<std::string> fields_;
};

// The chosen summary columns (all when none are named), or a usage error.
CliResult<std::vector<const SummaryColumn*>> ChooseColumns(const std::vector<std::string>& names) {
  std::vector<const SummaryColumn*> chosen;
  for (const auto& c : SummaryColumns()) {
    if (names.empty()) chosen.push_back(&c);
  }
  for (const auto& name : names) {
    const SummaryColumn* found = nullptr;
    for (const auto& c : SummaryColumns()) {
      if (c.name == name) found = &c;
    }
    if (found == nullptr) {
      std::string known;
      for (const auto& c : SummaryColumns()) known += (known.empty() ? "" : ", ") + c.name;
      return UsageError("--columns: no column " + Quote(name) + " (columns: " + known + ")");
    }
    chosen.push_back(found);
  }
  return chosen;
}

class JsonLinesPointWriter : public PointWriter {
 public:
  explicit JsonLinesPointWriter(std::ostream& out) : out_(out) {}
  void Write(const v1::PointResult& point) override { out_ << ToJson(point, false) << "\n"; }
  void Finish() override { out_.flush(); }

 private:
  std::ostream& out_;
};

class TablePointWriter : public PointWriter {
 public:
  explicit TablePointWriter(std::ostream& out) : out_(out) {}
  void Write(const v1::PointResult& point) override {
    char line[256];
    if (!header_written_) {
      for (const auto& p : point.parameters()) {
        std::snprintf(line, sizeof line, "%-24s ", p.field().c_str());
        out_ << line;
      }
      std::snprintf(line, sizeof line, "%6s %-18s %9s %12s %11s %14s\n", "index", "status",
                    "tau [s]", "phi1(tau)", "dphi1 [%]", "max N2 [N]");
      out_ << line;
      header_written_ = true;
    }
    for (const auto& p : point.parameters()) {
      std::snprintf(line, sizeof line, "%-24.10g ", p.value());
      out_ << line;
    }
    const auto& s = point.summary();
    const auto* n2 = FindMember(s, "N2");
    std::snprintf(line, sizeof line, "%6llu %-18s %9.4f %12.5f %11.4f %14.2f\n",
                  static_cast<unsigned long long>(point.index()), RunStatusName(s.status()).c_str(),
                  s.tau_last_step_s(), s.phi1_tau_deg(), s.delta_phi1_percent(),
                  n2 ? n2->maximum_n() : 0.0);
    out_ << line;
  }
  void Finish() override { out_.flush(); }

 private:
  std::ostream& out_;
  bool header_written_ = false;
};

class OrderedPointWriter : public PointWriter {
 public:
  OrderedPointWriter(std::unique_ptr<PointWriter> writer, uint64_t first_index)
      : writer_(std::move(writer)), next_(first_index) {}
  void Write(const v1::PointResult& point) override {
    if (point.index() < next_) return;  // a duplicate
    pending_.emplace(point.index(), point);
    for (auto it = pending_.begin(); it != pending_.end() && it->first == next_;
         it = pending_.erase(it), ++next_) {
      writer_->Write(it->second);
    }
  }
  void Finish() override {
    for (const auto& [index, point] : pending_) writer_->Write(point);
    pending_.clear();
    writer_->Finish();
  }

 private:
  std::unique_ptr<PointWriter> writer_;
  uint64_t next_;
  std::map<uint64_t, v1::PointResult> pending_;
};

}  // namespace

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string CsvHeader(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " [" + unit + "]";
}

CliResult<std::unique_ptr<PointWriter>> MakePointWriter(const std::string& format,
                                                        std::ostream& out,
                                                        const PointWriterOptions& options) {
  auto columns = ChooseColumns(options.columns);
  if (!columns.ok()) return columns.error();
  if (format == "csv") {
    return std::unique_ptr<PointWriter>(new CsvPointWriter(out, *columns, options.units));
  }
  if (format == "jsonl") return std::unique_ptr<PointWriter>(new JsonLinesPointWriter(out));
  if (format == "table") return std::unique_ptr<PointWriter>(new TablePointWriter(out));
  return UsageError("--format must be csv, jsonl or table, not '" + format + "'");
}

std::unique_ptr<PointWriter> InIndexOrder(std::unique_ptr<PointWriter> writer,
                                          uint64_t first_index) {
  return std::make_unique<OrderedPointWriter>(std::move(writer), first_index);
}

}  // namespace swingplate::cli
