// triaxcal-cli verify FILE: checks a certificate (the PDF or the DCC XML) against its signature
// and the database that issued it (FORMATS.md §1). Exit 0 only when the file is intact and the
// certificate current; 1 when anything is wrong, or when it was superseded by a reissue.
#include "cli.hpp"

#include <triaxcal/session/certificate_issue.hpp>

#include <QFile>
#include <QJsonArray>
#include <QJsonValue>

namespace triaxcal::cli {

int run_verify(Context& context) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Checks a certificate file (PDF or DCC XML): its electronic signature, "
                       "that the laboratory's key made it, and that the database issued exactly "
                       "this file. Exit 0 only if it is intact and current."));
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("certificate.pdf or certificate.xml"));
    if (auto code = parse_command_line(context, parser)) {
        return *code;
    }
    if (parser.positionalArguments().size() != 1) {
        return fail(context, exit_bad_input, QStringLiteral("expected one FILE to verify"));
    }
    const QString path = parser.positionalArguments().front();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return fail(context, exit_bad_input,
                    QStringLiteral("%1: cannot read: %2").arg(path, file.errorString()));
    }
    const QByteArray bytes = file.readAll();
    auto db = open_database(context);
    if (!db) {
        return fail(context, exit_bad_input, to_qstring(db.error().message));
    }
    auto report = session::verify_certificate_file(*db, bytes);
    if (!report) {
        return fail(context, exit_work_failed,
                    QStringLiteral("%1: %2").arg(path, to_qstring(report.error().message)));
    }
    const bool superseded = report->status == store::CertificateStatus::superseded;
    const bool ok = report->intact && !superseded;
    if (context.json) {
        QJsonArray problems;
        for (const std::string& p : report->problems) {
            problems.append(to_qstring(p));
        }
        print_json(context,
                   {{"file", path},
                    {"kind", report->kind == session::FileKind::pdf ? "pdf" : "dcc"},
                    {"intact", report->intact},
                    {"number", to_qstring(report->number)},
                    // No status for a file the database did not issue (or cannot be read).
                    {"status", report->number.empty()
                                   ? QJsonValue(QJsonValue::Null)
                                   : QJsonValue(to_qstring(store::to_string(report->status)))},
                    {"superseded_by", to_qstring(report->superseded_by)},
                    {"issued_at", to_qstring(report->issued_at)},
                    {"content_sha256", to_qstring(report->content_sha256)},
                    {"signer", to_qstring(report->signer_subject)},
                    {"earlier_key", report->earlier_key},
                    {"problems", problems}});
    } else if (ok) {
        context.out << path << ": intact: certificate " << to_qstring(report->number) << " issued "
                    << to_qstring(report->issued_at) << ", signed by "
                    << to_qstring(report->signer_subject)
                    << (report->earlier_key ? " (a key the laboratory has since replaced)" : "")
                    << '\n';
    } else {
        for (const std::string& p : report->problems) {
            context.err << path << ": " << to_qstring(p) << '\n';
        }
        if (superseded) {
            context.err << path << ": certificate " << to_qstring(report->number)
                        << " was superseded by " << to_qstring(report->superseded_by)
                        << ": use that one instead" << '\n';
        }
        context.err.flush();
    }
    context.out.flush();
    return ok ? exit_success : exit_work_failed;
}

} // namespace triaxcal::cli
