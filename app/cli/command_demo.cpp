// triaxcal-cli demo: a complete calibration on the simulated rig, headless (FORMATS.md §1): the
// planes characterised, every position swept, the evaluation (DIR/result.json), the signatures
// of the demo users and the issued certificate (DIR/certificate.pdf, DIR/certificate.xml).
#include "cli.hpp"

#include <triaxcal/session/demo.hpp>
#include <triaxcal/session/evaluation.hpp>
#include <triaxcal/session/result_json.hpp>
#include <triaxcal/session/run_export.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>

#include <cmath>

namespace triaxcal::cli {

namespace {

QString duration_text(double s) {
    const auto total = static_cast<long long>(std::llround(s));
    return total >= 60 ? QStringLiteral("%1 min %2 s").arg(total / 60).arg(total % 60)
                       : QStringLiteral("%1 s").arg(total);
}

/// --export-run: the recorded session as a run directory (FORMATS.md §2); `analyze` of it
/// reproduces the result. Attempts §2 cannot describe are listed on stderr.
std::optional<int> demo_export(Context& context, store::Database& db, std::int64_t session_id,
                               const QString& dir) {
    const auto exported = session::export_run(db, session_id, dir);
    if (!exported) {
        return fail(
            context, exit_work_failed,
            QStringLiteral("--export-run %1: %2").arg(dir, to_qstring(exported.error().message)));
    }
    for (const std::string& skipped : exported->skipped) {
        context.err << "demo: --export-run: left out " << to_qstring(skipped) << Qt::endl;
    }
    return std::nullopt;
}

/// Evaluates the completed session and writes DIR/result.json (and the run directory).
int demo_finish(Context& context, store::Database& db, std::int64_t session_id,
                const session::DemoOptions& options, const QString& out_dir,
                const QString& export_dir) {
    session::EvaluationOptions eval;
    eval.trials = options.fast ? 10'000 : 100'000;
    eval.progress = [&context](const session::EvaluationProgress& p) {
        context.err << "demo: evaluating " << p.frequency_hz << " Hz (" << p.frequency_index + 1
                    << " of " << p.frequency_count << ")" << Qt::endl;
    };
    const store::Actor actor{std::nullopt, "demo", "evaluation of the demo calibration"};
    auto evaluation = session::evaluate_session(db, actor, session_id, eval);
    if (!evaluation) {
        return fail(context, exit_work_failed, to_qstring(evaluation.error().message));
    }
    const QJsonObject result = session::result_to_json(*evaluation);
    const QString result_path = out_dir + QStringLiteral("/result.json");
    if (auto ok = session::write_result_file(result_path, result); !ok) {
        return fail(context, exit_work_failed, to_qstring(ok.error().message));
    }
    QJsonObject summary{{"result", result_path},
                        {"session", QString::fromStdString(evaluation->session.uuid)},
                        {"frequencies", static_cast<int>(evaluation->frequencies.size())},
                        {"not_evaluated", static_cast<int>(evaluation->not_evaluated.size())},
                        {"points", static_cast<int>(evaluation->points.size())},
                        {"rejected", static_cast<int>(evaluation->rejected.size())}};
    if (!export_dir.isEmpty()) {
        if (auto code = demo_export(context, db, session_id, export_dir)) {
            return *code;
        }
        summary.insert(QStringLiteral("run_directory"), QFileInfo(export_dir).absoluteFilePath());
    }
    context.err << "demo: signing (demo-operator, demo-metrologist) and issuing the certificate"
                << Qt::endl;
    auto issued = session::certify_demo(db, session_id);
    if (!issued) {
        return fail(context, exit_work_failed,
                    QStringLiteral("the certificate: ") + to_qstring(issued.error().message));
    }
    if (auto ok = session::export_certificate(db, issued->certificate, out_dir); !ok) {
        return fail(context, exit_work_failed, to_qstring(ok.error().message));
    }
    summary.insert(QStringLiteral("certificate"), to_qstring(issued->certificate.number));
    summary.insert(QStringLiteral("certificate_pdf"), out_dir + QStringLiteral("/certificate.pdf"));
    summary.insert(QStringLiteral("certificate_xml"), out_dir + QStringLiteral("/certificate.xml"));
    if (context.json) {
        print_json(context, summary);
    } else {
        context.out << "result: " << result_path << '\n'
                    << "certificate " << to_qstring(issued->certificate.number) << ": " << out_dir
                    << "/certificate.pdf, " << out_dir << "/certificate.xml" << '\n';
        context.out.flush();
    }
    return evaluation->not_evaluated.empty() ? exit_success : exit_work_failed;
}

} // namespace

int run_demo(Context& context) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("A complete calibration on the simulated rig: characterise the planes, "
                       "sweep every position, evaluate, sign with the demo users and issue the "
                       "certificate; writes DIR/result.json, DIR/certificate.pdf and "
                       "DIR/certificate.xml. Run again with the same database and --out, it "
                       "resumes an interrupted session."));
    parser.addOption(
        {QStringLiteral("out"), QStringLiteral("Output folder."), QStringLiteral("DIR")});
    parser.addOption({QStringLiteral("seed"),
                      QStringLiteral("Seed of the simulated bench (default 1)."),
                      QStringLiteral("N"), QStringLiteral("1")});
    parser.addOption({QStringLiteral("fast"),
                      QStringLiteral("Four frequencies (10, 80, 630, 2500 Hz) instead of the "
                                     "1/3-octave sweep 5 Hz-3150 Hz, 10^4 Monte Carlo trials.")});
    parser.addOption({QStringLiteral("model"),
                      QStringLiteral("Correction model: rotation (default) or imeko2020."),
                      QStringLiteral("MODEL"), QStringLiteral("rotation")});
    parser.addOption(
        {QStringLiteral("export-run"),
         QStringLiteral("Also write the recorded run as a run directory (FORMATS.md §2)."),
         QStringLiteral("RUN_DIR")});
    if (auto code = parse_command_line(context, parser)) {
        return *code;
    }
    if (!parser.isSet(QStringLiteral("out"))) {
        return fail(context, exit_bad_input, QStringLiteral("--out DIR is required"));
    }
    session::DemoOptions options;
    bool ok = false;
    options.seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--seed: expected a non-negative integer, got '%1'")
                        .arg(parser.value(QStringLiteral("seed"))));
    }
    options.fast = parser.isSet(QStringLiteral("fast"));
    auto model =
        engine::parse_correction_model(parser.value(QStringLiteral("model")).toStdString());
    if (!model) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--model: ") + to_qstring(model.error().message));
    }
    options.model = *model;
    const QString out_dir = QFileInfo(parser.value(QStringLiteral("out"))).absoluteFilePath();
    if (!QDir().mkpath(out_dir)) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--out: cannot create the folder ") + out_dir);
    }
    options.tag = out_dir.toStdString();
    // A completed session without its files (stopped while evaluating or certifying) is taken
    // up again; with the certificate there, the same command calibrates anew.
    options.reuse_completed =
        !QFileInfo::exists(out_dir + QStringLiteral("/result.json")) ||
        !QFileInfo::exists(out_dir + QStringLiteral("/certificate.xml"));

    auto db = open_database(context);
    if (!db) {
        return fail(context, exit_bad_input, to_qstring(db.error().message));
    }
    session::SequencerHooks hooks;
    hooks.message = [&context](const std::string& line) {
        context.err << "demo: " << to_qstring(line) << Qt::endl;
    };
    hooks.progress = [&context](const session::Progress& p) {
        QString line = QStringLiteral("demo: [%1/%2] %3: %4")
                           .arg(p.done)
                           .arg(p.total)
                           .arg(to_qstring(p.stage), to_qstring(p.point));
        if (p.remaining_s) {
            line += QStringLiteral(", about %1 left").arg(duration_text(*p.remaining_s));
        }
        context.err << line << Qt::endl;
    };
    session::SequencerControl control;
    auto run = session::run_demo(*db, options, hooks, control);
    if (!run) {
        return fail(context, exit_work_failed, to_qstring(run.error().message));
    }
    if (run->report.outcome != session::RunOutcome::completed) {
        return fail(context, exit_work_failed,
                    QStringLiteral("the session stopped: %1; run the same command again to resume")
                        .arg(to_qstring(run->report.reason)));
    }
    return demo_finish(context, *db, run->session_id, options, out_dir,
                       parser.value(QStringLiteral("export-run")));
}

} // namespace triaxcal::cli
