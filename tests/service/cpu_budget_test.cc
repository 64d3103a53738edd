// --threads 0 sizes the worker pool to the CPUs the process may use: the
// cgroup CPU limit of a container counts, not only the host's cores.
#include "service/cpu_budget.h"

#include <gtest/gtest.h>
#include <sched.h>

#include <thread>

namespace swingplate::service {
namespace {

TEST(CpuBudget, CgroupV2CpuMax) {
  EXPECT_FALSE(CgroupV2CpuLimit("max 100000\n").has_value());
  EXPECT_DOUBLE_EQ(*CgroupV2CpuLimit("150000 100000\n"), 1.5);
  EXPECT_DOUBLE_EQ(*CgroupV2CpuLimit("50000 100000"), 0.5);
  EXPECT_DOUBLE_EQ(*CgroupV2CpuLimit("400000 100000"), 4.0);
  EXPECT_FALSE(CgroupV2CpuLimit("").has_value());  // no file
  EXPECT_FALSE(CgroupV2CpuLimit("garbage").has_value());
  EXPECT_FALSE(CgroupV2CpuLimit("100000 0").has_value());  // no period: no limit, not a crash
}

TEST(CpuBudget, CgroupV1CfsQuota) {
  EXPECT_FALSE(CgroupV1CpuLimit("-1\n", "100000\n").has_value());
  EXPECT_DOUBLE_EQ(*CgroupV1CpuLimit("200000\n", "100000\n"), 2.0);
  EXPECT_FALSE(CgroupV1CpuLimit("", "").has_value());
}

TEST(CpuBudget, AvailableCpusIsWithinAffinityAndHardware) {
  const unsigned cpus = AvailableCpus();
  EXPECT_GE(cpus, 1u);
  EXPECT_LE(cpus, std::max(1u, std::thread::hardware_concurrency()));
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof(set), &set), 0);
  EXPECT_LE(cpus, static_cast<unsigned>(CPU_COUNT(&set)));
}

}  // namespace
}  // namespace swingplate::service
