// From certificate draft to issued, signed files, and their verification (certificate_issue.hpp).
#include <triaxcal/session/certificate_issue.hpp>

#include <triaxcal/report/dcc.hpp>
#include <triaxcal/report/pdf_certificate.hpp>
#include <triaxcal/report/pdf_signature.hpp>
#include <triaxcal/report/xml_signature.hpp>
#include <triaxcal/session/lab_identity.hpp>
#include <triaxcal/session/review.hpp>
#include <triaxcal/store/raw_records.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/users.hpp>

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <algorithm>
#include <cstdio>
#include <optional>

namespace triaxcal::session {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

std::string compact(const QJsonObject& o) {
    return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}

QJsonObject details_json(const CertificateDetails& d) {
    QJsonArray deviations;
    for (const std::string& line : d.deviations) {
        deviations.append(q(line));
    }
    return {{"received_on", q(d.received_on)},
            {"item_condition", q(d.item_condition)},
            {"deviations", deviations},
            {"remarks", q(d.remarks)},
            {"place", q(d.place)}};
}

CertificateDetails details_from_json(const std::string& text) {
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
    CertificateDetails d;
    d.received_on = o.value("received_on").toString().toStdString();
    d.item_condition = o.value("item_condition").toString().toStdString();
    for (const QJsonValue& v : o.value("deviations").toArray()) {
        d.deviations.push_back(v.toString().toStdString());
    }
    d.remarks = o.value("remarks").toString().toStdString();
    d.place = o.value("place").toString().toStdString();
    return d;
}

std::string printed_name(const store::User& user) {
    return user.full_name.empty() ? user.username : user.full_name;
}

/// The user `id`, active and in one of `roles`, or an error saying who may do `what`.
Result<store::User> require_role(store::Database& db, std::int64_t id,
                                 std::initializer_list<store::Role> roles, const std::string& what,
                                 const char* who_may) {
    auto user = store::get_user(db, id);
    if (!user) {
        return user.error();
    }
    bool allowed = false;
    for (store::Role r : roles) {
        allowed = allowed || user->role == r;
    }
    if (!user->active || !allowed) {
        return make_error(printed_name(*user) + " cannot " + what + ": only " + who_may + " can");
    }
    return user;
}

/// "TXC-2026-0007": the next free number of the year.
Result<std::string> next_number(store::Database& db) {
    const std::string prefix = "TXC-" + db.today().substr(0, 4) + "-";
    for (int n = 1; n < 100000; ++n) {
        char digits[16];
        std::snprintf(digits, sizeof digits, "%04d", n);
        auto taken = store::find_certificate(db, prefix + digits);
        if (!taken) {
            return taken.error();
        }
        if (!*taken) {
            return prefix + digits;
        }
    }
    return make_error("no certificate number is free in " + prefix + "*");
}

} // namespace

Result<CertificateDetails> certificate_details(store::Database& db, std::int64_t session_id) {
    auto certificates = store::list_certificates(db, session_id);
    if (!certificates) {
        return certificates.error();
    }
    // The latest draft's, else the latest issued one's (a reissue starts from what was said).
    for (auto it = certificates->rbegin(); it != certificates->rend(); ++it) {
        if (it->details_json != "{}") {
            return details_from_json(it->details_json);
        }
    }
    auto session = store::get_session(db, session_id);
    if (!session) {
        return session.error();
    }
    CertificateDetails d;
    d.received_on = session->created_at.substr(0, 10);
    return d;
}

Result<report::CertificateContent> stored_content(const store::Certificate& certificate) {
    const QJsonDocument doc =
        QJsonDocument::fromJson(QByteArray::fromStdString(certificate.content_json));
    auto content = report::content_from_json(doc.object());
    if (!content) {
        return make_error("certificate " + certificate.number + ": " + content.error().message);
    }
    return content;
}

Result<store::Certificate> prepare_certificate_draft(store::Database& db, std::int64_t by_user_id,
                                                     const DraftRequest& request) {
    auto session = store::get_session(db, request.session_id);
    if (!session) {
        return session.error();
    }
    const std::string what = "prepare the certificate of calibration " + session->uuid;
    auto user = require_role(db, by_user_id,
                             {store::Role::operator_, store::Role::metrologist,
                              store::Role::administrator},
                             what, "an active user");
    if (!user) {
        return user.error();
    }
    if (user->role == store::Role::operator_ && user->id != session->operator_id) {
        return make_error(printed_name(*user) + " cannot " + what +
                          ": an operator prepares only the calibrations they performed");
    }
    if (session->state != store::SessionState::completed) {
        return make_error("cannot " + what + ": the calibration is " +
                          std::string(store::to_string(session->state)) +
                          "; complete it and evaluate it first");
    }
    auto status = review_status(db, request.session_id);
    if (!status) {
        return status.error();
    }
    if (status->issued && !request.supersedes_id) {
        return make_error("certificate " + status->issued->number +
                          " was issued for this calibration: a correction is a reissue that "
                          "supersedes it, with the reason");
    }
    if (request.supersedes_id && request.reissue_reason.find_first_not_of(" \t\n") ==
                                     std::string::npos) {
        return make_error("a reissue needs the reason of the correction");
    }
    auto content = certificate_body(db, request.session_id, request.details);
    if (!content) {
        return content.error();
    }
    if (request.supersedes_id) {
        auto old = store::get_certificate(db, *request.supersedes_id);
        if (!old) {
            return old.error();
        }
        if (old->session_id != request.session_id) {
            return make_error("certificate " + old->number +
                              " is of another calibration: a reissue supersedes a certificate "
                              "of the same calibration");
        }
        content->supersedes_number = old->number;
        content->supersedes_reason = request.reissue_reason;
    }
    const store::Actor actor{user->id, user->username, "certificate draft for review"};
    return db.transaction([&]() -> Result<store::Certificate> {
        std::string number;
        if (status->draft) {
            number = status->draft->number; // a draft keeps its number when prepared again
            if (auto gone = store::delete_draft_certificate(db, actor, status->draft->id); !gone) {
                return gone.error();
            }
        } else {
            auto next = next_number(db);
            if (!next) {
                return next.error();
            }
            number = *next;
        }
        content->number = number;
        const auto missing = report::check_completeness(*content, report::Completeness::body);
        if (!missing.empty()) {
            return make_error("the certificate cannot be prepared: it lacks " +
                              report::describe_missing(missing));
        }
        store::Certificate draft;
        draft.number = number;
        draft.session_id = request.session_id;
        draft.result_revision = content->result_revision;
        draft.supersedes_id = request.supersedes_id;
        draft.reissue_reason = request.reissue_reason;
        auto id = store::create_certificate(db, actor, draft);
        if (!id) {
            return id.error();
        }
        if (auto set = store::set_certificate_content(db, actor, *id,
                                                      compact(report::body_json(*content)),
                                                      report::body_sha256(*content),
                                                      compact(details_json(request.details)));
            !set) {
            return set.error();
        }
        return store::get_certificate(db, *id);
    });
}

Result<QByteArray> draft_pdf(store::Database& db, std::int64_t session_id) {
    auto status = review_status(db, session_id);
    if (!status) {
        return status.error();
    }
    if (!status->draft) {
        return make_error("calibration " + std::to_string(session_id) +
                          " has no certificate draft: prepare it first");
    }
    auto content = stored_content(*status->draft);
    if (!content) {
        return content.error();
    }
    for (const store::Signature& s : status->signatures) {
        content->signatures.push_back({std::string(store::to_string(s.meaning)), s.signer_name,
                                       std::string(store::to_string(s.signer_role)),
                                       s.signed_at});
    }
    report::PdfOptions options;
    options.watermark = "DRAFT - not valid as a certificate";
    options.creation_time_utc = db.now();
    return report::render_certificate_pdf(*content, options);
}

Result<IssuedFiles> issue_certificate(store::Database& db, std::int64_t by_user_id,
                                      std::int64_t session_id, const report::LabKey& key) {
    auto status = review_status(db, session_id);
    if (!status) {
        return status.error();
    }
    const std::string what = "issue the certificate";
    auto issuer = require_role(db, by_user_id, {store::Role::metrologist}, what,
                               "an active metrologist");
    if (!issuer) {
        return issuer.error();
    }
    if (status->stage != ReviewStage::approved) {
        return make_error("cannot " + what + ": " +
                          (status->stage == ReviewStage::not_ready
                               ? status->reason
                               : status->stage == ReviewStage::issued
                                     ? std::string("it is already issued")
                                     : "it awaits the signature '" +
                                           std::string(store::to_string(*status->next)) + "'"));
    }
    auto content = stored_content(*status->draft);
    if (!content) {
        return content.error();
    }
    if (report::body_sha256(*content) != status->body_sha256) {
        return make_error("certificate draft " + status->draft->number +
                          ": its content no longer matches its hash; prepare the draft again "
                          "and run `db check`");
    }
    const std::string issued_at = db.now();
    for (const store::Signature& s : status->signatures) {
        content->signatures.push_back({std::string(store::to_string(s.meaning)), s.signer_name,
                                       std::string(store::to_string(s.signer_role)),
                                       s.signed_at});
        if (s.meaning == store::SignatureMeaning::approved) {
            content->authorised_by = s.signer_name;
            content->authorised_by_role = std::string(store::to_string(s.signer_role));
        }
    }
    content->issued_on = issued_at.substr(0, 10);
    content->issued_by = printed_name(*issuer);
    const auto missing = report::check_completeness(*content, report::Completeness::issued);
    if (!missing.empty()) {
        return make_error("the certificate cannot be issued: it lacks " +
                          report::describe_missing(missing));
    }
    const std::string number = content->number;
    report::PdfOptions pdf_options;
    pdf_options.creation_time_utc = issued_at;
    auto pdf = report::render_certificate_pdf(*content, pdf_options);
    if (!pdf) {
        return make_error("certificate " + number + ": the PDF: " + pdf.error().message);
    }
    auto signed_pdf = report::sign_pdf(
        *pdf, key, {content->laboratory.name, "Calibration certificate " + number + " issued",
                    content->place, issued_at});
    if (!signed_pdf) {
        return make_error("certificate " + number + ": signing the PDF: " +
                          signed_pdf.error().message);
    }
    auto xml = report::write_dcc(*content);
    if (!xml) {
        return make_error("certificate " + number + ": the DCC: " + xml.error().message);
    }
    if (auto valid = report::validate_dcc(*xml); !valid) {
        return make_error("certificate " + number +
                          ": the DCC does not pass the DCC 3.1.2 schema: " + valid.error().message);
    }
    auto signed_xml = report::sign_dcc(*xml, key);
    if (!signed_xml) {
        return make_error("certificate " + number + ": signing the DCC: " +
                          signed_xml.error().message);
    }
    if (auto valid = report::validate_dcc(*signed_xml); !valid) {
        return make_error("certificate " + number +
                          ": the signed DCC does not pass the DCC 3.1.2 schema: " +
                          valid.error().message);
    }
    store::IssuedCertificate issued;
    issued.content_json = compact(report::content_json(*content));
    issued.content_sha256 = report::content_sha256(*content);
    issued.pdf = *signed_pdf;
    issued.xml = QByteArray::fromStdString(*signed_xml);
    issued.issued_at = issued_at;
    const store::Actor actor{issuer->id, issuer->username, "certificate " + number + " issued"};
    if (auto ok = store::issue_certificate(db, actor, status->draft->id, issuer->id, issued); !ok) {
        return ok.error();
    }
    auto stored = store::get_certificate(db, status->draft->id);
    if (!stored) {
        return stored.error();
    }
    return IssuedFiles{*stored, issued.pdf, issued.xml};
}

Result<bool> export_certificate(store::Database& db, const store::Certificate& certificate,
                                const QString& dir, const QString& base) {
    if (certificate.status == store::CertificateStatus::draft || !certificate.pdf_sha256 ||
        !certificate.xml_sha256) {
        return make_error("certificate " + certificate.number +
                          " is a draft: only an issued certificate has files");
    }
    if (!QDir().mkpath(dir)) {
        return make_error("cannot create the folder " + dir.toStdString());
    }
    const std::pair<const std::string*, QString> files[] = {
        {&*certificate.pdf_sha256, base + QStringLiteral(".pdf")},
        {&*certificate.xml_sha256, base + QStringLiteral(".xml")}};
    for (const auto& [sha, name] : files) {
        auto bytes = store::read_raw_record(db, *sha);
        if (!bytes) {
            return make_error("certificate " + certificate.number + ": " + bytes.error().message);
        }
        const QString path = QDir(dir).filePath(name);
        QSaveFile out(path);
        if (!out.open(QIODevice::WriteOnly) || out.write(*bytes) != bytes->size() ||
            !out.commit()) {
            return make_error("cannot write " + path.toStdString() + ": " +
                              out.errorString().toStdString());
        }
    }
    return true;
}

Result<VerifyReport> verify_certificate_file(store::Database& db, const QByteArray& bytes) {
    VerifyReport report;
    report.kind = bytes.startsWith("%PDF-") ? FileKind::pdf : FileKind::dcc;
    std::string signer_pem;
    std::string stated_sha;
    std::string stated_number;
    if (report.kind == FileKind::pdf) {
        auto check = report::verify_pdf_signature(bytes);
        if (!check) {
            report.problems.push_back("the PDF's signature: " + check.error().message);
        } else {
            report.signer_subject = check->signer_subject;
            signer_pem = check->certificate_pem;
        }
    } else {
        const std::string xml = bytes.toStdString();
        auto check = report::verify_dcc_signature(xml);
        if (!check) {
            report.problems.push_back("the DCC's signature: " + check.error().message);
        } else {
            report.signer_subject = check->signer_subject;
            signer_pem = check->certificate_pem;
        }
        if (auto valid = report::validate_dcc(xml); !valid) {
            report.problems.push_back("the DCC does not pass the DCC 3.1.2 schema: " +
                                      valid.error().message);
        }
        if (auto identity = report::read_dcc_identity(xml)) {
            stated_number = identity->number;
            stated_sha = identity->content_sha256;
        } else {
            report.problems.push_back(identity.error().message);
        }
    }
    // The laboratory's current key, or one it replaced: a key change does not make the
    // certificates issued before it unverifiable.
    auto ours = laboratory_certificates(db);
    if (!ours) {
        return ours.error();
    }
    if (!signer_pem.empty()) {
        const auto fingerprint = [](const std::string& pem) -> std::optional<std::string> {
            auto summary = report::summarize_certificate(pem);
            return summary ? std::optional<std::string>(summary->fingerprint_sha256)
                           : std::nullopt;
        };
        const auto signer = fingerprint(signer_pem);
        const auto match =
            signer ? std::find_if(ours->begin(), ours->end(),
                                  [&](const std::string& pem) { return fingerprint(pem) == signer; })
                   : ours->end();
        if (match == ours->end()) {
            report.problems.push_back(
                "it is not signed with this laboratory's key (signer: " + report.signer_subject +
                ")");
        } else {
            report.earlier_key = match != ours->begin();
        }
    }
    const std::string sha = report::sha256_hex(bytes);
    auto found = store::find_certificate_by_file(db, sha);
    if (!found) {
        return found.error();
    }
    if (!*found) {
        report.problems.push_back("this database issued no certificate with this exact file "
                                  "(SHA-256 " + sha + "): it was changed, or it comes from "
                                  "another database");
    } else {
        const store::Certificate& c = **found;
        report.number = c.number;
        report.status = c.status;
        report.issued_at = c.issued_at.value_or("");
        report.content_sha256 = c.content_sha256.value_or("");
        if (c.content_sha256 != report::sha256_hex(QByteArray::fromStdString(c.content_json))) {
            report.problems.push_back("the database's record of certificate " + c.number +
                                      " no longer hashes to its content: run `db check`");
        }
        if (report.kind == FileKind::dcc &&
            (stated_number != c.number || stated_sha != report.content_sha256)) {
            report.problems.push_back("the DCC states another number or content hash than the "
                                      "database's certificate " + c.number);
        }
        if (c.status == store::CertificateStatus::superseded) {
            auto all = store::list_certificates(db, c.session_id);
            if (all) {
                for (const store::Certificate& other : *all) {
                    if (other.supersedes_id == c.id) {
                        report.superseded_by = other.number;
                    }
                }
            }
        }
    }
    report.intact = report.problems.empty();
    return report;
}

} // namespace triaxcal::session
