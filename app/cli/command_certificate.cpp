// `triaxcal-cli certificate …`: the review workflow and the certificate, headless (review.hpp,
// certificate_issue.hpp). A calibration is named by its session id or UUID.
//
//   certificate status SESSION                      the review stage, draft, signatures
//   certificate prepare SESSION --by USER --received YYYY-MM-DD --condition TEXT
//               [--deviation TEXT]… [--remarks TEXT] [--supersedes NUMBER --reason TEXT]
//   certificate sign SESSION --meaning performed|reviewed|approved --user USER [--comment TEXT]
//   certificate issue SESSION --by USER [--out DIR]
//   certificate export NUMBER --out DIR
//   certificate key [--install KEY.pem --certificate CERT.pem]
//
// `sign` asks for the password again, as the desktop application does: it reads one line from
// standard input (never from the command line, where other users could see it). `prepare`,
// `sign` and `issue` are refused by the core as they would be in the application (roles,
// order, separation of duties, lockout, completeness).
#include "cli.hpp"

#include <triaxcal/session/certificate_issue.hpp>
#include <triaxcal/session/lab_identity.hpp>
#include <triaxcal/session/review.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/users.hpp>

#include <QDateTime>
#include <QFile>
#include <QJsonArray>

#include <cstdio>
#include <iostream>
#include <string>

namespace triaxcal::cli {

namespace {

const char* const usage =
    "Usage: triaxcal-cli [--db PATH] [--json] certificate status SESSION\n"
    "       … certificate prepare SESSION --by USER --received YYYY-MM-DD --condition TEXT\n"
    "                     [--deviation TEXT]… [--remarks TEXT] [--place TEXT]\n"
    "                     [--supersedes NUMBER --reason TEXT]\n"
    "       … certificate sign SESSION --meaning performed|reviewed|approved --user USER\n"
    "                     [--comment TEXT]   (the password is read from standard input)\n"
    "       … certificate issue SESSION --by USER [--out DIR]\n"
    "       … certificate export NUMBER --out DIR\n"
    "       … certificate key [--install KEY.pem --certificate CERT.pem]\n";

Result<std::int64_t> find_session_id(store::Database& db, const QString& text) {
    bool numeric = false;
    const qint64 id = text.toLongLong(&numeric);
    if (numeric) {
        auto s = store::get_session(db, id);
        return s ? Result<std::int64_t>(s->id) : Result<std::int64_t>(s.error());
    }
    auto s = store::find_session(db, text.toStdString());
    if (!s) {
        return s.error();
    }
    if (!*s) {
        return make_error("there is no calibration session " + text.toStdString() +
                          " (give its id or UUID)");
    }
    return (*s)->id;
}

Result<store::User> find_user_named(store::Database& db, const QString& name) {
    auto u = store::find_user(db, name.toStdString());
    if (!u) {
        return u.error();
    }
    if (!*u) {
        return make_error("there is no user " + name.toStdString());
    }
    return **u;
}

QJsonObject status_json(const session::ReviewStatus& s) {
    QJsonArray signatures;
    for (const store::Signature& sig : s.signatures) {
        signatures.append(QJsonObject{{"meaning", to_qstring(store::to_string(sig.meaning))},
                                      {"signer", to_qstring(sig.signer_name)},
                                      {"role", to_qstring(store::to_string(sig.signer_role))},
                                      {"signed_at", to_qstring(sig.signed_at)}});
    }
    QJsonObject out{
        {"stage", to_qstring(session::to_string(s.stage))},
        {"reason", to_qstring(s.reason)},
        {"draft", s.draft ? QJsonValue(to_qstring(s.draft->number)) : QJsonValue()},
        {"issued", s.issued ? QJsonValue(to_qstring(s.issued->number)) : QJsonValue()},
        {"body_sha256", to_qstring(s.body_sha256)},
        {"next", s.next ? QJsonValue(to_qstring(store::to_string(*s.next))) : QJsonValue()},
        {"signatures", signatures}};
    return out;
}

int print_status(Context& context, store::Database& db, std::int64_t session_id) {
    auto status = session::review_status(db, session_id);
    if (!status) {
        return fail(context, exit_work_failed, to_qstring(status.error().message));
    }
    if (context.json) {
        print_json(context, status_json(*status));
        return exit_success;
    }
    context.out << "stage: " << to_qstring(session::to_string(status->stage)) << '\n';
    if (!status->reason.empty()) {
        context.out << "  " << to_qstring(status->reason) << '\n';
    }
    if (status->draft) {
        context.out << "draft: " << to_qstring(status->draft->number) << '\n';
    }
    if (status->issued) {
        context.out << "issued: " << to_qstring(status->issued->number) << '\n';
    }
    for (const store::Signature& s : status->signatures) {
        context.out << to_qstring(store::to_string(s.meaning)) << ": " << to_qstring(s.signer_name)
                    << " (" << to_qstring(store::to_string(s.signer_role)) << "), "
                    << to_qstring(s.signed_at) << '\n';
    }
    context.out.flush();
    return exit_success;
}

} // namespace

int run_certificate(Context& context) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QString::fromUtf8(usage));
    parser.addPositionalArgument(QStringLiteral("action"),
                                 QStringLiteral("status, prepare, sign, issue, export or key"));
    const auto opt = [&parser](const char* name, const char* help, const char* value = nullptr) {
        parser.addOption(value ? QCommandLineOption(QLatin1String(name), QLatin1String(help),
                                                    QLatin1String(value))
                               : QCommandLineOption(QLatin1String(name), QLatin1String(help)));
    };
    opt("by", "The user who prepares or issues.", "USER");
    opt("user", "The user who signs.", "USER");
    opt("meaning", "performed, reviewed or approved.", "MEANING");
    opt("comment", "A comment recorded with the signature.", "TEXT");
    opt("received", "Date of receipt of the item.", "YYYY-MM-DD");
    opt("condition", "Condition of the item on receipt.", "TEXT");
    opt("deviation", "A deviation from the method (repeatable).", "TEXT");
    opt("remarks", "Remarks printed on the certificate.", "TEXT");
    opt("place", "Where the calibration was performed (default: the laboratory).", "TEXT");
    opt("supersedes", "The issued certificate a reissue replaces.", "NUMBER");
    opt("reason", "Why the certificate is reissued.", "TEXT");
    opt("out", "Folder for certificate.pdf and certificate.xml.", "DIR");
    opt("install", "A laboratory's own private key (PEM).", "KEY.pem");
    opt("certificate", "Its X.509 certificate (PEM).", "CERT.pem");
    if (auto code = parse_command_line(context, parser)) {
        return *code;
    }
    const QStringList args = parser.positionalArguments();
    if (args.isEmpty()) {
        return fail(context, exit_bad_input, QString::fromUtf8(usage));
    }
    const QString action = args.front();
    auto db = open_database(context);
    if (!db) {
        return fail(context, exit_bad_input, to_qstring(db.error().message));
    }
    const auto need = [&](const char* name) -> std::optional<QString> {
        if (!parser.isSet(QLatin1String(name)) || parser.value(QLatin1String(name)).isEmpty()) {
            return std::nullopt;
        }
        return parser.value(QLatin1String(name));
    };

    if (action == QLatin1String("key")) {
        if (auto key_file = need("install")) {
            auto cert_file = need("certificate");
            QFile f(cert_file.value_or(QString()));
            if (!cert_file || !f.open(QIODevice::ReadOnly)) {
                return fail(context, exit_bad_input,
                            QStringLiteral("--install needs --certificate CERT.pem, readable"));
            }
            const store::Actor actor{std::nullopt, "cli", "laboratory signing key installed"};
            if (auto ok = session::install_laboratory_key(*db, actor, *key_file,
                                                          f.readAll().toStdString());
                !ok) {
                return fail(context, exit_bad_input, to_qstring(ok.error().message));
            }
        }
        auto pem = session::laboratory_certificate(*db);
        if (!pem) {
            return fail(context, exit_work_failed, to_qstring(pem.error().message));
        }
        if (!*pem) {
            return fail(context, exit_work_failed,
                        QStringLiteral("the laboratory has no signing key yet"));
        }
        context.out << to_qstring(**pem);
        context.out.flush();
        return exit_success;
    }
    if (action == QLatin1String("export")) {
        auto out = need("out");
        if (args.size() != 2 || !out) {
            return fail(context, exit_bad_input, QStringLiteral("export NUMBER --out DIR"));
        }
        auto c = store::find_certificate(*db, args[1].toStdString());
        if (!c || !*c) {
            return fail(context, exit_bad_input,
                        QStringLiteral("there is no certificate %1").arg(args[1]));
        }
        if (auto ok = session::export_certificate(*db, **c, *out); !ok) {
            return fail(context, exit_work_failed, to_qstring(ok.error().message));
        }
        return exit_success;
    }
    if (args.size() != 2) {
        return fail(context, exit_bad_input, QString::fromUtf8(usage));
    }
    auto session_id = find_session_id(*db, args[1]);
    if (!session_id) {
        return fail(context, exit_bad_input, to_qstring(session_id.error().message));
    }
    if (action == QLatin1String("status")) {
        return print_status(context, *db, *session_id);
    }
    if (action == QLatin1String("prepare")) {
        auto by = find_user_named(*db, need("by").value_or(QString()));
        if (!by) {
            return fail(context, exit_bad_input,
                        QStringLiteral("--by: ") + to_qstring(by.error().message));
        }
        session::DraftRequest request;
        request.session_id = *session_id;
        request.details.received_on = need("received").value_or(QString()).toStdString();
        request.details.item_condition = need("condition").value_or(QString()).toStdString();
        for (const QString& d : parser.values(QStringLiteral("deviation"))) {
            request.details.deviations.push_back(d.toStdString());
        }
        request.details.remarks = need("remarks").value_or(QString()).toStdString();
        request.details.place = need("place").value_or(QString()).toStdString();
        if (auto number = need("supersedes")) {
            auto old = store::find_certificate(*db, number->toStdString());
            if (!old || !*old) {
                return fail(
                    context, exit_bad_input,
                    QStringLiteral("--supersedes: there is no certificate %1").arg(*number));
            }
            request.supersedes_id = (*old)->id;
            request.reissue_reason = need("reason").value_or(QString()).toStdString();
        }
        auto draft = session::prepare_certificate_draft(*db, by->id, request);
        if (!draft) {
            return fail(context, exit_work_failed, to_qstring(draft.error().message));
        }
        return print_status(context, *db, *session_id);
    }
    if (action == QLatin1String("sign")) {
        auto meaning =
            store::parse_signature_meaning(need("meaning").value_or(QString()).toStdString());
        if (!meaning) {
            return fail(context, exit_bad_input,
                        QStringLiteral("--meaning: ") + to_qstring(meaning.error().message));
        }
        const auto user = need("user");
        if (!user) {
            return fail(context, exit_bad_input, QStringLiteral("--user USER is required"));
        }
        std::string password;
        std::getline(std::cin, password);
        auto signature = session::sign(*db,
                                       {*session_id, *meaning, user->toStdString(),
                                        need("comment").value_or(QString()).toStdString()},
                                       password, QDateTime::currentDateTimeUtc());
        if (!signature) {
            return fail(context, exit_work_failed, to_qstring(signature.error().message));
        }
        return print_status(context, *db, *session_id);
    }
    if (action == QLatin1String("issue")) {
        auto by = find_user_named(*db, need("by").value_or(QString()));
        if (!by) {
            return fail(context, exit_bad_input,
                        QStringLiteral("--by: ") + to_qstring(by.error().message));
        }
        auto key = session::laboratory_key(*db);
        if (!key) {
            return fail(context, exit_work_failed, to_qstring(key.error().message));
        }
        auto issued = session::issue_certificate(*db, by->id, *session_id, *key);
        if (!issued) {
            return fail(context, exit_work_failed, to_qstring(issued.error().message));
        }
        if (auto out = need("out")) {
            if (auto ok = session::export_certificate(*db, issued->certificate, *out); !ok) {
                return fail(context, exit_work_failed, to_qstring(ok.error().message));
            }
        }
        if (context.json) {
            print_json(context, {{"certificate", to_qstring(issued->certificate.number)},
                                 {"content_sha256",
                                  to_qstring(issued->certificate.content_sha256.value_or(""))}});
        } else {
            context.out << "issued certificate " << to_qstring(issued->certificate.number) << '\n';
            context.out.flush();
        }
        return exit_success;
    }
    return fail(context, exit_bad_input,
                QStringLiteral("unknown action '%1'\n").arg(action) + QString::fromUtf8(usage));
}

} // namespace triaxcal::cli
