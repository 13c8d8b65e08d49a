// Propagation of distributions by Monte Carlo (JCGM 101:2008 §5-§8).
//
// Trials run in blocks. Block b draws from its own stream, the seed's generator jumped b times,
// so a run is reproducible from its seed whatever the thread count, and blocks can be spread
// over threads. Inside a block, chunks of trials (about 256 KiB of inputs, so the buffer stays
// in cache however many inputs there are) are generated input by input into a reusable buffer
// (one dispatch per input and chunk): trial-major for a ModelFunction, called once per trial on
// a row, or input-major for a BlockModelFunction, called once per chunk. The draws are the same
// either way. Each chunk's outputs are stored and their moments merged into the block's while
// they are in cache (montecarlo_impl.hpp).
#include "montecarlo_impl.hpp"
#include "montecarlo_tails.hpp"
#include "text.hpp"

#include <triaxcal/engine/montecarlo.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

namespace triaxcal::engine {

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

std::string num(double v) {
    return detail::format_number(v, 6);
}

// How the inputs of one trial are drawn; immutable once the run starts.
struct Plan {
    std::size_t n = 0;
    std::size_t m = 0;
    std::size_t block_size = 0;
    std::size_t chunk = 0; ///< trials whose inputs are drawn at once: the buffer stays in cache
    double p = 0.95;
    std::vector<std::string> input_names;
    std::vector<Distribution> dists;
    std::vector<std::size_t> independent; ///< drawn one input at a time
    std::vector<std::size_t> group;       ///< correlated normal inputs, drawn jointly
    Eigen::MatrixXd factor;               ///< L with L·Lᵀ = the group's correlation matrix
    Eigen::VectorXd group_mean;
    Eigen::VectorXd group_sd;
};

struct BlockStats {
    double mean = 0.0;
    double u = 0.0;
    double low = 0.0;
    double high = 0.0;
};

// Per-thread buffers, sized once: inputs and outputs of one chunk, scratch for its moments and
// for a block's adaptive estimates.
struct Worker {
    detail::RawBuffer<double> x; ///< chunk × n: a trial per row, or an input per row (block model)
    std::vector<double> y;       ///< m: one trial's outputs
    std::vector<double> ys;      ///< m × chunk, one output per row
    std::vector<double> dev;     ///< m × chunk
    detail::Moments chunk;
    Eigen::MatrixXd z;
    Eigen::MatrixXd w;
    std::vector<double> scratch;

    explicit Worker(const Plan& plan)
        : y(plan.m), ys(plan.chunk * plan.m), dev(plan.chunk * plan.m),
          z(static_cast<Eigen::Index>(plan.group.size()), static_cast<Eigen::Index>(plan.chunk)),
          w(z.rows(), z.cols()) {
        x.reserve(plan.chunk * plan.n);
    }
};

struct Run {
    const Plan& plan;
    const ModelFunction* model; ///< one of the two
    const BlockModelFunction* block_model;
    std::span<const std::string> output_names;
    const std::atomic<bool>* cancel;
    std::atomic<std::size_t>* trials_done;
    bool block_stats;                              ///< adaptive: per-block estimates
    Rng head;                                      ///< the next block's stream
    std::size_t total_trials = 0;                  ///< fixed mode: the last block may be short
    std::vector<Worker> workers;                   ///< one per thread
    std::vector<Rng> block_rng;                    ///< block b: the seed's generator jumped b times
    std::vector<detail::RawBuffer<double>> values; ///< per output, one value per trial
    std::vector<detail::Moments> moments;          ///< per block
    std::vector<std::vector<BlockStats>> stats;    ///< per block, per output (adaptive)

    Run(const Plan& p, const ModelFunction* f, const BlockModelFunction* g,
        std::span<const std::string> names, const McOptions& options)
        : plan(p), model(f), block_model(g), output_names(names), cancel(options.cancel),
          trials_done(options.trials_done), block_stats(options.adaptive), head(options.seed), values(p.m) {}

    std::size_t block_count(std::size_t b) const {
        return std::min(plan.block_size, total_trials - b * plan.block_size);
    }
};

// x: the trial's first input, the next one `stride` further on.
std::string describe_trial(const Plan& plan, std::span<const std::string> output_names,
                           std::size_t j, double yj, std::size_t trial, const double* x,
                           std::size_t stride) {
    std::string s = "model output '" + output_names[j] + "' is " + num(yj) + " in trial " +
                    std::to_string(trial + 1) + " at ";
    for (std::size_t i = 0; i < plan.n && i < 8; ++i)
        s += (i ? ", " : "") + plan.input_names[i] + " = " + num(x[i * stride]);
    if (plan.n > 8)
        s += ", …";
    return s;
}

// The adaptive rule's estimates of one block: mean and u from its moments, the end points of
// the probabilistically symmetric interval by selection.
void compute_block_stats(const Run& run, Worker& wk, std::size_t b, std::size_t count,
                         std::vector<BlockStats>& out) {
    const std::size_t q = detail::coverage_count(count, run.plan.p);
    const std::size_t r = (count - q + 1) / 2; // 1-based rank of the lower end point
    const detail::Moments& mo = run.moments[b];
    wk.scratch.resize(count);
    for (std::size_t j = 0; j < run.plan.m; ++j) {
        const double* v = run.values[j].data() + b * run.plan.block_size;
        std::copy(v, v + count, wk.scratch.begin());
        auto first = wk.scratch.begin();
        const auto hi = first + static_cast<std::ptrdiff_t>(r + q - 1);
        std::nth_element(first, hi, first + static_cast<std::ptrdiff_t>(count));
        const auto lo = first + static_cast<std::ptrdiff_t>(r - 1);
        std::nth_element(first, lo, hi);
        out[j] = {mo.mean[j], std::sqrt(mo.at(j, j) / static_cast<double>(count - 1)), *lo, *hi};
    }
}

// Draws the inputs of cnt trials into xb: input i of trial t at xb[i·is + t·ts].
void draw_chunk(const Plan& plan, Worker& wk, Rng& rng, std::size_t cnt, std::size_t is,
                std::size_t ts) {
    double* xb = wk.x.data();
    if (!plan.group.empty()) { // correlated normals first: x = μ + σ·(L·z)
        const auto g = static_cast<Eigen::Index>(plan.group.size());
        const auto c = static_cast<Eigen::Index>(cnt);
        for (Eigen::Index t = 0; t < c; ++t)
            for (Eigen::Index k = 0; k < g; ++k)
                wk.z(k, t) = rng.normal();
        wk.w.leftCols(c).noalias() = plan.factor * wk.z.leftCols(c);
        for (Eigen::Index t = 0; t < c; ++t) {
            for (Eigen::Index k = 0; k < g; ++k)
                xb[plan.group[static_cast<std::size_t>(k)] * is +
                   static_cast<std::size_t>(t) * ts] =
                    plan.group_mean(k) + plan.group_sd(k) * wk.w(k, t);
        }
    }
    for (const std::size_t i : plan.independent)
        sample_strided(plan.dists[i], rng, std::span<double>(xb + i * is, (cnt - 1) * ts + 1), ts);
}

// The model over one chunk, its outputs into wk.ys (output j of trial t at ys[j·cnt + t]).
// Returns an empty string or what went wrong (the first trial with a non-finite output).
std::string evaluate_chunk(Run& run, Worker& wk, std::size_t cnt, std::size_t offset) {
    const Plan& plan = run.plan;
    const std::size_t n = plan.n, m = plan.m;
    double* ys = wk.ys.data();
    if (run.block_model) {
        std::fill(ys, ys + m * cnt, nan_v); // an output the model forgot shows up as NaN
        (*run.block_model)(cnt, std::span<const double>(wk.x.data(), n * cnt),
                           std::span<double>(ys, m * cnt));
        bool bad = false;
        for (std::size_t k = 0; k < m * cnt; ++k)
            bad |= !std::isfinite(ys[k]);
        if (!bad)
            return {};
        for (std::size_t t = 0; t < cnt; ++t)
            for (std::size_t j = 0; j < m; ++j)
                if (!std::isfinite(ys[j * cnt + t]))
                    return describe_trial(plan, run.output_names, j, ys[j * cnt + t], offset + t,
                                          wk.x.data() + t, cnt);
        return {};
    }
    const std::span<double> y(wk.y);
    for (std::size_t t = 0; t < cnt; ++t) {
        const double* x = wk.x.data() + t * n;
        std::fill(y.begin(), y.end(), nan_v);
        (*run.model)(std::span<const double>(x, n), y);
        bool bad = false;
        for (std::size_t j = 0; j < m; ++j) {
            ys[j * cnt + t] = y[j];
            bad |= !std::isfinite(y[j]);
        }
        if (bad) {
            for (std::size_t j = 0; j < m; ++j)
                if (!std::isfinite(y[j]))
                    return describe_trial(plan, run.output_names, j, y[j], offset + t, x, 1);
        }
    }
    return {};
}

// One block of trials; returns an empty string or what went wrong.
std::string run_block(Run& run, Worker& wk, std::size_t b) {
    const Plan& plan = run.plan;
    const std::size_t count = run.block_count(b);
    Rng rng = run.block_rng[b];
    detail::Moments& acc = run.moments[b];
    acc.reset(plan.m);
    for (std::size_t done = 0; done < count; done += plan.chunk) {
        const std::size_t cnt = std::min(plan.chunk, count - done);
        const std::size_t offset = b * plan.block_size + done;
        if (run.block_model)
            draw_chunk(plan, wk, rng, cnt, cnt, 1);
        else
            draw_chunk(plan, wk, rng, cnt, 1, plan.n);
        std::string e = evaluate_chunk(run, wk, cnt, offset);
        if (!e.empty())
            return e;
        for (std::size_t j = 0; j < plan.m; ++j)
            std::memcpy(run.values[j].data() + offset, wk.ys.data() + j * cnt,
                        cnt * sizeof(double));
        wk.chunk.assign(wk.ys.data(), cnt, plan.m, wk.dev.data());
        acc.merge(wk.chunk);
    }
    if (run.block_stats)
        compute_block_stats(run, wk, b, count, run.stats[b]);
    return {};
}

// Runs blocks [b0, b1) on the workers. Blocks are handed out in order, so the reported error
// (that of the lowest failing block) does not depend on the thread count.
Result<bool> run_blocks(Run& run, std::size_t b0, std::size_t b1) {
    while (run.block_rng.size() < b1) {
        run.block_rng.push_back(run.head);
        run.head.jump();
    }
    if (run.moments.size() < b1)
        run.moments.resize(b1);
    if (run.block_stats && run.stats.size() < b1)
        run.stats.resize(b1, std::vector<BlockStats>(run.plan.m));
    std::atomic<std::size_t> next{b0};
    std::atomic<bool> stop{false};
    std::atomic<bool> cancelled{false};
    std::mutex mutex;
    std::size_t error_block = b1;
    std::string error;
    const auto work = [&](Worker& wk) {
        for (;;) {
            if (stop.load(std::memory_order_relaxed))
                return;
            if (run.cancel && run.cancel->load(std::memory_order_relaxed)) {
                cancelled = true;
                return;
            }
            const std::size_t b = next.fetch_add(1);
            if (b >= b1)
                return;
            std::string e;
            try { // a throwing model must not take the worker threads down with it
                e = run_block(run, wk, b);
                if (e.empty() && run.trials_done)
                    run.trials_done->fetch_add(run.block_count(b), std::memory_order_relaxed);
            } catch (const std::exception& ex) {
                e = std::string("the model threw in block ") + std::to_string(b + 1) + ": " +
                    ex.what();
            }
            if (!e.empty()) {
                const std::lock_guard lock(mutex);
                if (b < error_block) {
                    error_block = b;
                    error = std::move(e);
                }
                stop = true;
            }
        }
    };
    const std::size_t threads = std::min(run.workers.size(), b1 - b0);
    std::vector<std::thread> pool;
    for (std::size_t k = 1; k < threads; ++k)
        pool.emplace_back(work, std::ref(run.workers[k]));
    work(run.workers[0]);
    for (auto& t : pool)
        t.join();
    if (!error.empty())
        return make_error(std::move(error));
    if (cancelled)
        return make_error("cancelled");
    return true;
}

// JCGM 101 §7.9.4 e)-h) over blocks [0, h): true when, for every output, twice the standard
// deviation of the average of each block estimate (mean, u, interval end points) is within the
// numerical tolerance of u(y) from all h·M values.
bool stabilised(const Run& run, std::size_t h, int n_dig) {
    const double hd = static_cast<double>(h);
    const double bm = static_cast<double>(run.plan.block_size);
    for (std::size_t j = 0; j < run.plan.m; ++j) {
        double avg[4] = {0, 0, 0, 0};
        for (std::size_t b = 0; b < h; ++b) {
            const BlockStats& s = run.stats[b][j];
            avg[0] += s.mean;
            avg[1] += s.u;
            avg[2] += s.low;
            avg[3] += s.high;
        }
        for (double& a : avg)
            a /= hd;
        double var[4] = {0, 0, 0, 0};
        double within = 0.0; // pooled: u² of all values from the block means and variances
        for (std::size_t b = 0; b < h; ++b) {
            const BlockStats& s = run.stats[b][j];
            const double d[4] = {s.mean - avg[0], s.u - avg[1], s.low - avg[2], s.high - avg[3]};
            for (int k = 0; k < 4; ++k)
                var[k] += d[k] * d[k];
            within += (bm - 1.0) * s.u * s.u + bm * d[0] * d[0];
        }
        const double u_all = std::sqrt(within / (hd * bm - 1.0));
        const double delta = numerical_tolerance(u_all, n_dig);
        for (const double v : var) {
            const double s = std::sqrt(v / (hd * (hd - 1.0)));
            if (2.0 * s > delta)
                return false;
        }
    }
    return true;
}

// Plan construction: validation of the inputs, correlations and their factorisation.
Result<Plan> make_plan(std::span<const McInput> inputs, const Eigen::MatrixXd& corr, std::size_t m,
                       const McOptions& options) {
    Plan plan;
    plan.n = inputs.size();
    plan.m = m;
    plan.p = options.coverage_probability;
    const auto j_min = static_cast<std::size_t>(std::ceil(100.0 / (1.0 - plan.p)));
    plan.block_size = std::max<std::size_t>(j_min, 10'000); // JCGM 101 §7.9.4 b)
    // About 256 KiB of inputs per chunk (L2-sized), at least 16 trials.
    plan.chunk = std::clamp<std::size_t>(32'768 / std::max<std::size_t>(inputs.size(), 1), 16,
                                         plan.block_size);
    for (const McInput& in : inputs) {
        auto d = validate(in.distribution);
        if (!d)
            return make_error("input '" + in.name + "': " + d.error().message);
        plan.input_names.push_back(in.name);
        plan.dists.push_back(*d);
    }
    const auto n = static_cast<Eigen::Index>(plan.n);
    std::vector<bool> coupled(plan.n, false);
    if (corr.size() != 0) {
        if (corr.rows() != n || corr.cols() != n)
            return make_error("correlation matrix is " + std::to_string(corr.rows()) + "×" +
                              std::to_string(corr.cols()) + " for " + std::to_string(plan.n) +
                              " inputs");
        auto ok = check_correlation(corr, plan.input_names);
        if (!ok)
            return ok.error();
        for (Eigen::Index i = 0; i < n; ++i) {
            for (Eigen::Index j = i + 1; j < n; ++j) {
                if (corr(i, j) == 0.0)
                    continue;
                for (const Eigen::Index k : {i, j}) {
                    const Distribution& d = plan.dists[static_cast<std::size_t>(k)];
                    if (d.kind != DistributionKind::normal)
                        return make_error(
                            "correlation " + num(corr(i, j)) + " between '" +
                            plan.input_names[static_cast<std::size_t>(i)] + "' and '" +
                            plan.input_names[static_cast<std::size_t>(j)] + "' couples the " +
                            std::string(to_string(d.kind)) + " input '" +
                            plan.input_names[static_cast<std::size_t>(k)] +
                            "'; only normal inputs can be correlated (JCGM 101 §6.4.8)");
                }
                coupled[static_cast<std::size_t>(i)] = coupled[static_cast<std::size_t>(j)] = true;
            }
        }
    }
    for (std::size_t i = 0; i < plan.n; ++i)
        (coupled[i] ? plan.group : plan.independent).push_back(i);
    if (!plan.group.empty()) {
        const auto g = static_cast<Eigen::Index>(plan.group.size());
        Eigen::MatrixXd rg(g, g);
        plan.group_mean.resize(g);
        plan.group_sd.resize(g);
        for (Eigen::Index a = 0; a < g; ++a) {
            const auto ia = static_cast<Eigen::Index>(plan.group[static_cast<std::size_t>(a)]);
            plan.group_mean(a) = plan.dists[static_cast<std::size_t>(ia)].a;
            plan.group_sd(a) = plan.dists[static_cast<std::size_t>(ia)].b;
            for (Eigen::Index b = 0; b < g; ++b)
                rg(a, b) =
                    corr(ia, static_cast<Eigen::Index>(plan.group[static_cast<std::size_t>(b)]));
        }
        const Eigen::LLT<Eigen::MatrixXd> llt(rg);
        if (llt.info() == Eigen::Success) {
            plan.factor = llt.matrixL();
        } else {
            // Positive semi-definite but singular (check_correlation passed), e.g. r = 1: the
            // symmetric square root from the eigen-decomposition still gives L·Lᵀ = R.
            const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(rg);
            // Eigenvalues at rounding level are exact zeros (else r = 1 leaks ~1e-8 noise).
            const double floor = 1e-12 * eig.eigenvalues().maxCoeff();
            const Eigen::VectorXd root = eig.eigenvalues().unaryExpr(
                [floor](double l) { return l > floor ? std::sqrt(l) : 0.0; });
            plan.factor = eig.eigenvectors() * root.asDiagonal();
        }
    }
    return plan;
}

} // namespace

// Puts the M − q smallest values in order at the front and the M − q largest in order at the
// back: all that the interval rules read (the middle is left in no particular order; mean, u
// and correlations are computed before). Thresholds a little inside each tail, read off a
// strided subsample (the values are in trial order, so it is a random sample), let one pass
// collect a superset of each tail; only those few are sorted (radix sort). If a threshold falls
// short (margin 6 binomial standard deviations), the exact way is taken.
void order_tails(std::vector<double>& v, double p) {
    order_tails(std::span<double>(v), p);
}

void order_tails(std::span<double> v, double p) {
    detail::SortScratch scratch;
    detail::order_tails_with(v, p, scratch);
}

CoverageInterval symmetric_interval(std::span<const double> sorted, double p) {
    const std::size_t m = sorted.size();
    if (m == 0)
        return {nan_v, nan_v};
    if (m == 1)
        return {sorted[0], sorted[0]};
    const std::size_t q = detail::coverage_count(m, p);
    const std::size_t r = (m - q + 1) / 2; // r = (M − q)/2, or (M − q + 1)/2 when that is odd
    return {sorted[r - 1], sorted[r + q - 1]};
}

CoverageInterval shortest_interval(std::span<const double> sorted, double p) {
    const std::size_t m = sorted.size();
    if (m == 0)
        return {nan_v, nan_v};
    if (m == 1)
        return {sorted[0], sorted[0]};
    const std::size_t q = detail::coverage_count(m, p);
    std::size_t best = 0;
    double width = sorted[q] - sorted[0];
    for (std::size_t r = 1; r + q < m; ++r) {
        const double w = sorted[r + q] - sorted[r];
        if (w < width) {
            width = w;
            best = r;
        }
    }
    return {sorted[best], sorted[best + q]};
}

double numerical_tolerance(double u, int significant_digits) {
    if (!(u > 0.0) || !std::isfinite(u) || significant_digits < 1)
        return 0.0;
    int l = static_cast<int>(std::floor(std::log10(u))) - significant_digits + 1;
    // Correct log10 rounding at powers of ten, and u rounding up to one digit more (0.0999 with
    // two digits is 10·10⁻²).
    const double c = std::round(u / std::pow(10.0, l));
    if (c >= std::pow(10.0, significant_digits))
        ++l;
    else if (c < std::pow(10.0, significant_digits - 1))
        --l;
    return 0.5 * std::pow(10.0, l);
}

GumValidation validate_gum(const GumOutput& gum, const McOutput& mc, int significant_digits) {
    GumValidation v;
    v.delta = numerical_tolerance(gum.u, significant_digits);
    v.d_low = std::abs(gum.estimate - gum.U - mc.interval_symmetric_low);
    v.d_high = std::abs(gum.estimate + gum.U - mc.interval_symmetric_high);
    if (std::abs(gum.coverage_probability - mc.coverage_probability) > 1e-9) {
        v.note = "coverage probabilities differ: GUM " + num(gum.coverage_probability) +
                 ", Monte Carlo " + num(mc.coverage_probability);
        return v;
    }
    v.validated = v.d_low <= v.delta && v.d_high <= v.delta;
    return v;
}

namespace {

Result<McResult> run(std::span<const McInput> inputs, const Eigen::MatrixXd& input_correlation,
                     std::span<const std::string> output_names, const ModelFunction* model,
                     const BlockModelFunction* block_model, const McOptions& options) {
    if (inputs.empty())
        return make_error("the Monte Carlo method needs at least one input");
    if (output_names.empty())
        return make_error("the Monte Carlo method needs at least one output");
    if ((model && !*model) || (block_model && !*block_model))
        return make_error("no model function given");
    const double p = options.coverage_probability;
    if (!(p > 0.0 && p < 1.0))
        return make_error("coverage probability " + num(p) + " must lie strictly between 0 and 1");
    auto planned = make_plan(inputs, input_correlation, output_names.size(), options);
    if (!planned)
        return planned.error();
    const Plan& plan = *planned;
    const std::size_t bs = plan.block_size;
    if (options.adaptive) {
        if (options.significant_digits < 1 || options.significant_digits > 10)
            return make_error("significant digits " + std::to_string(options.significant_digits) +
                              " must be between 1 and 10");
        if (options.max_trials < 2 * bs)
            return make_error("max_trials " + std::to_string(options.max_trials) +
                              " is below two blocks of " + std::to_string(bs) + " trials");
    } else if (options.trials < 2) {
        return make_error("trials " + std::to_string(options.trials) + " must be at least 2");
    }

    Run run(plan, model, block_model, output_names, options);
    const std::size_t threads =
        options.threads == 0 ? std::max(1U, std::thread::hardware_concurrency()) : options.threads;
    for (std::size_t k = 0; k < threads; ++k)
        run.workers.emplace_back(plan);

    McResult result;
    result.block_size = bs;
    if (!options.adaptive) {
        run.total_trials = options.trials;
        for (auto& v : run.values)
            v.reserve(options.trials, 0);
        auto ok = run_blocks(run, 0, (options.trials + bs - 1) / bs);
        if (!ok)
            return ok.error();
    } else {
        // JCGM 101 §7.9.4: blocks until the estimates are stable; `threads` blocks per round,
        // the rule applied after each block in order, later blocks of the round dropped.
        const std::size_t max_blocks = options.max_trials / bs;
        const std::size_t min_blocks = std::max<std::size_t>(2, (options.min_trials + bs - 1) / bs);
        std::size_t h = 0;
        result.converged = false;
        while (h < max_blocks && !result.converged) {
            const std::size_t b1 = std::min(max_blocks, h + threads);
            for (auto& v : run.values)
                v.reserve(b1 * bs, h * bs);
            run.total_trials = b1 * bs;
            auto ok = run_blocks(run, h, b1);
            if (!ok)
                return ok.error();
            for (std::size_t b = h; b < b1; ++b) {
                h = b + 1;
                if (h >= min_blocks && stabilised(run, h, options.significant_digits)) {
                    result.converged = true;
                    break;
                }
            }
        }
        run.total_trials = h * bs;
    }
    const std::size_t total = run.total_trials;
    result.trials = total;

    // Summaries: mean, u and correlations from the blocks' moments merged in block order, then
    // the intervals from the ordered tails (a full sort only when the values are kept).
    detail::Moments all;
    all.reset(plan.m);
    for (std::size_t b = 0; b * bs < total; ++b)
        all.merge(run.moments[b]);
    const auto md = static_cast<Eigen::Index>(plan.m);
    const double dof = static_cast<double>(total - 1);
    result.outputs.resize(plan.m);
    for (std::size_t j = 0; j < plan.m; ++j) {
        McOutput& out = result.outputs[j];
        out.name = output_names[j];
        out.coverage_probability = p;
        out.mean = all.mean[j];
        out.u = std::sqrt(all.at(j, j) / dof);
    }
    result.correlation = Eigen::MatrixXd::Identity(md, md);
    for (std::size_t a = 0; a < plan.m; ++a) {
        for (std::size_t b = a + 1; b < plan.m; ++b) {
            const double den = dof * result.outputs[a].u * result.outputs[b].u;
            const double r = den > 0.0 ? all.at(a, b) / den : 0.0;
            result.correlation(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = r;
            result.correlation(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(a)) = r;
        }
    }
    const std::size_t stride = std::min(threads, plan.m);
    std::vector<detail::SortScratch> tails(stride);
    const auto intervals = [&](std::size_t j, std::size_t k) {
        McOutput& out = result.outputs[j];
        std::span<double> v(run.values[j].data(), total);
        if (options.keep_values) {
            out.values.assign(v.begin(), v.end());
            v = out.values;
            detail::radix_sort(v, tails[k]);
        } else {
            detail::order_tails_with(v, p, tails[k]);
        }
        const CoverageInterval sym = symmetric_interval(v, p);
        const CoverageInterval sho = shortest_interval(v, p);
        out.interval_symmetric_low = sym.low;
        out.interval_symmetric_high = sym.high;
        out.interval_shortest_low = sho.low;
        out.interval_shortest_high = sho.high;
        run.values[j] = detail::RawBuffer<double>(); // freed as soon as it is done with
    };
    const auto share = [&](std::size_t k) {
        for (std::size_t j = k; j < plan.m; j += stride)
            intervals(j, k);
    };
    std::vector<std::thread> pool;
    for (std::size_t k = 1; k < stride; ++k)
        pool.emplace_back(share, k);
    share(0);
    for (auto& t : pool)
        t.join();
    return result;
}

} // namespace

Result<McResult> run_monte_carlo(std::span<const McInput> inputs,
                                 const Eigen::MatrixXd& input_correlation,
                                 std::span<const std::string> output_names,
                                 const ModelFunction& model, const McOptions& options) {
    return run(inputs, input_correlation, output_names, &model, nullptr, options);
}

Result<McResult> run_monte_carlo(std::span<const McInput> inputs,
                                 const Eigen::MatrixXd& input_correlation,
                                 std::span<const std::string> output_names,
                                 const BlockModelFunction& model, const McOptions& options) {
    return run(inputs, input_correlation, output_names, nullptr, &model, options);
}

} // namespace triaxcal::engine
