// CpuBudget: how many solver threads the process should run when the user
// asks for "as many as there are cores" (--threads 0).
//
// Why not std::thread::hardware_concurrency() alone: in a container it
// reports the host's cores, while the CPU limit (cgroup cpu.max, or the v1
// cfs quota) may allow far fewer; a pool sized to the host then time-slices
// its solves and every call gets slower. The budget is the smallest of the
// hardware threads, the CPUs this process may run on (affinity), and the
// cgroup limit rounded up.
//
// Thread safety: pure functions; AvailableCpus reads /proc and /sys each call.
#pragma once

#include <optional>
#include <string_view>

namespace swingplate::service {

// CPUs allowed by a cgroup v2 `cpu.max` line ("max 100000" or
// "150000 100000"): nullopt when unlimited or unreadable.
std::optional<double> CgroupV2CpuLimit(std::string_view cpu_max);
// The same from cgroup v1 cpu.cfs_quota_us / cpu.cfs_period_us (quota -1: unlimited).
std::optional<double> CgroupV1CpuLimit(std::string_view quota_us, std::string_view period_us);

// min(hardware threads, affinity CPUs, ceil(cgroup limit)), at least 1.
unsigned AvailableCpus();

}  // namespace swingplate::service
