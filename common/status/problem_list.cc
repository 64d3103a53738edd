#include "status/problem_list.h"

#include <utility>

namespace swingplate {

void ProblemList::Add(std::string field, std::string rule) {
  if (problems_.size() < kMaxProblems) {
    problems_.push_back({std::move(field), std::move(rule)});
  } else {
    ++unlisted_;
  }
}

void ProblemList::Add(const Status& status) {
  if (status.ok()) return;
  if (status.code() != StatusCode::kInvalidArgument || status.problems().empty()) {
    if (other_.ok()) other_ = status;
    return;
  }
  for (const FieldProblem& p : status.problems()) Add(p.field, p.rule);
}

Status ProblemList::ToStatus() const {
  if (!other_.ok()) return other_;
  if (problems_.empty()) return Status::Ok();
  std::vector<FieldProblem> listed = problems_;
  if (unlisted_ > 0) {
    // An entry without a field: a caller's prefix makes it the input's own path.
    listed.push_back({"", std::to_string(unlisted_) + " more problems not listed (at most " +
                              std::to_string(kMaxProblems) + " are)"});
  }
  return Status::InvalidArguments(std::move(listed));
}

}  // namespace swingplate
