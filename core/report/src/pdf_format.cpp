// How the PDF certificate prints numbers (pdf_layout.hpp): GUM §7.2.6 rounding of a value and
// its expanded uncertainty, frequencies, units, and the check that every value can be printed
// at all, so that a NaN in the results is an error and never a garbage certificate.
#include "pdf_layout.hpp"

#include <triaxcal/report/certificate_content.hpp>

#include <array>
#include <cmath>

namespace triaxcal::report::pdf {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

int gum_decimals(double uncertainty) {
    if (!std::isfinite(uncertainty) || uncertainty <= 0.0) {
        return 0;
    }
    int decimals = 1 - static_cast<int>(std::floor(std::log10(uncertainty)));
    // 9.96 at one decimal is 10.0, three digits: one place fewer keeps two significant digits.
    if (std::round(uncertainty * std::pow(10.0, decimals)) >= 100.0) {
        --decimals;
    }
    return decimals;
}

QString fixed(double v, int decimals) {
    QString s;
    if (decimals >= 0) {
        s = QString::number(v, 'f', decimals);
    } else {
        const double scale = std::pow(10.0, -decimals);
        s = QString::number(std::round(v / scale) * scale, 'f', 0);
    }
    if (s.startsWith(QLatin1Char('-'))) {
        bool all_zero = true;
        for (QChar c : s) {
            all_zero = all_zero &&
                       (c == QLatin1Char('-') || c == QLatin1Char('.') || c == QLatin1Char('0'));
        }
        // "-0.00" is not a value anyone measured; the sign of a true negative is a minus sign.
        s = all_zero ? s.mid(1) : QChar(0x2212) + s.mid(1);
    }
    return s;
}

Rounded round_gum(double value, double uncertainty) {
    const int decimals = gum_decimals(uncertainty);
    return {fixed(value, decimals), fixed(uncertainty, decimals), decimals};
}

QString number_text(double v) {
    QString s = QString::number(v, 'g', 6);
    if (s.startsWith(QLatin1Char('-'))) {
        s = QChar(0x2212) + s.mid(1);
    }
    return s;
}

QString frequency_text(double hz) {
    return number_text(hz);
}

QString display_unit(const std::string& unit) {
    QString u = qs(unit);
    u.replace(QStringLiteral("^-1"), QStringLiteral("⁻¹"));
    u.replace(QStringLiteral("^2"), QStringLiteral("²"));
    u.replace(QStringLiteral("^3"), QStringLiteral("³"));
    return u;
}

namespace {

constexpr std::array<const char*, 3> axis_names{"x", "y", "z"};

std::string transverse_name(std::size_t k, std::size_t j) {
    return std::string("S_") + axis_names[k] + axis_names[other_axis(k, j)] + "/S_" +
           axis_names[k] + axis_names[k];
}

std::optional<std::string> not_finite(double v, const std::string& what) {
    if (std::isnan(v)) {
        return what + " is not a number (NaN)";
    }
    if (std::isinf(v)) {
        return what + " is infinite";
    }
    return std::nullopt;
}

std::optional<std::string> not_positive(double v, const std::string& what) {
    if (auto e = not_finite(v, what)) {
        return e;
    }
    if (v <= 0.0) {
        return what + " is " + QString::number(v, 'g', 6).toStdString() + ", not a positive number";
    }
    return std::nullopt;
}

} // namespace

std::optional<std::string> find_unprintable(const CertificateContent& c) {
    for (const auto& [v, what] : std::array<std::pair<double, const char*>, 3>{
             {{c.item.nominal_lsb_per_g, "the nominal scale"},
              {c.item.range_g, "the measuring range"},
              {c.item.odr_hz, "the output data rate"}}}) {
        if (auto e = not_finite(v, what)) {
            return e;
        }
    }
    if (auto e = not_positive(c.coverage_probability, "the coverage probability")) {
        return e;
    }
    if (c.coverage_probability >= 1.0) {
        return "the coverage probability is " +
               QString::number(c.coverage_probability).toStdString() +
               ", not a probability below 1 (0.9545 for about 95 %)";
    }
    for (const PlaneUsed& p : c.planes) {
        if (auto e = not_finite(p.tilt_deg, "the tilt of plane " + p.code)) {
            return e;
        }
        for (double w : p.rotations_deg) {
            if (auto e = not_finite(w, "a rotation on plane " + p.code)) {
                return e;
            }
        }
    }
    for (std::size_t i = 0; i < c.results.size(); ++i) {
        const FrequencyResult& r = c.results[i];
        if (auto e =
                not_positive(r.frequency_hz, "the frequency of result " + std::to_string(i + 1))) {
            return e;
        }
        const std::string at = " at " + frequency_text(r.frequency_hz).toStdString() + " Hz";
        for (std::size_t k = 0; k < 3; ++k) {
            const std::string s = std::string("S_") + axis_names[k] + axis_names[k];
            if (auto e = not_finite(r.S[k], s + at)) {
                return e;
            }
            if (auto e = not_positive(r.U[k], "the expanded uncertainty of " + s + at)) {
                return e;
            }
            if (auto e = not_positive(r.k[k], "the coverage factor of " + s + at)) {
                return e;
            }
            for (std::size_t j = 0; j < 2; ++j) {
                const std::string t = transverse_name(k, j) + at;
                if (auto e = not_finite(r.transverse_percent[k][j], t)) {
                    return e;
                }
                if (auto e = not_positive(r.transverse_U_percent[k][j],
                                          "the expanded uncertainty of " + t)) {
                    return e;
                }
            }
            if (auto e = not_finite(r.max_transverse_percent[k],
                                    std::string("the maximum transverse sensitivity of axis ") +
                                        axis_names[k] + at)) {
                return e;
            }
            if (r.deviation_from_nominal_percent) {
                if (auto e = not_finite((*r.deviation_from_nominal_percent)[k],
                                        "the deviation from nominal of " + s + at)) {
                    return e;
                }
            }
        }
    }
    return std::nullopt;
}

} // namespace triaxcal::report::pdf
