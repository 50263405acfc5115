// SPDX-License-Identifier: MIT
// available_memory_bytes on this Linux host: something, and no more than the machine has.
#include "lumigraph/core/available_memory.h"

#include <gtest/gtest.h>

#include <unistd.h>

using namespace lumigraph;

TEST(AvailableMemory, IsSomeOfWhatTheMachineHas) {
    const std::uint64_t total = std::uint64_t(sysconf(_SC_PHYS_PAGES)) * std::uint64_t(sysconf(_SC_PAGESIZE));
    const std::uint64_t available = available_memory_bytes();
    EXPECT_GT(available, std::uint64_t(16) << 20) << "a test machine has more than 16 MiB to spare";
    EXPECT_LE(available, total);
}
