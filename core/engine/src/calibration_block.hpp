// Private to calibration.cpp: the calibration model over a block of Monte Carlo trials, the
// BlockModelFunction behind block_function() and mc_block_function().
//
// Trials go in groups of W = 8 lanes, every quantity of the chain held as W doubles side by side
// (calibration_block_kernel.hpp), so that each step is element-wise packed arithmetic, where the
// per-trial evaluation of calibration_impl.hpp, which the kernel mirrors operation by operation,
// spends most of its time in dependent scalar chains. Each lane takes its own number of solve
// iterations: a lane that has settled is frozen while the others go on, so a trial's result does
// not depend on its neighbours (only the choice of sine series is made per group, which moves
// results by less than 10⁻¹⁶). All scratch is local, so the kernel is thread-safe.
//
// The kernel is compiled twice: for the baseline x86-64 instruction set (SSE2, packs of 2) and,
// on x86-64, for AVX2 (packs of 4), taken when the CPU has it. AVX2 does not bring FMA (that is
// a separate extension, deliberately not enabled), and element-wise additions, multiplications,
// divisions and square roots round the same at any width, so both give the same bits; a test
// compares them.
#pragma once

#include "calibration_impl.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
// GCC's per-region target pragma (Clang does not honour `#pragma GCC target`).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#define TRIAXCAL_BLOCK_AVX2 1
#endif

namespace triaxcal::engine::detail {

namespace block_generic {
using Plan = CalibrationPlan;
constexpr std::size_t W = CalibrationPlan::lanes;
#define TRIAXCAL_BLOCK_PACK 2
#include "calibration_block_kernel.hpp"
#undef TRIAXCAL_BLOCK_PACK
} // namespace block_generic

#if defined(TRIAXCAL_BLOCK_AVX2)
#pragma GCC push_options
#pragma GCC target("avx2")
namespace block_avx2 {
using Plan = CalibrationPlan;
constexpr std::size_t W = CalibrationPlan::lanes;
#define TRIAXCAL_BLOCK_PACK 4
#include "calibration_block_kernel.hpp"
#undef TRIAXCAL_BLOCK_PACK
} // namespace block_avx2
#pragma GCC pop_options
#endif

/// The kernel for this CPU: AVX2 where it has it (and wide is true), else the baseline one.
inline BlockKernel block_kernel_for_cpu(bool wide) {
#if defined(TRIAXCAL_BLOCK_AVX2)
    if (wide && __builtin_cpu_supports("avx2")) {
        return &block_avx2::run_block;
    }
#endif
    (void)wide;
    return &block_generic::run_block;
}

} // namespace triaxcal::engine::detail
