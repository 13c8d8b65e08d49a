// Running the real triaxcal-cli binary (TRIAXCAL_CLI, set by CMake) from a test: its exit code,
// stdout and stderr, and its --json output as an object.
#pragma once

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QtGlobal>

namespace triaxcal::test {

struct Run {
    int exit_code = -1; ///< -1 when the program crashed or was killed
    QByteArray out;
    QString err;
};

/// Runs the CLI; one that does not finish within `timeout_ms` is killed (exit_code -1).
inline Run run_cli(const QStringList& args, int timeout_ms = 120000) {
    QProcess p;
    p.start(QStringLiteral(TRIAXCAL_CLI), args);
    if (!p.waitForFinished(timeout_ms)) {
        p.kill();
        p.waitForFinished();
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            QString::fromUtf8(p.readAllStandardError())};
}

/// The run's stdout as a JSON object, or an empty one (with a warning showing what it was).
inline QJsonObject parse_json(const Run& run) {
    QJsonParseError error{};
    const auto doc = QJsonDocument::fromJson(run.out, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject()) {
        qWarning("not a JSON object: %s\nstderr: %s", run.out.constData(), qPrintable(run.err));
        return {};
    }
    return doc.object();
}

} // namespace triaxcal::test
