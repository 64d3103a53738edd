// ProblemList: collects every problem of one input (a scenario, a request) so
// that validation reports all of them, one (field, rule) each, instead of
// stopping at the first.
//
// At most kMaxProblems are listed; the rest are counted and named by a final
// entry, so a hostile input with thousands of bad fields costs a bounded
// message. A non-InvalidArgument error (an Internal programming error, say)
// wins over any list: ToStatus() returns the first such error unchanged.
//
// Thread safety: a plain value; one object from one thread at a time.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "status/status.h"

namespace swingplate {

class ProblemList {
 public:
  // Problems listed one by one; further ones are only counted.
  static constexpr size_t kMaxProblems = 20;

  void Add(std::string field, std::string rule);
  // OK: ignored. InvalidArgument(s): each of its problems. Another error:
  // kept (the first one) and returned by ToStatus().
  void Add(const Status& status);

  bool empty() const { return problems_.empty() && other_.ok(); }
  // Problems added, listed or not.
  size_t count() const { return problems_.size() + unlisted_; }

  // OK when empty; else InvalidArguments(the listed problems, plus a last
  // entry with an empty field, "N more problems not listed", when some were
  // only counted).
  Status ToStatus() const;

 private:
  std::vector<FieldProblem> problems_;
  size_t unlisted_ = 0;
  Status other_;
};

}  // namespace swingplate
