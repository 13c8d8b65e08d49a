// The demo's certificate: drafted, signed by the demo users and issued (demo.hpp).
#include <triaxcal/session/demo.hpp>
#include <triaxcal/session/lab_identity.hpp>
#include <triaxcal/session/review.hpp>
#include <triaxcal/store/certificates.hpp>
#include <triaxcal/store/raw_records.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/users.hpp>

#include <QDateTime>

namespace triaxcal::session {

namespace {

Result<std::int64_t> user_id(store::Database& db, std::string_view username) {
    auto user = store::find_user(db, username);
    if (!user) {
        return user.error();
    }
    if (!*user) {
        return make_error("the demo user " + std::string(username) +
                          " is missing: run the demo on a database it prepared");
    }
    return (*user)->id;
}

} // namespace

Result<IssuedFiles> certify_demo(store::Database& db, std::int64_t session_id) {
    const store::Actor actor{std::nullopt, "demo", "the demo's certificate"};
    auto key = ensure_laboratory_key(db, actor);
    if (!key) {
        return key.error();
    }
    auto status = review_status(db, session_id);
    if (!status) {
        return status.error();
    }
    if (status->stage == ReviewStage::issued) {
        auto content = store::get_certificate(db, status->issued->id);
        if (!content) {
            return content.error();
        }
        auto pdf = store::read_raw_record(db, *content->pdf_sha256);
        auto xml = store::read_raw_record(db, *content->xml_sha256);
        if (!pdf || !xml) {
            return (!pdf ? pdf.error() : xml.error());
        }
        return IssuedFiles{*content, *pdf, *xml};
    }
    auto session = store::get_session(db, session_id);
    auto op = user_id(db, "demo-operator");
    auto met = user_id(db, "demo-metrologist");
    if (!session || !op || !met) {
        return !session ? session.error() : !op ? op.error() : met.error();
    }
    // Only the demo users' signatures are the demo's to give: a session someone else performed
    // is signed by them, in the application.
    if (session->operator_id != *op) {
        return make_error("calibration " + session->uuid +
                          " was performed by another user than demo-operator: its signatures "
                          "are theirs to give (review it in the application)");
    }
    if (!status->draft || status->stage == ReviewStage::not_ready) {
        auto details = certificate_details(db, session_id);
        if (!details) {
            return details.error();
        }
        if (details->item_condition.empty()) {
            details->item_condition = "Simulated device: as new, no damage";
        }
        DraftRequest request{session_id, *details, std::nullopt, {}};
        if (status->issued) {
            request.supersedes_id = status->issued->id;
            request.reissue_reason = "the demo's calibration was evaluated again";
        }
        auto draft = prepare_certificate_draft(db, *met, request);
        if (!draft) {
            return draft.error();
        }
        status = review_status(db, session_id);
        if (!status) {
            return status.error();
        }
    }
    while (status->next) {
        const std::string username = *status->next == store::SignatureMeaning::performed
                                         ? std::string("demo-operator")
                                         : std::string("demo-metrologist");
        auto signed_ = sign(db, {session_id, *status->next, username, "demonstration"},
                            demo_password, QDateTime::currentDateTimeUtc());
        if (!signed_) {
            return signed_.error();
        }
        status = review_status(db, session_id);
        if (!status) {
            return status.error();
        }
    }
    return issue_certificate(db, *met, session_id, *key);
}

} // namespace triaxcal::session
