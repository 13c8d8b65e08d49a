// `triaxcal-cli uncertainty MODEL.json [--trials N] [--seed N] [--out FILE]` (FORMATS.md §1, §7):
// the uncertainty workbench headless. Reads a `triaxcal-model/1` file, runs the GUM framework
// and Monte Carlo on the engine the calibrations use, and prints the output JSON of §7 on
// stdout, with or without --json: that JSON is the command's result, as result.json is demo's.
#include "cli.hpp"

#include <triaxcal/engine/uncertainty_model.hpp>

#include <QFile>
#include <QSaveFile>

#include <limits>

namespace triaxcal::cli {
int run_uncertainty(Context& context) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "The uncertainty workbench: propagates the inputs of a triaxcal-model/1 file "
        "(FORMATS.md §7) through its formulas by the GUM framework (JCGM 100) and by Monte "
        "Carlo (JCGM 101), compares the two (JCGM 101 §8) and prints the result JSON."));
    parser.addPositionalArgument(QStringLiteral("MODEL.json"),
                                 QStringLiteral("The model file (format triaxcal-model/1)."));
    parser.addOption({QStringLiteral("trials"),
                      QStringLiteral("Monte Carlo trials, instead of the file's (and not "
                                     "adaptive)."),
                      QStringLiteral("N")});
    parser.addOption({QStringLiteral("seed"),
                      QStringLiteral("The Monte Carlo's seed, instead of the file's."),
                      QStringLiteral("N")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("Also write the result JSON to FILE."),
                      QStringLiteral("FILE")});
    if (auto code = parse_command_line(context, parser)) {
        return *code;
    }
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) {
        return fail(context, exit_bad_input,
                    QStringLiteral("name one model file, e.g. triaxcal-cli uncertainty "
                                   "model.json (see --help)"));
    }
    QString error;
    engine::EvaluateOptions options;
    if (auto trials =
            whole_number_option<std::uint64_t>(parser, QStringLiteral("trials"), 1, error)) {
        options.trials = static_cast<std::size_t>(*trials);
    }
    options.seed = whole_number_option<std::uint64_t>(parser, QStringLiteral("seed"), 0, error);
    if (!error.isEmpty()) {
        return fail(context, exit_bad_input, error);
    }
    QFile file(files.front());
    if (!file.open(QIODevice::ReadOnly)) {
        return fail(context, exit_bad_input,
                    QStringLiteral("%1: cannot read the model file (%2)")
                        .arg(files.front(), file.errorString()));
    }
    const QByteArray text = file.readAll();
    auto model = engine::parse_model_json(
        std::string_view(text.constData(), static_cast<std::size_t>(text.size())),
        files.front().toStdString());
    if (!model) {
        return fail(context, exit_bad_input, to_qstring(model.error().message));
    }
    if (options.trials) {
        // The file's settings are checked by parse_model_json; the override here.
        engine::UncertaintyModel with = *model;
        with.mc.trials = *options.trials;
        with.mc.adaptive = false;
        for (const auto& p : engine::check_model(with)) {
            return fail(context, exit_bad_input,
                        QStringLiteral("--trials: %1").arg(to_qstring(p.message)));
        }
    }
    auto result = engine::evaluate_model(*model, options);
    if (!result) {
        return fail(
            context, exit_work_failed,
            QStringLiteral("%1: %2").arg(files.front(), to_qstring(result.error().message)));
    }
    const std::string json = engine::model_result_to_json(*model, *result);
    if (parser.isSet(QStringLiteral("out"))) {
        QSaveFile out(parser.value(QStringLiteral("out")));
        if (!out.open(QIODevice::WriteOnly) ||
            out.write(json.data(), static_cast<qint64>(json.size())) !=
                static_cast<qint64>(json.size()) ||
            !out.commit()) {
            return fail(context, exit_work_failed,
                        QStringLiteral("%1: cannot write the result (%2)")
                            .arg(parser.value(QStringLiteral("out")), out.errorString()));
        }
    }
    context.out << to_qstring(json);
    context.out.flush();
    return exit_success;
}

} // namespace triaxcal::cli
