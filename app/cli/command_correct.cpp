// `triaxcal-cli correct --tilt DEG --rotation DEG [--x AMP,PHASE] [--y AMP,PHASE]
// [--z AMP,PHASE] [--model rotation|imeko2020]` (FORMATS.md §1): corrected axis accelerations of
// one mounting for a_ref = 1 and measured plane phasors (METHOD.md §3).
#include "cli.hpp"

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/frames.hpp>
#include <triaxcal/engine/types.hpp>

#include <QJsonArray>
#include <QJsonObject>

#include <cmath>
#include <complex>

namespace triaxcal::cli {
namespace {

// "AMP,PHASE" (phase in degrees) to a phasor; an error message names the option.
std::optional<Complex> phasor_option(const QCommandLineParser& parser, const QString& name,
                                     Complex fallback, QString& error) {
    if (!parser.isSet(name)) {
        return fallback;
    }
    const QString text = parser.value(name);
    const QStringList parts = text.split(QLatin1Char(','));
    bool ok_amp = false;
    bool ok_phase = false;
    const double amp = parts.size() == 2 ? parts[0].trimmed().toDouble(&ok_amp) : 0.0;
    const double phase = parts.size() == 2 ? parts[1].trimmed().toDouble(&ok_phase) : 0.0;
    if (!ok_amp || !ok_phase || !std::isfinite(amp) || !std::isfinite(phase) || amp < 0.0) {
        error = QStringLiteral("--%1: expected AMP,PHASE (amplitude relative to a_ref ≥ 0, phase "
                               "in degrees), e.g. 0.1,20; got '%2'")
                    .arg(name, text);
        return std::nullopt;
    }
    return std::polar(amp, deg_to_rad(phase));
}

QJsonArray complex_array(const Vector3c& v) {
    QJsonArray a;
    for (int k = 0; k < 3; ++k) {
        a.append(QJsonArray{v[k].real(), v[k].imag()});
    }
    return a;
}

} // namespace

int run_correct(Context& context) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Corrected axis accelerations A_x, A_y, A_z of a mounting (tilt α, rotation ω) for "
        "a_ref = 1 and the plane's measured phasors relative to a_ref (METHOD.md §3)."));
    parser.addOption({QStringLiteral("tilt"), QStringLiteral("Plane tilt α in degrees."),
                      QStringLiteral("DEG")});
    parser.addOption({QStringLiteral("rotation"),
                      QStringLiteral("Sensor rotation ω about the plane normal in degrees."),
                      QStringLiteral("DEG")});
    parser.addOption({QStringLiteral("x"),
                      QStringLiteral("Spurious motion along x' relative to a_ref (default 0,0)."),
                      QStringLiteral("AMP,PHASE")});
    parser.addOption({QStringLiteral("y"),
                      QStringLiteral("Spurious motion along y' relative to a_ref (default 0,0)."),
                      QStringLiteral("AMP,PHASE")});
    parser.addOption({QStringLiteral("z"),
                      QStringLiteral("Measured vertical motion z' relative to a_ref, ≈ 1 "
                                     "(default 1,0)."),
                      QStringLiteral("AMP,PHASE")});
    parser.addOption({QStringLiteral("model"),
                      QStringLiteral("rotation (signed projection, default) or imeko2020 (the "
                                     "paper's eq. 8-10 as printed)."),
                      QStringLiteral("MODEL"), QStringLiteral("rotation")});
    parser.addOption({QStringLiteral("axes"),
                      QStringLiteral("Sensor-axis permutation/sign of the mounting, e.g. "
                                     "x,-y,-z for a board upside down (default x,y,z)."),
                      QStringLiteral("PERM"), QStringLiteral("x,y,z")});
    if (auto code = parse_command_line(context, parser)) {
        return *code;
    }
    if (!parser.positionalArguments().isEmpty()) {
        return fail(context, exit_bad_input,
                    QStringLiteral("unexpected argument '%1' (see --help)")
                        .arg(parser.positionalArguments().front()));
    }
    QString error;
    const auto tilt = number_option(parser, QStringLiteral("tilt"), error);
    const auto rotation = number_option(parser, QStringLiteral("rotation"), error);
    const auto x = phasor_option(parser, QStringLiteral("x"), Complex(0.0, 0.0), error);
    const auto y = phasor_option(parser, QStringLiteral("y"), Complex(0.0, 0.0), error);
    const auto z = phasor_option(parser, QStringLiteral("z"), Complex(1.0, 0.0), error);
    if (!error.isEmpty()) {
        return fail(context, exit_bad_input, error);
    }
    if (!tilt || !rotation) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--tilt and --rotation are required (degrees)"));
    }
    const auto model =
        engine::parse_correction_model(parser.value(QStringLiteral("model")).toStdString());
    if (!model) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--model: %1").arg(QString::fromStdString(model.error().message)));
    }
    const auto axes =
        engine::parse_axis_permutation(parser.value(QStringLiteral("axes")).toStdString());
    if (!axes) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--axes: %1").arg(QString::fromStdString(axes.error().message)));
    }

    engine::Mounting mounting;
    mounting.tilt_deg = *tilt;
    mounting.rotation_deg = *rotation;
    mounting.axes = *axes;
    const engine::PlanePhasors plane{*x, *y, *z};
    const Vector3c a = engine::corrected_axis_accelerations(mounting, plane, *model);

    if (context.json) {
        QJsonObject o;
        o[QStringLiteral("A")] = complex_array(a);
        QJsonArray magnitude;
        QJsonArray phase;
        for (int k = 0; k < 3; ++k) {
            magnitude.append(std::abs(a[k]));
            phase.append(rad_to_deg(std::arg(a[k])));
        }
        o[QStringLiteral("magnitude")] = magnitude;
        o[QStringLiteral("phase_deg")] = phase; // extension: phase relative to a_ref
        o[QStringLiteral("model")] = to_qstring(engine::to_string(*model));
        print_json(context, o);
        return exit_success;
    }
    QTextStream& out = context.out;
    out.setRealNumberPrecision(6);
    out.setRealNumberNotation(QTextStream::FixedNotation);
    out << "Corrected axis accelerations per unit a_ref (α = " << *tilt << "°, ω = " << *rotation
        << "°, model " << to_qstring(engine::to_string(*model)) << ")\n";
    const char* names[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        out << "  A_" << names[k] << "  |A| " << std::abs(a[k]) << "   phase "
            << rad_to_deg(std::arg(a[k])) << "°   (" << a[k].real() << " "
            << (a[k].imag() < 0 ? "- " : "+ ") << std::abs(a[k].imag()) << "i)\n";
    }
    out.flush();
    return exit_success;
}

} // namespace triaxcal::cli
