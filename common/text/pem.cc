#include "text/pem.h"

namespace swingplate {

bool HasPemBlock(std::string_view text, std::string_view label) {
  constexpr std::string_view kBegin = "-----BEGIN ", kDashes = "-----";
  for (size_t at = text.find(kBegin); at != std::string_view::npos;
       at = text.find(kBegin, at + 1)) {
    const size_t start = at + kBegin.size();
    const size_t end = text.find(kDashes, start);
    if (end == std::string_view::npos) return false;
    const std::string_view found = text.substr(start, end - start);
    if (found.size() >= label.size() && found.substr(found.size() - label.size()) == label) {
      return true;
    }
  }
  return false;
}

}  // namespace swingplate
