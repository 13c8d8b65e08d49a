// `triaxcal-cli analyze RUN_DIR --out FILE [--model rotation|imeko2020] [--trials N] [--seed N]`
// (FORMATS.md §1): a recorded run directory (§2) imported into the database as a session,
// evaluated like a live one, and written as a result file (§6).
//
// Exit status: 0 the result was written (frequencies that could not be evaluated are listed in
// it); 1 the evaluation failed (no frequency could be evaluated, the database or the file could
// not be written); 2 bad usage or a run directory that cannot be read or imported (the message
// names the file and the run.json field).
#include "cli.hpp"

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/rig/run_directory.hpp>
#include <triaxcal/session/evaluation.hpp>
#include <triaxcal/session/result_json.hpp>
#include <triaxcal/session/run_import.hpp>

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

namespace triaxcal::cli {

namespace {

std::optional<std::uint64_t> unsigned_option(const QCommandLineParser& parser, const QString& name,
                                             QString& error) {
    if (!parser.isSet(name)) {
        return std::nullopt;
    }
    bool ok = false;
    const QString text = parser.value(name);
    const qulonglong v = text.toULongLong(&ok);
    if (!ok) {
        error = QStringLiteral("--%1: expected a whole number ≥ 0, got '%2'").arg(name, text);
        return std::nullopt;
    }
    return static_cast<std::uint64_t>(v);
}

/// Who analyses: the login name, for the audit trail.
store::Actor analyze_actor(const QString& dir) {
    QString user = qEnvironmentVariable("USER");
    if (user.isEmpty()) {
        user = QStringLiteral("analyze");
    }
    return store::Actor{std::nullopt, user.toStdString(),
                        "triaxcal-cli analyze " + QDir(dir).absolutePath().toStdString()};
}

} // namespace

int run_analyze(Context& context) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Evaluates a recorded run directory (run.json, FORMATS.md §2): imports it into the "
        "database as a calibration session, judges every record with the quality gates, "
        "computes the sensitivity matrix with GUM and Monte Carlo uncertainties per frequency "
        "and writes the result (FORMATS.md §6)."));
    parser.addPositionalArgument(QStringLiteral("RUN_DIR"),
                                 QStringLiteral("The run directory (holding run.json)."));
    parser.addOption({QStringLiteral("out"), QStringLiteral("The result file to write."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("model"),
                      QStringLiteral("Correction model: rotation (signed projection, the "
                                     "default) or imeko2020 (the paper's eq. 8-10 as printed)."),
                      QStringLiteral("MODEL"), QStringLiteral("rotation")});
    parser.addOption({QStringLiteral("trials"),
                      QStringLiteral("Monte Carlo trials per frequency (0: GUM only)."),
                      QStringLiteral("N"), QStringLiteral("100000")});
    parser.addOption({QStringLiteral("seed"),
                      QStringLiteral("Seed of the session's Monte Carlo (the same seed gives the "
                                     "same result)."),
                      QStringLiteral("N"), QStringLiteral("1")});
    if (auto code = parse_command_line(context, parser)) {
        return *code;
    }
    const QStringList dirs = parser.positionalArguments();
    if (dirs.size() != 1) {
        return fail(context, exit_bad_input,
                    QStringLiteral("expected one run directory, got %1 (see --help)").arg(dirs.size()));
    }
    const QString out_path = parser.value(QStringLiteral("out"));
    if (out_path.isEmpty()) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--out FILE is required: where to write the result"));
    }
    const auto model = engine::parse_correction_model(parser.value(QStringLiteral("model")).toStdString());
    if (!model) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--model: ") + to_qstring(model.error().message));
    }
    QString error;
    const auto trials = unsigned_option(parser, QStringLiteral("trials"), error);
    const auto seed = unsigned_option(parser, QStringLiteral("seed"), error);
    if (!error.isEmpty()) {
        return fail(context, exit_bad_input, error);
    }

    const auto run = rig::read_run_directory(dirs.front());
    if (!run) {
        return fail(context, exit_bad_input, to_qstring(run.error().message));
    }
    auto db = open_database(context);
    if (!db) {
        return fail(context, exit_work_failed, to_qstring(db.error().message));
    }
    const store::Actor actor = analyze_actor(dirs.front());
    session::ImportOptions import_options;
    import_options.model = *model;
    import_options.seed = seed.value_or(1);
    const auto imported = session::import_run(*db, actor, *run, import_options);
    if (!imported) {
        return fail(context, exit_bad_input, to_qstring(imported.error().message));
    }

    session::EvaluationOptions options;
    options.trials = static_cast<std::size_t>(trials.value_or(100000));
    options.run_mc = options.trials > 0;
    if (!context.json) {
        options.progress = [&context](const session::EvaluationProgress& p) {
            context.err << "evaluating " << p.frequency_hz << " Hz (" << p.frequency_index + 1
                        << " of " << p.frequency_count << ")" << Qt::endl;
        };
    }
    const auto evaluation = session::evaluate_session(*db, actor, imported->session_id, options);
    if (!evaluation) {
        return fail(context, exit_work_failed, to_qstring(evaluation.error().message));
    }
    if (auto written = session::write_result_file(out_path, session::result_to_json(*evaluation));
        !written) {
        return fail(context, exit_work_failed, to_qstring(written.error().message));
    }

    QJsonArray not_evaluated;
    for (const session::NotEvaluated& ne : evaluation->not_evaluated) {
        not_evaluated.append(QJsonObject{{QStringLiteral("frequency_hz"), ne.frequency_hz},
                                         {QStringLiteral("reason"), to_qstring(ne.reason)}});
    }
    if (context.json) {
        print_json(context,
                   QJsonObject{{QStringLiteral("result"), QFileInfo(out_path).absoluteFilePath()},
                               {QStringLiteral("session_id"), static_cast<qint64>(imported->session_id)},
                               {QStringLiteral("session_uuid"), to_qstring(evaluation->session.uuid)},
                               {QStringLiteral("points_accepted"), imported->points_accepted},
                               {QStringLiteral("points_rejected"), imported->points_rejected},
                               {QStringLiteral("frequencies_evaluated"),
                                static_cast<qint64>(evaluation->frequencies.size())},
                               {QStringLiteral("not_evaluated"), not_evaluated}});
    } else {
        context.out << "analysed " << imported->points_accepted + imported->points_rejected
                    << " records (" << imported->points_rejected << " rejected) into session "
                    << imported->session_id << "; evaluated " << evaluation->frequencies.size()
                    << " of " << evaluation->session.frequencies_hz.size()
                    << " frequencies; wrote " << out_path << "\n";
        for (const session::NotEvaluated& ne : evaluation->not_evaluated) {
            context.out << "  not evaluated at " << ne.frequency_hz << " Hz: "
                        << to_qstring(ne.reason) << "\n";
        }
        context.out.flush();
    }
    return exit_success;
}

} // namespace triaxcal::cli
