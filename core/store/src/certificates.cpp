// Certificates and signatures (certificates.hpp).
#include "sql.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/certificates.hpp>
#include <triaxcal/store/raw_records.hpp>

namespace triaxcal::store {

using namespace detail;

std::string_view to_string(CertificateStatus status) {
    switch (status) {
    case CertificateStatus::draft:
        return "draft";
    case CertificateStatus::issued:
        return "issued";
    case CertificateStatus::superseded:
        return "superseded";
    }
    return "draft";
}

std::string_view to_string(SignatureMeaning meaning) {
    switch (meaning) {
    case SignatureMeaning::performed:
        return "performed";
    case SignatureMeaning::reviewed:
        return "reviewed";
    case SignatureMeaning::approved:
        return "approved";
    }
    return "performed";
}

Result<SignatureMeaning> parse_signature_meaning(std::string_view text) {
    for (SignatureMeaning m :
         {SignatureMeaning::performed, SignatureMeaning::reviewed, SignatureMeaning::approved}) {
        if (text == to_string(m)) {
            return m;
        }
    }
    return make_error("unknown signature meaning '" + std::string(text) +
                      "': expected performed, reviewed or approved");
}

namespace {

const QString certificate_columns = QStringLiteral(
    "SELECT id, number, session_id, result_revision, status, supersedes_id, reissue_reason, "
    "pdf_sha256, xml_sha256, issued_at, issued_by, created_at, content_json, content_sha256, "
    "details_json FROM certificates");

Result<std::vector<Certificate>> read_certificates(Result<QSqlQuery> q) {
    if (!q) {
        return q.error();
    }
    std::vector<Certificate> out;
    while (q->next()) {
        Certificate c;
        c.id = q->value(0).toLongLong();
        c.number = str(q->value(1));
        c.session_id = q->value(2).toLongLong();
        c.result_revision = static_cast<int>(q->value(3).toLongLong());
        const std::string status = str(q->value(4));
        c.status = status == "issued"       ? CertificateStatus::issued
                   : status == "superseded" ? CertificateStatus::superseded
                                            : CertificateStatus::draft;
        c.supersedes_id = opt_int(q->value(5));
        c.reissue_reason = str(q->value(6));
        c.pdf_sha256 = opt_str(q->value(7));
        c.xml_sha256 = opt_str(q->value(8));
        c.issued_at = opt_str(q->value(9));
        c.issued_by = opt_int(q->value(10));
        c.created_at = str(q->value(11));
        c.content_json = str(q->value(12));
        c.content_sha256 = opt_str(q->value(13));
        c.details_json = str(q->value(14));
        out.push_back(std::move(c));
    }
    return out;
}

Result<std::optional<Certificate>> first(Result<std::vector<Certificate>> all) {
    if (!all) {
        return all.error();
    }
    if (all->empty()) {
        return std::optional<Certificate>{};
    }
    return std::optional<Certificate>{all->front()};
}

Result<bool> check_hash(const std::optional<std::string>& sha, const char* field,
                        const std::string& what) {
    if (sha && !RawStore::is_valid_hash(*sha)) {
        return make_error(what + ": " + field + " '" + *sha +
                          "' is not a SHA-256 (64 lowercase hex digits)");
    }
    return true;
}

} // namespace

Result<std::int64_t> create_certificate(Database& db, const Actor& actor, const Certificate& d) {
    const std::string what = "creating certificate " + d.number;
    if (auto ok = require_text(d.number, "number", what); !ok) {
        return ok.error();
    }
    if (d.supersedes_id && d.reissue_reason.empty()) {
        return make_error(what + ": a certificate that supersedes another needs the reason of "
                                 "the reissue");
    }
    for (auto r : {check_hash(d.pdf_sha256, "pdf_sha256", what),
                   check_hash(d.xml_sha256, "xml_sha256", what)}) {
        if (!r) {
            return r.error();
        }
    }
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    return db.transaction([&]() -> Result<std::int64_t> {
        auto rows = query_int(db.connection(), what,
                              QStringLiteral("SELECT count(*) FROM results WHERE session_id = ? "
                                             "AND revision = ?"),
                              {var(d.session_id), var(d.result_revision)});
        if (!rows) {
            return rows.error();
        }
        if (*rows == 0) {
            return make_error(what + ": session " + std::to_string(d.session_id) +
                              " has no results of revision " + std::to_string(d.result_revision));
        }
        if (d.supersedes_id) {
            auto old = get_certificate(db, *d.supersedes_id);
            if (!old) {
                return make_error(what + ": " + old.error().message);
            }
            if (old->status != CertificateStatus::issued) {
                return make_error(what + ": certificate " + old->number + " is " +
                                  std::string(to_string(old->status)) +
                                  "; only an issued certificate can be superseded");
            }
        }
        return audited_insert(
            db, actor, what, "certificates",
            QStringLiteral("INSERT INTO certificates (number, session_id, result_revision, status, "
                           "supersedes_id, reissue_reason, pdf_sha256, xml_sha256, created_at) "
                           "VALUES (?, ?, ?, 'draft', ?, ?, ?, ?, ?)"),
            {var(d.number), var(d.session_id), var(d.result_revision), var(d.supersedes_id),
             var(d.reissue_reason), var(d.pdf_sha256), var(d.xml_sha256), var(db.now())});
    });
}

Result<bool> set_certificate_files(Database& db, const Actor& actor, std::int64_t certificate_id,
                                   const std::optional<std::string>& pdf_sha256,
                                   const std::optional<std::string>& xml_sha256) {
    const std::string what = "setting the files of certificate " + std::to_string(certificate_id);
    for (auto r :
         {check_hash(pdf_sha256, "pdf_sha256", what), check_hash(xml_sha256, "xml_sha256", what)}) {
        if (!r) {
            return r;
        }
    }
    return audited_update(db, actor, what, "certificates", "certificate", certificate_id,
                          [&]() -> Result<bool> {
                              auto q = run(db, what,
                                           QStringLiteral("UPDATE certificates SET pdf_sha256 = ?, "
                                                          "xml_sha256 = ? WHERE id = ?"),
                                           {var(pdf_sha256), var(xml_sha256), var(certificate_id)});
                              return q ? Result<bool>(true) : Result<bool>(q.error());
                          });
}

Result<bool> set_certificate_content(Database& db, const Actor& actor, std::int64_t certificate_id,
                                     std::string_view content_json, std::string_view content_sha256,
                                     std::string_view details_json) {
    const std::string what = "setting the content of certificate " + std::to_string(certificate_id);
    if (auto ok = check_hash(std::string(content_sha256), "content_sha256", what); !ok) {
        return ok;
    }
    return audited_update(db, actor, what, "certificates", "certificate", certificate_id,
                          [&]() -> Result<bool> {
                              auto q = run(db, what,
                                           QStringLiteral("UPDATE certificates SET content_json "
                                                          "= ?, content_sha256 = ?, details_json "
                                                          "= ? WHERE id = ? AND status = 'draft'"),
                                           {var(content_json), var(content_sha256),
                                            var(details_json), var(certificate_id)});
                              if (!q) {
                                  return q.error();
                              }
                              if (q->numRowsAffected() != 1) {
                                  return make_error(what + ": only a draft's content can be set");
                              }
                              return true;
                          });
}

Result<bool> issue_certificate(Database& db, const Actor& actor, std::int64_t certificate_id,
                               std::int64_t issued_by, const IssuedCertificate& issued) {
    const std::string what = "issuing certificate " + std::to_string(certificate_id);
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    // The files go to the raw folder first (durably); the transaction then refers to them.
    if (auto ok = check_hash(issued.content_sha256, "content_sha256", what); !ok) {
        return ok;
    }
    if (issued.pdf.isEmpty() || issued.xml.isEmpty()) {
        return make_error(what + ": a certificate is issued with both its PDF and its DCC");
    }
    auto pdf = store_raw_record(db, issued.pdf, "pdf");
    auto xml = store_raw_record(db, issued.xml, "dcc-xml");
    if (!pdf || !xml) {
        return make_error(what + ": " + (!pdf ? pdf.error() : xml.error()).message);
    }
    return db.transaction([&]() -> Result<bool> {
        auto c = get_certificate(db, certificate_id);
        if (!c) {
            return c.error();
        }
        if (c->status != CertificateStatus::draft) {
            return make_error(what + ": certificate " + c->number + " is already " +
                              std::string(to_string(c->status)));
        }
        for (const RawRecord* r : {&*pdf, &*xml}) {
            if (auto ok = detail::register_raw_record(db, *r, what); !ok) {
                return ok;
            }
        }
        auto done = audited_update(
            db, actor, what, "certificates", "certificate", certificate_id, [&]() -> Result<bool> {
                auto q = run(db, what,
                             QStringLiteral("UPDATE certificates SET status = 'issued', "
                                            "issued_at = ?, issued_by = ?, content_json = ?, "
                                            "content_sha256 = ?, pdf_sha256 = ?, xml_sha256 = ? "
                                            "WHERE id = ?"),
                             {var(issued.issued_at.empty() ? db.now() : issued.issued_at),
                              var(issued_by), var(issued.content_json),
                              var(issued.content_sha256), var(pdf->sha256), var(xml->sha256),
                              var(certificate_id)});
                return q ? Result<bool>(true) : Result<bool>(q.error());
            });
        if (!done || !c->supersedes_id) {
            return done;
        }
        const std::string old =
            "superseding certificate " + std::to_string(*c->supersedes_id) + " by " + c->number;
        return audited_update(db, actor, old, "certificates", "certificate", *c->supersedes_id,
                              [&]() -> Result<bool> {
                                  auto q = run(db, old,
                                               QStringLiteral("UPDATE certificates SET status = "
                                                              "'superseded' WHERE id = ?"),
                                               {var(*c->supersedes_id)});
                                  return q ? Result<bool>(true) : Result<bool>(q.error());
                              });
    });
}

Result<bool> delete_draft_certificate(Database& db, const Actor& actor,
                                      std::int64_t certificate_id) {
    const std::string what = "deleting draft certificate " + std::to_string(certificate_id);
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    return db.transaction([&]() -> Result<bool> {
        auto before = row_json(db, "certificates", "id", var(certificate_id));
        if (!before) {
            return before.error();
        }
        if (!*before) {
            return make_error(what + ": there is no certificate " + std::to_string(certificate_id));
        }
        auto q = run(db, what, QStringLiteral("DELETE FROM certificates WHERE id = ?"),
                     {var(certificate_id)});
        if (!q) {
            return q.error();
        }
        auto a = append_audit(db, actor, "delete", "certificates", certificate_id,
                              compact_json(**before), std::nullopt);
        return a ? Result<bool>(true) : Result<bool>(a.error());
    });
}

Result<Certificate> get_certificate(Database& db, std::int64_t id) {
    auto c = first(
        read_certificates(run(db, "reading certificate " + std::to_string(id),
                              certificate_columns + QStringLiteral(" WHERE id = ?"), {var(id)})));
    if (!c) {
        return c.error();
    }
    if (!*c) {
        return make_error("there is no certificate " + std::to_string(id));
    }
    return **c;
}

Result<std::optional<Certificate>> find_certificate(Database& db, std::string_view number) {
    return first(read_certificates(run(db, "looking up certificate " + std::string(number),
                                       certificate_columns + QStringLiteral(" WHERE number = ?"),
                                       {var(number)})));
}

Result<std::optional<Certificate>> find_certificate_by_file(Database& db, std::string_view sha256) {
    return first(read_certificates(
        run(db, "looking up the certificate of file " + std::string(sha256),
            certificate_columns + QStringLiteral(" WHERE pdf_sha256 = ? OR xml_sha256 = ? "
                                                 "ORDER BY id DESC"),
            {var(sha256), var(sha256)})));
}

Result<std::vector<Certificate>> list_certificates(Database& db, std::int64_t session_id) {
    return read_certificates(
        run(db, "listing the certificates of session " + std::to_string(session_id),
            certificate_columns + QStringLiteral(" WHERE session_id = ? ORDER BY id"),
            {var(session_id)}));
}

Result<std::int64_t> add_signature(Database& db, const Actor& actor, const Signature& s) {
    const std::string what = "recording the signature (" + std::string(to_string(s.meaning)) +
                             ") of user " + std::to_string(s.signer_id) + " on session " +
                             std::to_string(s.session_id);
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    if (!s.content_sha256.empty() && !RawStore::is_valid_hash(s.content_sha256)) {
        return make_error(what + ": content_sha256 is not a SHA-256 (64 lowercase hex digits)");
    }
    return db.transaction([&]() -> Result<std::int64_t> {
        auto signer = get_user(db, s.signer_id);
        if (!signer) {
            return make_error(what + ": " + signer.error().message);
        }
        if (!signer->active) {
            return make_error(what + ": user " + signer->username + " is not active");
        }
        const std::string name = signer->full_name.empty() ? signer->username : signer->full_name;
        return audited_insert(
            db, actor, what, "signatures",
            QStringLiteral(
                "INSERT INTO signatures (session_id, signer_id, signer_name, signer_role, "
                "meaning, signed_at, content_sha256, comment) VALUES (?, ?, ?, ?, ?, ?, "
                "?, ?)"),
            {var(s.session_id), var(s.signer_id), var(name), var(to_string(signer->role)),
             var(to_string(s.meaning)), var(db.now()), var(s.content_sha256), var(s.comment)});
    });
}

Result<std::vector<Signature>> list_signatures(Database& db, std::int64_t session_id) {
    auto q =
        run(db, "listing the signatures of session " + std::to_string(session_id),
            QStringLiteral("SELECT id, session_id, signer_id, signer_name, signer_role, meaning, "
                           "signed_at, content_sha256, comment FROM signatures WHERE "
                           "session_id = ? ORDER BY id"),
            {var(session_id)});
    if (!q) {
        return q.error();
    }
    std::vector<Signature> out;
    while (q->next()) {
        Signature s;
        s.id = q->value(0).toLongLong();
        s.session_id = q->value(1).toLongLong();
        s.signer_id = q->value(2).toLongLong();
        s.signer_name = str(q->value(3));
        auto role = parse_role(str(q->value(4)));
        auto meaning = parse_signature_meaning(str(q->value(5)));
        if (!role || !meaning) {
            return make_error("signature " + std::to_string(s.id) + ": " +
                              (!role ? role.error() : meaning.error()).message);
        }
        s.signer_role = *role;
        s.meaning = *meaning;
        s.signed_at = str(q->value(6));
        s.content_sha256 = str(q->value(7));
        s.comment = str(q->value(8));
        out.push_back(std::move(s));
    }
    return out;
}

} // namespace triaxcal::store
