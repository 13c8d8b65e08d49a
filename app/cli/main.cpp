// triaxcal-cli: the headless entry point. Global options (--db PATH, --json) may stand before or
// after the command name (FORMATS.md §1); everything else belongs to the command.
#include "cli.hpp"

#include <QCoreApplication>
#include <QGuiApplication>

#include <cstdio>
#include <memory>
#include <string_view>

namespace {

using triaxcal::cli::Context;

struct CommandEntry {
    const char* name;
    const char* summary;
    int (*run)(Context&);
};

constexpr CommandEntry commands[] = {
    {"fit", "sine approximation of one signal file (WAV or CSV)", triaxcal::cli::run_fit},
    {"correct", "corrected axis accelerations of a mounting for given plane phasors",
     triaxcal::cli::run_correct},
    {"mems", "record a MEMS board over its serial protocol TXB/1 to a raw file",
     triaxcal::cli::run_mems},
    {"demo", "a complete calibration on the simulated rig (resumes an interrupted one)",
     triaxcal::cli::run_demo},
    {"analyze", "evaluate a recorded run directory into a result file",
     triaxcal::cli::run_analyze},
    {"certificate", "review, sign, issue and export certificates (status, prepare, sign, …)",
     triaxcal::cli::run_certificate},
    {"uncertainty", "the uncertainty workbench: GUM and Monte Carlo over a model file",
     triaxcal::cli::run_uncertainty},
    {"verify", "check a certificate (PDF or DCC XML) against its signature and the database",
     triaxcal::cli::run_verify},
    {"db", "database integrity check, online backup, audit trail", triaxcal::cli::run_db},
};

void print_usage(QTextStream& stream) {
    stream << "Usage: triaxcal-cli [--db PATH] [--json] <command> [options]\n\n"
              "Commands:\n";
    for (const auto& c : commands) {
        stream << "  " << QString::fromLatin1(c.name).leftJustified(12) << c.summary << '\n';
    }
    stream << "\nRun 'triaxcal-cli <command> --help' for a command's options.\n"
              "Exit status: 0 success, 1 the work failed, 2 bad usage or bad input.\n";
    stream.flush();
}

/// Whether the command (the first argument that is neither an option nor --db's value) renders
/// a PDF: demo and certificate.
bool needs_fonts(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "--db") {
            ++i;
        } else if (!a.starts_with('-')) {
            return a == "demo" || a == "certificate";
        }
    }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    // The commands that typeset a PDF certificate need a QGuiApplication for its fonts; headless,
    // on the offscreen platform unless the caller chose another. The others stay GUI-less.
    std::unique_ptr<QCoreApplication> app;
    if (needs_fonts(argc, argv)) {
        if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) {
            qputenv("QT_QPA_PLATFORM", "offscreen");
        }
        app = std::make_unique<QGuiApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    QCoreApplication::setApplicationName(QStringLiteral("triaxcal"));
    QCoreApplication::setOrganizationName(QStringLiteral("TriaxCal"));
    QCoreApplication::setApplicationVersion(QStringLiteral(TRIAXCAL_VERSION));
    QTextStream out(stdout);
    QTextStream err(stderr);

    Context context{QString(), QStringList(), false, QString(), out, err};
    QStringList rest;
    const QStringList all = QCoreApplication::arguments().mid(1);
    for (qsizetype i = 0; i < all.size(); ++i) {
        const QString& a = all[i];
        if (a == QLatin1String("--json")) {
            context.json = true;
        } else if (a == QLatin1String("--db")) {
            if (i + 1 >= all.size()) {
                err << "triaxcal-cli: --db needs a path" << Qt::endl;
                return triaxcal::cli::exit_bad_input;
            }
            context.db_path = all[++i];
        } else if (a.startsWith(QLatin1String("--db="))) {
            context.db_path = a.mid(5);
        } else if (context.command.isEmpty() && (a == QLatin1String("--version"))) {
            out << "triaxcal-cli " << TRIAXCAL_VERSION << Qt::endl;
            return triaxcal::cli::exit_success;
        } else if (context.command.isEmpty() &&
                   (a == QLatin1String("--help") || a == QLatin1String("-h"))) {
            print_usage(out);
            return triaxcal::cli::exit_success;
        } else if (context.command.isEmpty() && !a.startsWith(QLatin1Char('-'))) {
            context.command = a;
        } else {
            rest << a;
        }
    }
    if (context.command.isEmpty()) {
        print_usage(err);
        return triaxcal::cli::exit_bad_input;
    }
    context.args = rest;
    for (const auto& c : commands) {
        if (context.command == QLatin1String(c.name)) {
            return c.run(context);
        }
    }
    err << "triaxcal-cli: unknown command '" << context.command << "'\n";
    print_usage(err);
    return triaxcal::cli::exit_bad_input;
}
