// `triaxcal-cli fit FILE [--channel N] [--freq HZ] [--four-param]` (FORMATS.md §1): the sine
// approximation of one signal, with its quality figures.
#include "cli.hpp"

#include <triaxcal/engine/quality.hpp>
#include <triaxcal/engine/sinefit.hpp>
#include <triaxcal/engine/types.hpp>
#include <triaxcal/rig/signal_file.hpp>

#include <QJsonObject>

namespace triaxcal::cli {

int run_fit(Context& context) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Sine approximation (IEEE 1057) of one channel of a WAV or CSV signal "
                       "file: amplitude, phase of A·sin(2πft + φ) + C with t = 0 at the first "
                       "sample, offset, residual, THD and SNR."));
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("WAV or CSV file"));
    parser.addOption({QStringLiteral("channel"),
                      QStringLiteral("Channel to fit: 0 is the first WAV channel or the first "
                                     "signal column after a CSV's time column."),
                      QStringLiteral("N"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("freq"),
                      QStringLiteral("Known frequency (3-parameter fit), or the start of a "
                                     "4-parameter fit. Without it the spectrum's peak starts a "
                                     "4-parameter fit."),
                      QStringLiteral("HZ")});
    parser.addOption({QStringLiteral("four-param"),
                      QStringLiteral("Fit the frequency too (4-parameter fit).")});
    parser.addOption({QStringLiteral("volts-full-scale"),
                      QStringLiteral("Volts at full scale of an integer-PCM WAV file."),
                      QStringLiteral("V")});
    if (auto code = parse_command_line(context, parser)) {
        return *code;
    }
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) {
        return fail(context, exit_bad_input,
                    QStringLiteral("expected one signal file, got %1 (see --help)")
                        .arg(files.size()));
    }
    QString error;
    const auto freq = number_option(parser, QStringLiteral("freq"), error);
    const auto vfs = number_option(parser, QStringLiteral("volts-full-scale"), error);
    if (!error.isEmpty()) {
        return fail(context, exit_bad_input, error);
    }
    bool channel_ok = false;
    const int channel = parser.value(QStringLiteral("channel")).toInt(&channel_ok);
    if (!channel_ok || channel < 0) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--channel: expected a channel number 0, 1, …, got '%1'")
                        .arg(parser.value(QStringLiteral("channel"))));
    }

    rig::SignalReadOptions read_options;
    read_options.volts_full_scale = vfs;
    const auto signal = rig::read_signal_file(files.front(), read_options);
    if (!signal) {
        return fail(context, exit_bad_input, QString::fromStdString(signal.error().message));
    }
    if (static_cast<std::size_t>(channel) >= signal->channels.size()) {
        return fail(context, exit_bad_input,
                    QStringLiteral("%1 has %2 channel(s); --channel %3 does not exist")
                        .arg(files.front())
                        .arg(signal->channels.size())
                        .arg(channel));
    }
    const std::vector<double>& y = signal->channels[static_cast<std::size_t>(channel)];
    const double fs = signal->sample_rate_hz;

    const bool four = parser.isSet(QStringLiteral("four-param")) || !freq;
    Result<engine::SineFit> fit = make_error("no fit");
    if (four) {
        double start = 0.0;
        if (freq) {
            start = *freq;
        } else {
            const auto peak = engine::estimate_frequency(y, fs);
            if (!peak) {
                return fail(context, exit_work_failed,
                            QString::fromStdString(peak.error().message));
            }
            start = *peak;
        }
        fit = engine::fit_sine4(y, fs, start);
    } else {
        fit = engine::fit_sine3(y, fs, *freq);
    }
    if (!fit) {
        return fail(context, exit_work_failed,
                    QStringLiteral("%1: %2").arg(files.front(),
                                                 QString::fromStdString(fit.error().message)));
    }
    const auto distortion = engine::analyse_distortion(y, fs, fit->frequency_hz);
    const double thd = distortion ? distortion->thd_percent : 0.0;
    const double snr = distortion ? distortion->snr_db : 0.0;

    if (context.json) {
        QJsonObject o;
        o[QStringLiteral("amplitude_peak")] = fit->amplitude_peak;
        o[QStringLiteral("amplitude_rms")] = fit->amplitude_rms();
        o[QStringLiteral("phase_deg")] = rad_to_deg(fit->phase_rad);
        o[QStringLiteral("offset")] = fit->offset;
        o[QStringLiteral("frequency_hz")] = fit->frequency_hz;
        o[QStringLiteral("residual_rms")] = fit->residual_rms;
        o[QStringLiteral("thd_percent")] = thd;
        o[QStringLiteral("snr_db")] = snr;
        // Extensions (FORMATS.md allows new optional fields).
        o[QStringLiteral("u_amplitude_peak")] = fit->u_amplitude_peak;
        o[QStringLiteral("u_phase_deg")] = rad_to_deg(fit->u_phase_rad);
        o[QStringLiteral("u_offset")] = fit->u_offset;
        o[QStringLiteral("parameters")] = fit->parameters;
        o[QStringLiteral("iterations")] = fit->iterations;
        o[QStringLiteral("samples")] = static_cast<double>(fit->samples);
        o[QStringLiteral("sample_rate_hz")] = fs;
        o[QStringLiteral("in_volts")] = signal->in_volts;
        o[QStringLiteral("channel")] = channel;
        o[QStringLiteral("file")] = files.front();
        print_json(context, o);
        return exit_success;
    }
    QTextStream& out = context.out;
    out.setRealNumberPrecision(9);
    const QString unit = signal->in_volts ? QStringLiteral(" V") : QStringLiteral(" FS");
    out << "Sine fit of " << files.front() << ", channel " << channel << " ("
        << signal->channel_names[static_cast<std::size_t>(channel)] << "): " << fit->samples
        << " samples at " << fs << " Hz\n";
    out << "  frequency     " << fit->frequency_hz << " Hz"
        << (four ? QStringLiteral(" (fitted, %1 iterations)").arg(fit->iterations)
                 : QStringLiteral(" (given)"))
        << '\n';
    out << "  amplitude     " << fit->amplitude_peak << unit << " peak, " << fit->amplitude_rms()
        << unit << " RMS (u = " << fit->u_amplitude_peak << unit << " peak)\n";
    out << "  phase         " << rad_to_deg(fit->phase_rad) << "° (u = "
        << rad_to_deg(fit->u_phase_rad) << "°)\n";
    out << "  offset        " << fit->offset << unit << '\n';
    out << "  residual RMS  " << fit->residual_rms << unit << '\n';
    out << "  THD           " << thd << " %\n";
    out << "  SNR           " << snr << " dB\n";
    out.flush();
    return exit_success;
}

} // namespace triaxcal::cli
