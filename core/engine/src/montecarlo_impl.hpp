// Private to montecarlo.cpp: where the Monte Carlo keeps its output values (uninitialised
// storage, on transparent huge pages where Linux offers them), and how it accumulates mean, u
// and correlations chunk by chunk while the values are still in cache.
//
// Why: at 10⁶ trials the nine outputs of a calibration take 72 MB. Zero-filling them and taking
// a page fault per 4 KiB (some 18 000, each 5-15 µs under a hypervisor) cost more than the
// summaries, and three more passes over 72 MB for mean, u and 36 correlations as much again.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <span>
#include <type_traits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace triaxcal::engine::detail {

/// A growable array that is never zero-filled: every element is written before it is read.
/// From 256 KiB on, buffers are 2 MiB aligned and advised as huge pages (one fault per 2 MiB,
/// for at most 1.75 MiB more memory).
template <class T> class RawBuffer {
    static_assert(std::is_trivially_copyable_v<T>);

public:
    T* data() { return data_.get(); }
    const T* data() const { return data_.get(); }
    std::size_t capacity() const { return capacity_; }

    /// Room for at least n elements; the first `keep` survive a reallocation.
    void reserve(std::size_t n, std::size_t keep = 0) {
        if (n <= capacity_) {
            return;
        }
        const std::size_t cap = std::max(n, 2 * capacity_);
        std::unique_ptr<T, Free> fresh(allocate(cap));
        if (keep > 0) {
            std::memcpy(fresh.get(), data_.get(), std::min(keep, capacity_) * sizeof(T));
        }
        data_ = std::move(fresh);
        capacity_ = cap;
    }

private:
    struct Free {
        void operator()(T* p) const { std::free(p); }
    };

    static T* allocate(std::size_t n) {
        constexpr std::size_t huge = std::size_t{2} << 20;
        std::size_t bytes = std::max<std::size_t>(n, 1) * sizeof(T);
        void* p = nullptr;
        if (bytes >= huge / 8) {
            bytes = (bytes + huge - 1) / huge * huge; // aligned_alloc needs a multiple
            p = std::aligned_alloc(huge, bytes);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
            if (p != nullptr) {
                madvise(p, bytes, MADV_HUGEPAGE); // a hint; without it 4 KiB pages are used
            }
#endif
        } else {
            p = std::malloc(bytes);
        }
        if (p == nullptr) {
            throw std::bad_alloc();
        }
        return static_cast<T*>(p);
    }

    std::unique_ptr<T, Free> data_;
    std::size_t capacity_ = 0;
};

/// Σ a[t]·b[t] (or Σ a[t]) in eight interleaved partial sums: independent chains that
/// vectorise without the compiler reassociating anything (the order is fixed here, so the
/// result does not depend on the instruction set).
template <bool product> double sum8(const double* a, const double* b, std::size_t n) {
    double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::size_t t = 0;
    for (; t + 8 <= n; t += 8) {
        for (std::size_t l = 0; l < 8; ++l) {
            if constexpr (product) {
                acc[l] += a[t + l] * b[t + l];
            } else {
                acc[l] += a[t + l];
            }
        }
    }
    for (std::size_t l = 0; t < n; ++t, ++l) {
        if constexpr (product) {
            acc[l] += a[t] * b[t];
        } else {
            acc[l] += a[t];
        }
    }
    return ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7]));
}

/// Count, means and co-moments Σ (y_a − ȳ_a)(y_b − ȳ_b) (upper triangle, row by row) of a set
/// of trials. Chunks are summed in two passes around their own means, in cache, and merged with
/// the pairwise update of Chan, Golub and LeVeque (1979): as accurate as two passes over all
/// values, and the same whatever the thread count as long as the order of merges is.
struct Moments {
    double count = 0.0;
    std::vector<double> mean;
    std::vector<double> co;

    void reset(std::size_t m) {
        count = 0.0;
        mean.assign(m, 0.0);
        co.assign(m * (m + 1) / 2, 0.0);
    }

    void merge(const Moments& other) {
        if (other.count == 0.0) {
            return;
        }
        if (count == 0.0) {
            *this = other;
            return;
        }
        const std::size_t m = mean.size();
        const double n = count + other.count;
        const double f = count * other.count / n;
        const double g = other.count / n;
        std::size_t k = 0;
        for (std::size_t a = 0; a < m; ++a) {
            const double da = other.mean[a] - mean[a];
            for (std::size_t b = a; b < m; ++b, ++k) {
                const double db = other.mean[b] - mean[b];
                co[k] += other.co[k] + da * db * f;
            }
        }
        for (std::size_t a = 0; a < m; ++a) {
            mean[a] += (other.mean[a] - mean[a]) * g;
        }
        count = n;
    }

    /// The moments of `trials` trials of m outputs, output j of trial t at y[j·trials + t];
    /// dev (m·trials) is scratch.
    void assign(const double* y, std::size_t trials, std::size_t m, double* dev) {
        reset(m);
        count = static_cast<double>(trials);
        for (std::size_t j = 0; j < m; ++j) {
            const double* v = y + j * trials;
            mean[j] = sum8<false>(v, nullptr, trials) / count;
            double* d = dev + j * trials;
            const double mj = mean[j];
            for (std::size_t t = 0; t < trials; ++t) {
                d[t] = v[t] - mj;
            }
        }
        std::size_t k = 0;
        for (std::size_t a = 0; a < m; ++a) {
            const double* da = dev + a * trials;
            for (std::size_t b = a; b < m; ++b, ++k) {
                co[k] = sum8<true>(da, dev + b * trials, trials);
            }
        }
    }

    /// Σ (y_a − ȳ_a)(y_b − ȳ_b) for a ≤ b.
    double at(std::size_t a, std::size_t b) const {
        const std::size_t m = mean.size();
        return co[a * m - a * (a - 1) / 2 + (b - a)];
    }
};

} // namespace triaxcal::engine::detail
