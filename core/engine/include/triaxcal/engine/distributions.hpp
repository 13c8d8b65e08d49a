// Probability distributions of JCGM 101:2008 §6.4 and a reproducible random number source.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace triaxcal::engine {

enum class DistributionKind {
    constant,
    normal,                ///< §6.4.7: mean, sd
    rectangular,           ///< §6.4.2: low, high
    trapezoidal,           ///< §6.4.4: low, high, beta (ratio of top to base width)
    curvilinear_trapezoid, ///< §6.4.3: mean, halfwidth, d (half-width of the limits' range)
    triangular,            ///< §6.4.5: low, high (symmetric)
    arcsine,               ///< §6.4.6: mean, halfwidth (U-shaped)
    student_t,             ///< §6.4.9: mean, scale, dof
    exponential,           ///< §6.4.10: mean
    gamma,                 ///< §6.4.11: shape, scale (the standard writes the rate β = 1/scale)
};

std::string_view to_string(DistributionKind kind);

/// A distribution with its parameters. Build with the named constructors, which validate.
struct Distribution {
    DistributionKind kind = DistributionKind::constant;
    double a = 0.0; ///< first parameter (see DistributionKind)
    double b = 0.0; ///< second parameter
    double c = 0.0; ///< third parameter

    static Distribution constant(double value);
    static Result<Distribution> normal(double mean, double sd);
    static Result<Distribution> rectangular(double low, double high);
    static Result<Distribution> trapezoidal(double low, double high, double beta);
    static Result<Distribution> curvilinear_trapezoid(double mean, double halfwidth, double d);
    static Result<Distribution> triangular(double low, double high);
    static Result<Distribution> arcsine(double mean, double halfwidth);
    static Result<Distribution> student_t(double mean, double scale, double dof);
    static Result<Distribution> exponential(double mean);
    static Result<Distribution> gamma(double shape, double scale);

    /// The expectation (JCGM 101 §6.4); for a t distribution the location, which is the
    /// expectation when dof > 1 and the median always.
    double mean() const;
    /// The standard deviation of the distribution (the input's standard uncertainty); infinite
    /// for a t distribution with dof ≤ 2.
    double standard_uncertainty() const;
};

/// Checks a distribution built without the named constructors (same rules and messages).
Result<Distribution> validate(const Distribution& distribution);

/// xoshiro256++ (Blackman & Vigna), seeded through splitmix64: fast, and the same sequence for
/// the same seed on every platform, so a Monte Carlo run can be reproduced from its seed.
class Rng {
public:
    explicit Rng(std::uint64_t seed);
    /// A generator with the given raw state (not all zero): for checks against the reference
    /// implementation's published sequences.
    static Rng from_state(const std::array<std::uint64_t, 4>& state);
    std::array<std::uint64_t, 4> state() const;
    /// The next 64 bits. Inline: the Monte Carlo's bulk draws run it ~10⁸ times per second.
    std::uint64_t next() {
        const std::uint64_t result = std::rotl(s_[0] + s_[3], 23) + s_[0];
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = std::rotl(s_[3], 45);
        return result;
    }
    /// Uniform on the open interval (0, 1).
    double uniform();
    /// Standard normal (ziggurat).
    double normal();
    /// Advances the state by 2^128 draws: independent streams for parallel workers.
    void jump();

private:
    std::uint64_t s_[4];
};

/// One draw from a distribution.
double sample(const Distribution& distribution, Rng& rng);

/// Draws into out[0], out[stride], out[2·stride], … (every index below out.size()), the same
/// values in the same order as repeated sample() calls: one dispatch per block instead of per
/// draw, for the Monte Carlo inner loop.
void sample_strided(const Distribution& distribution, Rng& rng, std::span<double> out,
                    std::size_t stride);

} // namespace triaxcal::engine
