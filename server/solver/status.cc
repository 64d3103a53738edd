#include "solver/status.h"

namespace swingplate {

std::string Status::ToString() const {
  if (ok()) return "OK";
  return message_;
}

}  // namespace swingplate
