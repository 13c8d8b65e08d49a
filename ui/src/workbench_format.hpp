// How the uncertainty workbench (workbench_page.hpp) writes and reads numbers: parameters shown
// exactly (the shortest text that reads back as the same double, so a model opened and saved
// again is unchanged), typed numbers read in the C locale with ∞ for infinity, and results
// rounded to the decimal place of the third significant digit of their standard uncertainty
// (u = 2.0034 → "2.00", its estimate and interval to two decimals too).
#pragma once

#include <QLocale>
#include <QString>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

namespace triaxcal::ui::workbench {

inline QString qs(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

/// The shortest text that reads back as `v`; "∞" for infinity.
inline QString exact_text(double v) {
    if (std::isinf(v)) {
        return v > 0 ? QStringLiteral("∞") : QStringLiteral("−∞");
    }
    return QString::number(v, 'g', QLocale::FloatingPointShortest);
}

/// A number typed in a field ("1e-3", "∞", "inf"); nothing when it is not one.
inline std::optional<double> parse_number(const QString& text) {
    QString t = text.trimmed();
    t.replace(QChar(0x2212), QLatin1Char('-')); // − as typed from a PDF or a book
    if (t == QStringLiteral("∞") || t == QStringLiteral("+∞") ||
        t.compare(QLatin1String("inf"), Qt::CaseInsensitive) == 0) {
        return std::numeric_limits<double>::infinity();
    }
    bool ok = false;
    const double v = t.toDouble(&ok);
    if (!ok || std::isnan(v)) {
        return std::nullopt;
    }
    return v;
}

/// Decimals that show `u` to three significant digits; −1 when u is not a positive number.
inline int decimals_for(double u) {
    if (!(u > 0.0) || !std::isfinite(u)) {
        return -1;
    }
    return std::clamp(2 - static_cast<int>(std::floor(std::log10(u))), 0, 15);
}

/// `v` to the decimal place of the third significant digit of `u` (6 significant digits when u
/// is zero or not finite); "∞", "—" for what is not a finite number.
inline QString shown(double v, double u) {
    if (std::isnan(v)) {
        return QStringLiteral("—");
    }
    if (std::isinf(v)) {
        return v > 0 ? QStringLiteral("∞") : QStringLiteral("−∞");
    }
    const int decimals = decimals_for(u);
    QString text = decimals < 0 ? QString::number(v, 'g', 6) : QString::number(v, 'f', decimals);
    if (text.startsWith(QLatin1Char('-'))) {
        // "-0.00" after rounding reads as a negative value: it is zero to the digits shown.
        bool zero = true;
        for (QChar c : text.mid(1)) {
            zero = zero && (c == QLatin1Char('0') || c == QLatin1Char('.'));
        }
        if (zero) {
            text.remove(0, 1);
        }
    }
    return text;
}

/// A standard uncertainty to three significant digits.
inline QString shown_u(double u) {
    return shown(u, u);
}

/// An interval "[low, high]" to the decimals of `u`.
inline QString shown_interval(double low, double high, double u) {
    return QStringLiteral("[%1, %2]").arg(shown(low, u), shown(high, u));
}

} // namespace triaxcal::ui::workbench
