// The review workflow: who signs what, when (review.hpp).
#include <triaxcal/report/certificate_content.hpp>
#include <triaxcal/session/review.hpp>
#include <triaxcal/store/results.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/settings.hpp>
#include <triaxcal/store/users.hpp>

#include <QJsonDocument>
#include <QJsonObject>

namespace triaxcal::session {

namespace {

constexpr std::string_view review_policy_key = "review_policy";

std::string printed_name(const store::User& user) {
    return user.full_name.empty() ? user.username : user.full_name;
}

std::string_view verb(store::SignatureMeaning meaning) {
    switch (meaning) {
    case store::SignatureMeaning::performed:
        return "sign that they performed";
    case store::SignatureMeaning::reviewed:
        return "review";
    case store::SignatureMeaning::approved:
        return "approve";
    }
    return "sign";
}

} // namespace

std::string_view to_string(ReviewStage stage) {
    switch (stage) {
    case ReviewStage::not_ready:
        return "not_ready";
    case ReviewStage::awaiting_performed:
        return "awaiting_performed";
    case ReviewStage::awaiting_review:
        return "awaiting_review";
    case ReviewStage::awaiting_approval:
        return "awaiting_approval";
    case ReviewStage::approved:
        return "approved";
    case ReviewStage::issued:
        return "issued";
    }
    return "not_ready";
}

Result<ReviewPolicy> get_review_policy(store::Database& db) {
    auto text = store::get_setting(db, review_policy_key);
    if (!text) {
        return text.error();
    }
    ReviewPolicy policy;
    if (*text) {
        QJsonParseError error{};
        const QJsonDocument doc =
            QJsonDocument::fromJson(QByteArray::fromStdString(**text), &error);
        const QJsonValue sod = doc.object().value(QStringLiteral("separation_of_duties"));
        if (error.error != QJsonParseError::NoError || !sod.isBool()) {
            return make_error("setting review_policy: expected {\"separation_of_duties\": true or "
                              "false}; an administrator can set it again");
        }
        policy.separation_of_duties = sod.toBool();
    }
    return policy;
}

Result<bool> set_review_policy(store::Database& db, std::int64_t by_user_id,
                               const ReviewPolicy& policy) {
    auto by = store::get_user(db, by_user_id);
    if (!by) {
        return by.error();
    }
    if (!by->active || by->role != store::Role::administrator) {
        return make_error("only an active administrator can change the review policy");
    }
    const QJsonObject value{{"separation_of_duties", policy.separation_of_duties}};
    const store::Actor actor{by->id, by->username,
                             policy.separation_of_duties
                                 ? "review policy: separation of duties on"
                                 : "review policy: separation of duties off"};
    return store::set_setting(db, actor, review_policy_key,
                              QJsonDocument(value).toJson(QJsonDocument::Compact).toStdString());
}

Result<ReviewStatus> review_status(store::Database& db, std::int64_t session_id) {
    auto session = store::get_session(db, session_id);
    if (!session) {
        return session.error();
    }
    ReviewStatus status;
    status.operator_id = session->operator_id;
    auto revision = store::latest_result_revision(db, session_id);
    auto certificates = store::list_certificates(db, session_id);
    if (!revision || !certificates) {
        return (!revision ? revision.error() : certificates.error());
    }
    for (const store::Certificate& c : *certificates) {
        if (c.status == store::CertificateStatus::draft) {
            status.draft = c;
        } else if (c.status == store::CertificateStatus::issued) {
            status.issued = c;
        }
    }
    if (!*revision) {
        status.reason = "the calibration has no evaluated result: evaluate it first";
        return status;
    }
    if (!status.draft) {
        if (!status.issued || status.issued->result_revision != **revision) {
            status.reason = "prepare the certificate draft for review";
            return status;
        }
        // Issued: the signatures shown are those of the body the issued certificate states.
        status.stage = ReviewStage::issued;
        const QJsonObject issued =
            QJsonDocument::fromJson(QByteArray::fromStdString(status.issued->content_json))
                .object();
        auto content = report::content_from_json(issued);
        if (!content) {
            return make_error("certificate " + status.issued->number + ": " +
                              content.error().message);
        }
        status.body_sha256 = report::body_sha256(*content);
    } else if (status.draft->result_revision != **revision || !status.draft->content_sha256) {
        status.reason = "the calibration was evaluated again after the draft was prepared: "
                        "prepare the draft again";
        return status;
    } else {
        status.body_sha256 = *status.draft->content_sha256;
    }
    auto signatures = store::list_signatures(db, session_id);
    if (!signatures) {
        return signatures.error();
    }
    bool has[3] = {false, false, false};
    for (const store::Signature& s : *signatures) {
        const auto m = static_cast<std::size_t>(s.meaning);
        if (s.content_sha256 == status.body_sha256 && !has[m]) {
            has[m] = true;
            status.signatures.push_back(s);
        }
    }
    if (status.stage == ReviewStage::issued) {
        return status;
    }
    if (!has[0]) {
        status.stage = ReviewStage::awaiting_performed;
        status.next = store::SignatureMeaning::performed;
    } else if (!has[1]) {
        status.stage = ReviewStage::awaiting_review;
        status.next = store::SignatureMeaning::reviewed;
    } else if (!has[2]) {
        status.stage = ReviewStage::awaiting_approval;
        status.next = store::SignatureMeaning::approved;
    } else {
        status.stage = ReviewStage::approved;
    }
    return status;
}

namespace {

/// The request against the current status: the signature asked for now, on the same body.
Result<ReviewStatus> check_request(store::Database& db, const SignatureRequest& request,
                                   const std::string* body_sha256) {
    auto status = review_status(db, request.session_id);
    if (!status) {
        return status.error();
    }
    const std::string meaning(store::to_string(request.meaning));
    if (!status->next) {
        return make_error(
            "cannot sign '" + meaning + "': " +
            (status->stage == ReviewStage::not_ready
                 ? status->reason
                 : "the calibration is already " + std::string(to_string(status->stage))));
    }
    if (*status->next != request.meaning) {
        return make_error("cannot sign '" + meaning +
                          "' now: the calibration awaits the signature '" +
                          std::string(store::to_string(*status->next)) +
                          "' (performed, then reviewed, then approved)");
    }
    if (body_sha256 && *body_sha256 != status->body_sha256) {
        return make_error("the certificate draft changed while you were signing: look at it "
                          "again and sign again");
    }
    return status;
}

} // namespace

Result<SignaturePlan> plan_signature(store::Database& db, const SignatureRequest& request) {
    auto status = check_request(db, request, nullptr);
    if (!status) {
        return status.error();
    }
    auto credentials = read_sign_in(db, request.username);
    if (!credentials) {
        return credentials.error();
    }
    return SignaturePlan{request, std::move(*credentials), status->draft->id, status->body_sha256};
}

Result<store::Signature> record_signature(store::Database& db, const SignaturePlan& plan,
                                          bool password_ok, const QDateTime& now_utc) {
    const SignatureRequest& request = plan.request;
    const std::string meaning(store::to_string(request.meaning));
    auto session = store::get_session(db, request.session_id);
    if (!session) {
        return session.error();
    }
    // The password first: a wrong one counts towards the lockout whatever else is wrong.
    auto signer = record_sign_in_attempt(db, plan.credentials, password_ok, now_utc,
                                         "electronic signature '" + meaning + "' on calibration " +
                                             session->uuid);
    if (!signer) {
        return make_error("the signature was not recorded: " + signer.error().message);
    }
    auto status = check_request(db, request, &plan.body_sha256);
    if (!status) {
        return status.error();
    }
    if (status->draft->id != plan.certificate_id) {
        return make_error("the certificate draft was replaced while you were signing: look at "
                          "it again and sign again");
    }
    const std::string who = printed_name(*signer);
    if (request.meaning == store::SignatureMeaning::performed) {
        if (signer->id != session->operator_id) {
            auto op = store::get_user(db, session->operator_id);
            return make_error(who +
                              " cannot sign 'performed': only the operator who performed "
                              "the calibration (" +
                              (op ? printed_name(*op) : std::string("unknown")) + ") can");
        }
    } else {
        if (signer->role != store::Role::metrologist) {
            return make_error(who + " cannot " + std::string(verb(request.meaning)) +
                              " the calibration: only a metrologist can (" + who + "'s role is " +
                              std::string(store::to_string(signer->role)) + ")");
        }
        auto policy = get_review_policy(db);
        if (!policy) {
            return policy.error();
        }
        if (policy->separation_of_duties) {
            for (const store::Signature& s : status->signatures) {
                if (s.meaning == store::SignatureMeaning::performed && s.signer_id == signer->id) {
                    return make_error(
                        "separation of duties: " + who + " performed this calibration and cannot " +
                        std::string(verb(request.meaning)) +
                        " it; another metrologist must (the laboratory's review policy "
                        "separates the duties)");
                }
            }
        }
    }
    store::Signature signature;
    signature.session_id = request.session_id;
    signature.signer_id = signer->id;
    signature.meaning = request.meaning;
    signature.content_sha256 = plan.body_sha256;
    signature.comment = request.comment;
    const store::Actor actor{signer->id, signer->username,
                             "electronic signature '" + meaning + "' of certificate draft " +
                                 status->draft->number};
    auto id = store::add_signature(db, actor, signature);
    if (!id) {
        return id.error();
    }
    auto all = store::list_signatures(db, request.session_id);
    if (!all) {
        return all.error();
    }
    for (const store::Signature& s : *all) {
        if (s.id == *id) {
            return s;
        }
    }
    return make_error("the signature " + std::to_string(*id) + " was recorded but cannot be read");
}

Result<store::Signature> sign(store::Database& db, const SignatureRequest& request,
                              std::string_view password, const QDateTime& now_utc) {
    auto plan = plan_signature(db, request);
    if (!plan) {
        return plan.error();
    }
    const bool ok = verify_sign_in(plan->credentials, password);
    return record_signature(db, *plan, ok, now_utc);
}

} // namespace triaxcal::session
