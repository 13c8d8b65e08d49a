// The review workflow of a calibration: performed → reviewed → approved, then issued
// (certificate_issue.hpp). Each step is an electronic signature (21 CFR Part 11 §11.50 style
// manifestation): the signer's password is asked again, and the signature records the printed
// name, the role, the date and time (UTC) and the meaning, bound to the SHA-256 of the
// certificate body under review (report::body_sha256). A body that changes (evaluated again,
// details corrected) needs signing again: signatures of another body do not count.
//
// Who may sign is decided here, in the core, whatever the GUI shows:
//   performed: the session's operator;
//   reviewed, approved: an active metrologist; with separation of duties (on by default, a
//   laboratory setting only an administrator changes) never the one who performed it.
// A wrong password counts towards the account's lockout exactly as at sign-in, and a locked
// account cannot sign. Every signature and every failed attempt is in the audit trail.
//
// Threading as in auth.hpp: plan_signature (database thread), verify_sign_in (any thread,
// slow), record_signature (database thread); sign() chains them for the CLI and tests.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/certificates.hpp>
#include <triaxcal/store/database.hpp>

#include <QDateTime>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::session {

struct ReviewPolicy {
    bool separation_of_duties = true; ///< the performer can neither review nor approve
};
/// The laboratory's policy (setting "review_policy"; the default when never set).
Result<ReviewPolicy> get_review_policy(store::Database& db);
/// Only an active administrator may change it (audited).
Result<bool> set_review_policy(store::Database& db, std::int64_t by_user_id,
                               const ReviewPolicy& policy);

enum class ReviewStage {
    not_ready,          ///< no evaluated result or no certificate draft yet (see reason)
    awaiting_performed, ///< the operator signs that they performed it
    awaiting_review,
    awaiting_approval,
    approved, ///< ready to issue
    issued,   ///< the latest draft was issued (a reissue starts a new draft)
};
std::string_view to_string(ReviewStage stage);

struct ReviewStatus {
    ReviewStage stage = ReviewStage::not_ready;
    std::string reason; ///< for not_ready: what to do first
    std::optional<store::Certificate> draft; ///< the draft under review
    std::optional<store::Certificate> issued; ///< the current issued certificate, if any
    std::string body_sha256; ///< of the draft (what a signature now binds), or of the issued one
    /// The signatures on that body, in signing order (one per meaning at most).
    std::vector<store::Signature> signatures;
    std::optional<store::SignatureMeaning> next; ///< the signature asked for now
    std::int64_t operator_id = 0;                ///< who performed the session
};
Result<ReviewStatus> review_status(store::Database& db, std::int64_t session_id);

struct SignatureRequest {
    std::int64_t session_id = 0;
    store::SignatureMeaning meaning = store::SignatureMeaning::performed;
    std::string username; ///< who signs (the password is theirs)
    std::string comment;
};

struct SignaturePlan {
    SignatureRequest request;
    SignInCredentials credentials;
    std::int64_t certificate_id = 0;
    std::string body_sha256;
};

/// Step 1 (database thread): the request must be the signature asked for now; an unknown
/// username is not revealed here (step 3 says "wrong username or password").
Result<SignaturePlan> plan_signature(store::Database& db, const SignatureRequest& request);

/// Step 3 (database thread), after verify_sign_in(plan.credentials, password): records the
/// password attempt (a failure counts towards the lockout), then checks again the stage, the
/// body (it may have changed meanwhile), the role and the separation of duties, and records the
/// signature. The error names what refused it.
Result<store::Signature> record_signature(store::Database& db, const SignaturePlan& plan,
                                          bool password_ok, const QDateTime& now_utc);

/// The three steps in one call (blocks for the password verification).
Result<store::Signature> sign(store::Database& db, const SignatureRequest& request,
                              std::string_view password, const QDateTime& now_utc);

} // namespace triaxcal::session
