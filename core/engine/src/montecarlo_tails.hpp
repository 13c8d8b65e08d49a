// Private to montecarlo.cpp: the ordering of the intervals' tails (JCGM 101 §7.7), what
// order_tails() does and run_monte_carlo() runs on every output. The tails (2 × 4.5 % of the
// values for p = 0.9545) are collected through thresholds from a subsample and sorted by a
// radix sort on the values' bit patterns: with std::sort this was most of what the summaries
// cost. Buffers are reused over the outputs of a run (a fresh page is expensive, see
// montecarlo_impl.hpp).
#pragma once

#include "montecarlo_impl.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace triaxcal::engine::detail {

// q = ⌊pM + ½⌋ of JCGM 101 §7.7, kept inside [1, M − 1] so that both end points exist.
inline std::size_t coverage_count(std::size_t m, double p) {
    const auto q = static_cast<std::size_t>(std::floor(p * static_cast<double>(m) + 0.5));
    return std::clamp<std::size_t>(q, 1, m - 1);
}

/// A finite double as an unsigned integer of the same order: the sign bit flipped for
/// positive values, every bit for negative ones (−0 sorts just before +0).
inline std::uint64_t sort_key(double x) {
    const auto u = std::bit_cast<std::uint64_t>(x);
    return u ^ ((std::uint64_t{0} - (u >> 63)) | (std::uint64_t{1} << 63));
}

inline double from_sort_key(std::uint64_t key) {
    constexpr std::uint64_t sign = std::uint64_t{1} << 63;
    return std::bit_cast<double>((key & sign) ? key ^ sign : ~key);
}

/// Scratch of the radix sorts, reused over the outputs of a run: one key buffer (carved up by
/// the callers, so that it costs one huge page fault or a few) and the digit counts.
struct SortScratch {
    RawBuffer<std::uint64_t> keys;
    std::vector<std::uint32_t> count;
};

/// Sorts keys[0, n) ascending by least-significant-digit radix sort (tmp: n more keys): six
/// passes of 11 bits, skipping those in which every key has the same digit (the sign and
/// exponent of a tail of Monte Carlo values mostly are). Linear, and several times faster than
/// std::sort on the 10⁴-10⁶ values of an interval's tails.
inline void radix_sort_keys(std::uint64_t* keys, std::size_t n, std::uint64_t* tmp,
                            std::vector<std::uint32_t>& counts) {
    constexpr int passes = 6, bits = 11;
    constexpr std::uint64_t digit_mask = (std::uint64_t{1} << bits) - 1;
    if (n < 256) {
        std::sort(keys, keys + n);
        return;
    }
    counts.assign(static_cast<std::size_t>(passes) << bits, 0);
    std::uint32_t* const count = counts.data();
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t key = keys[i];
        for (int p = 0; p < passes; ++p) {
            ++count[(static_cast<std::size_t>(p) << bits) + ((key >> (bits * p)) & digit_mask)];
        }
    }
    std::uint64_t* a = keys;
    std::uint64_t* b = tmp;
    for (int p = 0; p < passes; ++p) {
        std::uint32_t* c = count + (static_cast<std::size_t>(p) << bits);
        if (c[(a[0] >> (bits * p)) & digit_mask] == n) {
            continue; // one digit for all: this pass would not move anything
        }
        std::uint32_t sum = 0;
        for (std::size_t d = 0; d <= digit_mask; ++d) {
            const std::uint32_t k = c[d];
            c[d] = sum;
            sum += k;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint64_t key = a[i];
            b[c[(key >> (bits * p)) & digit_mask]++] = key;
        }
        std::swap(a, b);
    }
    if (a != keys) {
        std::memcpy(keys, a, n * sizeof(std::uint64_t));
    }
}

/// Sorts finite doubles ascending through their sort keys.
inline void radix_sort(std::span<double> v, SortScratch& scratch) {
    const std::size_t n = v.size();
    scratch.keys.reserve(2 * n);
    std::uint64_t* k = scratch.keys.data();
    for (std::size_t i = 0; i < n; ++i) {
        k[i] = sort_key(v[i]);
    }
    radix_sort_keys(k, n, k + n, scratch.count);
    for (std::size_t i = 0; i < n; ++i) {
        v[i] = from_sort_key(k[i]);
    }
}

// Exact: nth_element splits off each tail, which is then sorted.
inline void order_tails_exact(std::span<double> v, std::size_t q, SortScratch& s) {
    const std::size_t m = v.size();
    const auto first = v.begin();
    const auto tail = static_cast<std::ptrdiff_t>(m - q);
    std::nth_element(first, first + tail, v.end());
    radix_sort(v.first(m - q), s);
    std::nth_element(first + tail, first + static_cast<std::ptrdiff_t>(q), v.end());
    radix_sort(v.subspan(q), s);
}

/// order_tails() with reusable scratch.
/// What order_tails() does, with reusable scratch.
inline void order_tails_with(std::span<double> v, double p, SortScratch& scratch) {
    const std::size_t m = v.size();
    if (m < 2)
        return;
    const std::size_t q = coverage_count(m, p);
    const std::size_t tail = m - q;
    if (2 * tail >= m) {
        radix_sort(v, scratch);
        return;
    }
    constexpr std::size_t s = 16'384;
    if (m < 8 * s) {
        order_tails_exact(v, q, scratch);
        return;
    }
    // The subsample as sort keys (same order as the values): two selections give the
    // thresholds.
    const std::size_t stride = m / s;
    constexpr std::size_t step = 4096;
    const double f = static_cast<double>(tail) / static_cast<double>(m);
    const double margin = 6.0 * std::sqrt(f * (1.0 - f) * static_cast<double>(s)) + 8.0;
    const auto rank =
        std::min(s / 2 - 1, static_cast<std::size_t>(f * static_cast<double>(s) + margin));
    const std::size_t cap = (rank + 1) * stride + (rank + 1) * stride / 8 + step;
    scratch.keys.reserve(s + 3 * cap); // subsample | low candidates | high ones | sort scratch
    std::uint64_t* sub = scratch.keys.data();
    std::uint64_t* lo = sub + s;
    std::uint64_t* hi = lo + cap;
    std::uint64_t* tmp = hi + cap;
    for (std::size_t k = 0; k < s; ++k)
        sub[k] = sort_key(v[k * stride]);
    std::nth_element(sub, sub + rank, sub + s);
    const double t_lo = from_sort_key(sub[rank]);
    std::nth_element(sub + rank + 1, sub + (s - 1 - rank), sub + s);
    const double t_hi = from_sort_key(sub[s - 1 - rank]);
    // One branch-free pass collects the keys of both candidate sets, into buffers with room
    // for 12.5 % more than the subsample predicts (~30 standard deviations); a set that
    // outgrows it, or a threshold that falls short, takes the exact way.
    std::size_t nl = 0, nh = 0;
    bool fits = t_lo < t_hi;
    if (fits) {
        for (std::size_t i = 0; i < m && fits; i += step) {
            const std::size_t end = std::min(m, i + step);
            for (std::size_t k = i; k < end; ++k) {
                const double x = v[k];
                const std::uint64_t key = sort_key(x);
                lo[nl] = key;
                nl += x <= t_lo ? 1 : 0;
                hi[nh] = key;
                nh += x >= t_hi ? 1 : 0;
            }
            fits = nl + step <= cap && nh + step <= cap;
        }
    }
    if (!fits || nl < tail || nh < tail) {
        order_tails_exact(v, q, scratch);
        return;
    }
    radix_sort_keys(lo, nl, tmp, scratch.count);
    radix_sort_keys(hi, nh, tmp, scratch.count);
    for (std::size_t k = 0; k < tail; ++k) {
        v[k] = from_sort_key(lo[k]);
        v[q + k] = from_sort_key(hi[nh - tail + k]);
    }
}

} // namespace triaxcal::engine::detail
