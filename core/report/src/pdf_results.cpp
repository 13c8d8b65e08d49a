// The results of the PDF certificate (pdf_layout.hpp): per frequency the main sensitivities
// with U and k, the transverse sensitivity ratios with their U, the maximum transverse
// sensitivity and the deviation from the nominal scale; the frequencies whose GUM result was
// not validated by Monte Carlo are marked and named in a note; then the two plots.
#include "pdf_layout.hpp"

#include <triaxcal/report/certificate_content.hpp>

#include <QStringList>

#include <algorithm>

namespace triaxcal::report::pdf {

namespace {

const QString axis_letter[3] = {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
const QString dagger = QStringLiteral("†");

QString main_name(std::size_t k) {
    return QStringLiteral("S_{") + axis_letter[k] + axis_letter[k] + QStringLiteral("}");
}

QString ratio_name(std::size_t k, std::size_t j) {
    return QStringLiteral("S_{") + axis_letter[k] + axis_letter[other_axis(k, j)] +
           QStringLiteral("}/") + main_name(k);
}

Cell frequency_cell(const FrequencyResult& r) {
    return {frequency_text(r.frequency_hz) +
                (r.gum_validated ? QString() : QStringLiteral(" ") + dagger),
            Qt::AlignRight};
}

QString with_u(double v, double u) {
    const Rounded r = round_gum(v, u);
    return r.value + QStringLiteral(" ± ") + r.uncertainty;
}

void main_table(Doc& d, const CertificateContent& c) {
    const QString unit = display_unit(c.unit);
    Table t;
    t.caption = QStringLiteral("Main sensitivities of the axes x, y and z with their expanded "
                               "uncertainties U and coverage factors k:");
    t.widths = {12, 24, 8, 24, 8, 24, 8};
    std::vector<Cell> head{{QStringLiteral("f\nin Hz"), Qt::AlignRight}};
    for (std::size_t k = 0; k < 3; ++k) {
        head.push_back({main_name(k) + QStringLiteral(" ± U\nin ") + unit, Qt::AlignHCenter});
        head.push_back({QStringLiteral("k"), Qt::AlignHCenter});
    }
    t.header = {head};
    for (const FrequencyResult& r : c.results) {
        std::vector<Cell> row{frequency_cell(r)};
        for (std::size_t k = 0; k < 3; ++k) {
            row.push_back({with_u(r.S[k], r.U[k]), Qt::AlignHCenter});
            row.push_back({QString::number(r.k[k], 'f', 2), Qt::AlignHCenter});
        }
        t.rows.push_back(std::move(row));
    }
    add_table(d, t);
}

void transverse_table(Doc& d, const CertificateContent& c) {
    Table t;
    t.caption = QStringLiteral("Transverse sensitivity ratios in % of the main sensitivity of "
                               "the same axis, with their expanded uncertainties U in %:");
    t.widths = {12, 16, 16, 16, 16, 16, 16};
    std::vector<Cell> groups{{QStringLiteral("f"), Qt::AlignRight}};
    std::vector<Cell> names{{QStringLiteral("in Hz"), Qt::AlignRight}};
    for (std::size_t k = 0; k < 3; ++k) {
        groups.push_back({axis_letter[k] + QStringLiteral(" axis"), Qt::AlignHCenter, 2});
        for (std::size_t j = 0; j < 2; ++j) {
            names.push_back({ratio_name(k, j), Qt::AlignHCenter});
        }
    }
    t.header = {groups, names};
    for (const FrequencyResult& r : c.results) {
        std::vector<Cell> row{frequency_cell(r)};
        for (std::size_t k = 0; k < 3; ++k) {
            for (std::size_t j = 0; j < 2; ++j) {
                row.push_back({with_u(r.transverse_percent[k][j], r.transverse_U_percent[k][j]),
                               Qt::AlignHCenter});
            }
        }
        t.rows.push_back(std::move(row));
    }
    add_table(d, t);
}

void summary_table(Doc& d, const CertificateContent& c, bool deviations) {
    Table t;
    t.caption = deviations ? QStringLiteral("Maximum transverse sensitivity of each axis (the "
                                            "root sum of squares of its two ratios) and "
                                            "deviation of the main sensitivity from the nominal "
                                            "scale, in %:")
                           : QStringLiteral("Maximum transverse sensitivity of each axis (the "
                                            "root sum of squares of its two ratios), in %:");
    t.widths = deviations ? std::vector<double>{12, 14, 14, 14, 14, 14, 14}
                          : std::vector<double>{12, 16, 16, 16};
    t.header = {{{QStringLiteral("f"), Qt::AlignRight},
                 {QStringLiteral("Maximum transverse sensitivity in %"), Qt::AlignHCenter, 3}},
                {{QStringLiteral("in Hz"), Qt::AlignRight}}};
    if (deviations) {
        t.header[0].push_back(
            {QStringLiteral("Deviation from the nominal scale in %"), Qt::AlignHCenter, 3});
    }
    for (std::size_t k = 0; k < 3; ++k) {
        t.header[1].push_back({axis_letter[k] + QStringLiteral(" axis"), Qt::AlignHCenter});
    }
    if (deviations) {
        for (std::size_t k = 0; k < 3; ++k) {
            t.header[1].push_back({main_name(k), Qt::AlignHCenter});
        }
    }
    for (const FrequencyResult& r : c.results) {
        std::vector<Cell> row{frequency_cell(r)};
        for (std::size_t k = 0; k < 3; ++k) {
            // No U is stated for the maximum: it is printed to the place of its components' U.
            const int dec = std::min(gum_decimals(r.transverse_U_percent[k][0]),
                                     gum_decimals(r.transverse_U_percent[k][1]));
            row.push_back({fixed(r.max_transverse_percent[k], dec), Qt::AlignHCenter});
        }
        if (deviations) {
            for (std::size_t k = 0; k < 3; ++k) {
                if (!r.deviation_from_nominal_percent) {
                    row.push_back({QStringLiteral("—"), Qt::AlignHCenter});
                    continue;
                }
                // To the place of the relative U of S_kk: more digits would claim more than is
                // known.
                const int dec = gum_decimals(r.U[k] / std::abs(r.S[k]) * 100.0);
                row.push_back(
                    {fixed((*r.deviation_from_nominal_percent)[k], dec), Qt::AlignHCenter});
            }
        }
        t.rows.push_back(std::move(row));
    }
    add_table(d, t);
}

void monte_carlo_notes(Doc& d, const CertificateContent& c) {
    QStringList at;
    for (const FrequencyResult& r : c.results) {
        if (r.gum_validated) {
            continue;
        }
        QStringList names;
        for (const std::string& e : r.gum_not_validated) {
            names << qs(e);
        }
        at << frequency_text(r.frequency_hz) + QStringLiteral(" Hz") +
                  (names.isEmpty() ? QString()
                                   : QStringLiteral(" for ") + names.join(QStringLiteral(", ")));
    }
    if (at.isEmpty()) {
        add_paragraph(d,
                      QStringLiteral("At every frequency the GUM uncertainties were validated by "
                                     "the Monte Carlo method (JCGM 101:2008 §8)."),
                      d.fonts.small, 0.0, ink::muted);
        return;
    }
    add_paragraph(d,
                  dagger +
                      QStringLiteral(" The uncertainty evaluated by the GUM method (JCGM "
                                     "100:2008) was not validated by the Monte Carlo method "
                                     "(JCGM 101:2008 §8) at ") +
                      at.join(QStringLiteral("; at ")) +
                      QStringLiteral(". At the other frequencies the GUM uncertainties were "
                                     "validated."),
                  d.fonts.small, 0.0, ink::text);
}

} // namespace

void add_results(Doc& d, const CertificateContent& c) {
    add_heading(d, QStringLiteral("Results"));
    main_table(d, c);
    transverse_table(d, c);
    const bool deviations =
        std::any_of(c.results.begin(), c.results.end(),
                    [](const FrequencyResult& r) { return r.deviation_from_nominal_percent; });
    summary_table(d, c, deviations);
    monte_carlo_notes(d, c);

    const QString unit = display_unit(c.unit);
    const QColor colors[3] = {QColor(0x00, 0x72, 0xb2), QColor(0xd5, 0x5e, 0x00),
                              QColor(0x00, 0x9e, 0x73)}; // Okabe–Ito: safe for colour blindness
    Plot main;
    main.x_label = QStringLiteral("Frequency f in Hz");
    main.y_label = QStringLiteral("S_{kk} in ") + unit;
    main.stagger_decades = 0.012;
    Plot transverse;
    transverse.x_label = main.x_label;
    transverse.y_label = QStringLiteral("Max. transverse sensitivity in %");
    transverse.y_from_zero = true;
    for (std::size_t k = 0; k < 3; ++k) {
        Series s{main_name(k), colors[k], static_cast<int>(k), {}, {}, {}};
        Series m{
            axis_letter[k] + QStringLiteral(" axis"), colors[k], static_cast<int>(k), {}, {}, {}};
        for (const FrequencyResult& r : c.results) {
            s.x.push_back(r.frequency_hz);
            s.y.push_back(r.S[k]);
            s.err.push_back(r.U[k]);
            m.x.push_back(r.frequency_hz);
            m.y.push_back(r.max_transverse_percent[k]);
        }
        main.series.push_back(std::move(s));
        transverse.series.push_back(std::move(m));
    }
    d.flow.skip(d.geo.mm(3.0));
    add_plot(d, main, 66.0,
             QStringLiteral("Figure 1. Main sensitivities against frequency; the bars are the "
                            "expanded uncertainties U. The three series are drawn slightly apart "
                            "in frequency so that their bars do not hide each other."));
    d.flow.skip(d.geo.mm(2.0));
    add_plot(d, transverse, 58.0,
             QStringLiteral("Figure 2. Maximum transverse sensitivity of each axis against "
                            "frequency, in % of its main sensitivity."));
}

} // namespace triaxcal::report::pdf
