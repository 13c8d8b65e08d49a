// The GUM uncertainty framework (JCGM 100:2008 §5, annex G) over a numerical model.
#include <triaxcal/engine/gum.hpp>
#include "text.hpp"

#include <Eigen/Eigenvalues>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace triaxcal::engine {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::string num(double v) { return detail::format_number(v, 6); }

std::string quoted(std::span<const std::string> names, Eigen::Index i) {
    const auto k = static_cast<std::size_t>(i);
    if (k < names.size())
        return "'" + names[k] + "'";
    return "input " + std::to_string(k + 1);
}

// Step for input i: scaled to its uncertainty, or a small relative step for u = 0 so that
// the sensitivity coefficient is still reported.
double step_for(const GumInput& in, double step_fraction) {
    if (in.u > 0.0)
        return step_fraction * in.u;
    const double rel = std::cbrt(std::numeric_limits<double>::epsilon());
    return in.value != 0.0 ? rel * std::abs(in.value) : rel;
}

struct Evaluator {
    const ModelFunction& model;
    std::span<const std::string> output_names;
    std::span<const GumInput> inputs;
    std::vector<double> y;

    // Evaluates at x; an error names the first non-finite output and what was varied.
    Result<bool> operator()(std::span<const double> x, const std::string& where) {
        std::fill(y.begin(), y.end(), std::numeric_limits<double>::quiet_NaN());
        model(x, y);
        for (std::size_t j = 0; j < y.size(); ++j) {
            if (!std::isfinite(y[j]))
                return make_error("model output '" + output_names[j] + "' is " + num(y[j]) + " " +
                                  where);
        }
        return true;
    }
};

bool has_off_diagonal(const Eigen::MatrixXd& r) {
    for (Eigen::Index i = 0; i < r.rows(); ++i)
        for (Eigen::Index j = 0; j < r.cols(); ++j)
            if (i != j && r(i, j) != 0.0)
                return true;
    return false;
}

// Adds the next-order terms of the note to JCGM 100 §5.1.2 to cov (uncorrelated inputs).
Result<bool> add_higher_order(Evaluator& eval, std::span<const double> x0,
                              std::span<const double> h, const Eigen::VectorXd& f0,
                              const Eigen::MatrixXd& fp, const Eigen::MatrixXd& fm,
                              const Eigen::MatrixXd& c, std::span<const double> u,
                              Eigen::MatrixXd& cov) {
    const auto n = static_cast<Eigen::Index>(x0.size());
    const auto m = f0.size();
    std::vector<double> x(x0.begin(), x0.end());
    const auto at = [&](const std::string& where) -> Result<Eigen::VectorXd> {
        auto ok = eval(x, where);
        if (!ok)
            return ok.error();
        return Eigen::Map<const Eigen::VectorXd>(eval.y.data(), m).eval();
    };
    // d2[a](i,j) = ∂²f_a/∂x_i∂x_j, d3[a](i,j) = ∂³f_a/∂x_i∂x_j².
    std::vector<Eigen::MatrixXd> d2(static_cast<std::size_t>(m), Eigen::MatrixXd::Zero(n, n));
    std::vector<Eigen::MatrixXd> d3 = d2;
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        if (u[si] == 0.0)
            continue; // the terms carry u_i², so they vanish
        const double hi = h[si];
        x[si] = x0[si] + 2.0 * hi;
        auto f2p = at("at " + eval.inputs[si].name + " + 2 steps");
        if (!f2p)
            return f2p.error();
        x[si] = x0[si] - 2.0 * hi;
        auto f2m = at("at " + eval.inputs[si].name + " − 2 steps");
        if (!f2m)
            return f2m.error();
        x[si] = x0[si];
        for (Eigen::Index a = 0; a < m; ++a) {
            auto& d2a = d2[static_cast<std::size_t>(a)];
            auto& d3a = d3[static_cast<std::size_t>(a)];
            d2a(i, i) = (fp(a, i) - 2.0 * f0(a) + fm(a, i)) / (hi * hi);
            d3a(i, i) =
                ((*f2p)(a)-2.0 * fp(a, i) + 2.0 * fm(a, i) - (*f2m)(a)) / (2.0 * hi * hi * hi);
        }
        for (Eigen::Index j = i + 1; j < n; ++j) {
            const auto sj = static_cast<std::size_t>(j);
            if (u[sj] == 0.0)
                continue;
            const double hj = h[sj];
            const std::string where =
                "at the corners of " + eval.inputs[si].name + " and " + eval.inputs[sj].name;
            Eigen::VectorXd corner[2][2];
            for (int a = 0; a < 2; ++a) {
                for (int b = 0; b < 2; ++b) {
                    x[si] = x0[si] + (a == 0 ? hi : -hi);
                    x[sj] = x0[sj] + (b == 0 ? hj : -hj);
                    auto f = at(where);
                    if (!f)
                        return f.error();
                    corner[a][b] = std::move(*f);
                }
            }
            x[si] = x0[si];
            x[sj] = x0[sj];
            const auto& fpp = corner[0][0];
            const auto& fpm = corner[0][1];
            const auto& fmp = corner[1][0];
            const auto& fmm = corner[1][1];
            for (Eigen::Index a = 0; a < m; ++a) {
                auto& d2a = d2[static_cast<std::size_t>(a)];
                auto& d3a = d3[static_cast<std::size_t>(a)];
                d2a(i, j) = d2a(j, i) = (fpp(a) - fpm(a) - fmp(a) + fmm(a)) / (4.0 * hi * hj);
                d3a(i, j) =
                    ((fpp(a) - 2.0 * fp(a, i) + fpm(a)) - (fmp(a) - 2.0 * fm(a, i) + fmm(a))) /
                    (2.0 * hi * hj * hj);
                d3a(j, i) =
                    ((fpp(a) - 2.0 * fp(a, j) + fmp(a)) - (fpm(a) - 2.0 * fm(a, j) + fmm(a))) /
                    (2.0 * hj * hi * hi);
            }
        }
    }
    // cov_ab += Σ_ij u_i² u_j² [½ d2a_ij d2b_ij + ½ (c_ai d3b_ij + c_bi d3a_ij)]; for a = b this
    // is the expression of the note.
    for (Eigen::Index a = 0; a < m; ++a) {
        for (Eigen::Index b = a; b < m; ++b) {
            const auto& d2a = d2[static_cast<std::size_t>(a)];
            const auto& d2b = d2[static_cast<std::size_t>(b)];
            const auto& d3a = d3[static_cast<std::size_t>(a)];
            const auto& d3b = d3[static_cast<std::size_t>(b)];
            double extra = 0.0;
            for (Eigen::Index i = 0; i < n; ++i) {
                const double ui2 = u[static_cast<std::size_t>(i)] * u[static_cast<std::size_t>(i)];
                for (Eigen::Index j = 0; j < n; ++j) {
                    const double uj2 =
                        u[static_cast<std::size_t>(j)] * u[static_cast<std::size_t>(j)];
                    extra += ui2 * uj2 *
                             (0.5 * d2a(i, j) * d2b(i, j) +
                              0.5 * (c(a, i) * d3b(i, j) + c(b, i) * d3a(i, j)));
                }
            }
            cov(a, b) += extra;
            if (a != b)
                cov(b, a) += extra;
        }
    }
    return true;
}

} // namespace

double coverage_factor(double nu_eff, double coverage_probability) {
    if (!(coverage_probability > 0.0 && coverage_probability < 1.0) || !(nu_eff > 0.0))
        return std::numeric_limits<double>::quiet_NaN();
    const double q = 0.5 * (1.0 + coverage_probability);
    // Beyond 10¹⁰ degrees of freedom t and normal quantiles agree to far below 10⁻⁹.
    if (!std::isfinite(nu_eff) || nu_eff > 1e10)
        return boost::math::quantile(boost::math::normal_distribution<double>(), q);
    return boost::math::quantile(boost::math::students_t_distribution<double>(nu_eff), q);
}

double welch_satterthwaite(double u_y, std::span<const double> contributions,
                           std::span<const double> dofs) {
    if (!(u_y > 0.0))
        return inf;
    double denom = 0.0;
    const std::size_t n = std::min(contributions.size(), dofs.size());
    // Scale by u_y so that the fourth powers neither overflow nor underflow.
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(dofs[i]))
            continue;
        const double r = contributions[i] / u_y;
        denom += (r * r) * (r * r) / dofs[i];
    }
    return denom > 0.0 ? 1.0 / denom : inf;
}

Result<bool> check_correlation(const Eigen::MatrixXd& correlation,
                               std::span<const std::string> names) {
    const Eigen::Index n = correlation.rows();
    if (correlation.cols() != n)
        return make_error("correlation matrix is " + std::to_string(n) + "×" +
                          std::to_string(correlation.cols()) + ", it must be square");
    if (!names.empty() && static_cast<std::size_t>(n) != names.size())
        return make_error("correlation matrix is " + std::to_string(n) + "×" + std::to_string(n) +
                          " for " + std::to_string(names.size()) + " inputs");
    constexpr double tol = 1e-12;
    for (Eigen::Index i = 0; i < n; ++i) {
        if (!(std::abs(correlation(i, i) - 1.0) <= tol))
            return make_error("correlation of " + quoted(names, i) + " with itself is " +
                              num(correlation(i, i)) + ", it must be 1");
        for (Eigen::Index j = 0; j < n; ++j) {
            if (i == j)
                continue;
            const double r = correlation(i, j);
            if (!std::isfinite(r) || std::abs(r) > 1.0)
                return make_error("correlation between " + quoted(names, i) + " and " +
                                  quoted(names, j) + " is " + num(r) + ", it must lie in [−1, 1]");
            if (!(std::abs(r - correlation(j, i)) <= tol))
                return make_error("correlation between " + quoted(names, i) + " and " +
                                  quoted(names, j) + " is " + num(r) + " one way and " +
                                  num(correlation(j, i)) + " the other: it must be symmetric");
        }
    }
    if (n == 0)
        return true;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(correlation);
    const double lmin = eig.eigenvalues()(0);
    if (lmin < -1e-10 * static_cast<double>(n)) {
        // Name the inputs that carry the offending direction (largest eigenvector components).
        const Eigen::VectorXd v = eig.eigenvectors().col(0).cwiseAbs();
        std::vector<Eigen::Index> idx(static_cast<std::size_t>(n));
        std::iota(idx.begin(), idx.end(), Eigen::Index{0});
        std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return v(a) > v(b); });
        std::string who;
        for (std::size_t k = 0; k < idx.size() && k < 4; ++k) {
            if (v(idx[k]) < 0.25 * v(idx[0]))
                break;
            who += (k ? ", " : "") + quoted(names, idx[k]);
        }
        return make_error("correlation matrix is not positive semi-definite (smallest "
                          "eigenvalue " +
                          num(lmin) + "); the correlations among " + who +
                          " contradict each other");
    }
    return true;
}

Result<GumResult> evaluate_gum(std::span<const GumInput> inputs,
                               const Eigen::MatrixXd& input_correlation,
                               std::span<const std::string> output_names,
                               const ModelFunction& model, const GumOptions& options) {
    const std::size_t n = inputs.size();
    const std::size_t m = output_names.size();
    if (n == 0)
        return make_error("the GUM evaluation needs at least one input");
    if (m == 0)
        return make_error("the GUM evaluation needs at least one output");
    if (!model)
        return make_error("no model function given");
    if (!(options.coverage_probability > 0.0 && options.coverage_probability < 1.0))
        return make_error("coverage probability " + num(options.coverage_probability) +
                          " must lie strictly between 0 and 1");
    if (!(options.step_fraction > 0.0) || !std::isfinite(options.step_fraction))
        return make_error("step fraction " + num(options.step_fraction) + " must be positive");
    std::vector<std::string> names(n);
    for (std::size_t i = 0; i < n; ++i) {
        const GumInput& in = inputs[i];
        names[i] = in.name;
        if (!std::isfinite(in.value))
            return make_error("input '" + in.name + "' has value " + num(in.value));
        if (!std::isfinite(in.u) || in.u < 0.0)
            return make_error("input '" + in.name + "' has standard uncertainty " + num(in.u) +
                              ", it must be finite and not negative");
        if (!(in.dof > 0.0))
            return make_error("input '" + in.name + "' has " + num(in.dof) +
                              " degrees of freedom, they must be positive");
    }
    const auto ni = static_cast<Eigen::Index>(n);
    const auto mi = static_cast<Eigen::Index>(m);
    const bool correlated = input_correlation.size() != 0;
    if (correlated) {
        if (input_correlation.rows() != ni || input_correlation.cols() != ni)
            return make_error("correlation matrix is " + std::to_string(input_correlation.rows()) +
                              "×" + std::to_string(input_correlation.cols()) + " for " +
                              std::to_string(n) + " inputs");
        auto ok = check_correlation(input_correlation, names);
        if (!ok)
            return ok.error();
    }
    if (options.higher_order && correlated && has_off_diagonal(input_correlation))
        return make_error("the higher-order GUM terms (JCGM 100 §5.1.2) need uncorrelated "
                          "inputs; remove the correlations or the higher-order option");

    Evaluator eval{model, output_names, inputs, std::vector<double>(m)};
    std::vector<double> x(n);
    std::vector<double> u(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = inputs[i].value;
        u[i] = inputs[i].u;
    }
    if (auto ok = eval(x, "at the input values"); !ok)
        return ok.error();
    const Eigen::VectorXd f0 = Eigen::Map<const Eigen::VectorXd>(eval.y.data(), mi);

    // Sensitivities by central differences; fp/fm are kept for the higher-order terms.
    Eigen::MatrixXd c(mi, ni);
    Eigen::MatrixXd fp(mi, ni);
    Eigen::MatrixXd fm(mi, ni);
    std::vector<double> h(n);
    for (std::size_t i = 0; i < n; ++i) {
        h[i] = step_for(inputs[i], options.step_fraction);
        const double xp = inputs[i].value + h[i];
        const double xm = inputs[i].value - h[i];
        x[i] = xp;
        if (auto ok = eval(x, "when '" + inputs[i].name + "' is raised by its step"); !ok)
            return ok.error();
        fp.col(static_cast<Eigen::Index>(i)) = Eigen::Map<const Eigen::VectorXd>(eval.y.data(), mi);
        x[i] = xm;
        if (auto ok = eval(x, "when '" + inputs[i].name + "' is lowered by its step"); !ok)
            return ok.error();
        fm.col(static_cast<Eigen::Index>(i)) = Eigen::Map<const Eigen::VectorXd>(eval.y.data(), mi);
        x[i] = inputs[i].value;
        // Divide by the steps actually taken (x ± h rounded to doubles).
        c.col(static_cast<Eigen::Index>(i)) =
            (fp.col(static_cast<Eigen::Index>(i)) - fm.col(static_cast<Eigen::Index>(i))) /
            (xp - xm);
    }

    const Eigen::VectorXd uv = Eigen::Map<const Eigen::VectorXd>(u.data(), ni);
    Eigen::MatrixXd r = correlated ? input_correlation : Eigen::MatrixXd::Identity(ni, ni);
    const Eigen::MatrixXd v = uv.asDiagonal() * r * uv.asDiagonal();
    Eigen::MatrixXd cov = c * v * c.transpose();
    if (options.higher_order) {
        auto ok = add_higher_order(eval, std::span<const double>(x), h, f0, fp, fm, c, u, cov);
        if (!ok)
            return ok.error();
    }

    GumResult result;
    result.sensitivity = c;
    result.covariance = cov;
    result.correlation = Eigen::MatrixXd::Identity(mi, mi);
    const double k_p = options.coverage_probability;
    std::vector<double> contrib_ws(n);
    std::vector<double> dofs(n);
    for (std::size_t i = 0; i < n; ++i)
        dofs[i] = inputs[i].dof;
    result.outputs.resize(m);
    for (Eigen::Index a = 0; a < mi; ++a) {
        GumOutput& out = result.outputs[static_cast<std::size_t>(a)];
        out.name = output_names[static_cast<std::size_t>(a)];
        out.coverage_probability = k_p;
        out.estimate = f0(a);
        out.u = std::sqrt(std::max(cov(a, a), 0.0));
        const Eigen::VectorXd contrib = c.row(a).transpose().cwiseProduct(uv); // a_i = c_i u_i
        const Eigen::VectorXd g = r * contrib;                                 // g_i = Σ r_ij a_j
        for (std::size_t i = 0; i < n; ++i) {
            const auto ii = static_cast<Eigen::Index>(i);
            contrib_ws[i] = std::sqrt(std::abs(contrib(ii) * g(ii)));
            BudgetLine line;
            line.input = inputs[i].name;
            line.value = inputs[i].value;
            line.u = inputs[i].u;
            line.c = c(a, ii);
            line.contribution = contrib(ii);
            line.share = out.u > 0.0 ? (contrib(ii) * contrib(ii)) / (out.u * out.u) : 0.0;
            out.budget.push_back(std::move(line));
        }
        out.nu_eff = welch_satterthwaite(out.u, contrib_ws, dofs);
        out.k = coverage_factor(out.nu_eff, k_p);
        out.U = out.k * out.u;
        out.interval_low = out.estimate - out.U;
        out.interval_high = out.estimate + out.U;
        for (Eigen::Index b = 0; b < mi; ++b) {
            if (a == b)
                continue;
            const double ub = std::sqrt(std::max(cov(b, b), 0.0));
            result.correlation(a, b) = (out.u > 0.0 && ub > 0.0) ? cov(a, b) / (out.u * ub) : 0.0;
        }
    }
    return result;
}

} // namespace triaxcal::engine
