#include "service/token_file.h"

#include <fstream>
#include <set>
#include <sstream>

namespace swingplate::service {
namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

bool Printable(std::string_view text) {
  for (char c : text) {
    if (c <= 0x20 || c >= 0x7f) return false;
  }
  return true;
}

std::vector<std::string_view> Fields(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsBlank(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !IsBlank(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

}  // namespace

Result<std::vector<TokenEntry>> ParseTokenFile(std::string_view text, const std::string& path) {
  std::vector<TokenEntry> entries;
  std::set<std::string_view> seen;
  size_t line_number = 0;
  while (!text.empty()) {
    const size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    ++line_number;
    const std::vector<std::string_view> fields = Fields(line);
    if (fields.empty() || fields[0].front() == '#') continue;
    auto problem = [&](const std::string& rule) {
      return Status::InvalidArgument("token file " + path + " line " + std::to_string(line_number),
                                     rule);
    };
    if (fields.size() < 2 || fields.size() > 3 || (fields.size() == 3 && fields[2] != "admin")) {
      return problem("expected 'TOKEN PRINCIPAL' or 'TOKEN PRINCIPAL admin'");
    }
    if (fields[0].size() < kMinTokenBytes || fields[0].size() > kMaxTokenBytes ||
        !Printable(fields[0])) {
      return problem("the token must be " + std::to_string(kMinTokenBytes) + " to " +
                     std::to_string(kMaxTokenBytes) + " printable ASCII characters");
    }
    if (fields[1].size() > kMaxPrincipalBytes || !Printable(fields[1])) {
      return problem("the principal must be 1 to " + std::to_string(kMaxPrincipalBytes) +
                     " printable ASCII characters");
    }
    if (!seen.insert(fields[0]).second) return problem("the token is listed twice");
    entries.push_back({std::string(fields[0]), std::string(fields[1]), fields.size() == 3});
  }
  if (entries.empty()) return Status::InvalidArgument("token file " + path, "lists no token");
  return entries;
}

Result<std::vector<TokenEntry>> ReadTokenFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::InvalidArgument("token file " + path, "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseTokenFile(text.str(), path);
}

}  // namespace swingplate::service
