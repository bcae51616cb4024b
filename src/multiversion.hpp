// TWOLINK_HOT_PATH marks the few functions that set a plan's pace (the speed
// fit's loops, the time-optimal solver's passes). They are bound by divisions,
// square roots and short chains of dependent multiply-adds, which AVX2 and FMA
// (x86-64-v3) speed up: the speed fit by about a fifth, the optimal method by
// about 6 %. With GCC on x86-64 glibc such a function is compiled twice, for
// x86-64-v3 and for the baseline, and the loader picks the one the CPU runs
// (function multiversioning), so the library still runs on any x86-64. The two
// agree to round-off: a fused multiply-add rounds once where the baseline rounds
// twice. Configure with -DTWOLINK_MULTIVERSION=OFF for the baseline alone.
#pragma once

#include <cstddef>  // defines __GLIBC__ on glibc

#if defined(TWOLINK_MULTIVERSION) && defined(__GNUC__) && !defined(__clang__) && \
    defined(__x86_64__) && defined(__GLIBC__)
#define TWOLINK_HOT_PATH __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define TWOLINK_HOT_PATH
#endif
