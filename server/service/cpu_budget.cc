#include "service/cpu_budget.h"

#include <sched.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace swingplate::service {
namespace {

std::optional<double> ParseNumber(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\n' || text.back() == '\t'))
    text.remove_suffix(1);
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return static_cast<double>(value);
}

std::optional<double> Ratio(std::optional<double> quota, std::optional<double> period) {
  if (!quota || !period || *quota <= 0 || *period <= 0) return std::nullopt;
  return *quota / *period;
}

std::string ReadFile(const char* path) {
  std::ifstream in(path);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::optional<double> CgroupV2CpuLimit(std::string_view cpu_max) {
  const size_t space = cpu_max.find(' ');
  if (space == std::string_view::npos) return std::nullopt;
  const std::string_view quota = cpu_max.substr(0, space);
  if (quota == "max") return std::nullopt;
  return Ratio(ParseNumber(quota), ParseNumber(cpu_max.substr(space + 1)));
}

std::optional<double> CgroupV1CpuLimit(std::string_view quota_us, std::string_view period_us) {
  return Ratio(ParseNumber(quota_us), ParseNumber(period_us));
}

unsigned AvailableCpus() {
  unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    const int allowed = CPU_COUNT(&set);
    if (allowed > 0) cpus = std::min(cpus, static_cast<unsigned>(allowed));
  }
  std::optional<double> limit = CgroupV2CpuLimit(ReadFile("/sys/fs/cgroup/cpu.max"));
  if (!limit) {
    limit = CgroupV1CpuLimit(ReadFile("/sys/fs/cgroup/cpu/cpu.cfs_quota_us"),
                             ReadFile("/sys/fs/cgroup/cpu/cpu.cfs_period_us"));
  }
  if (limit) cpus = std::min(cpus, static_cast<unsigned>(std::max(1.0, std::ceil(*limit - 1e-9))));
  return std::max(1u, cpus);
}

}  // namespace swingplate::service
