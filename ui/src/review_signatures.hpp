// The signature panel of the review screen (review_page.hpp): the three electronic signatures a
// certificate draft needs (performed, reviewed, approved) with who signed each and when, and the
// one asked for now, its meaning spelled out, signed by the signed-in user with their password
// typed again (an inline field: nothing blocks). The password is verified off the GUI thread
// (Argon2id) between the core's two database steps (review.hpp: plan_signature,
// record_signature), as at sign-in. Who may sign is the core's to decide: the button is only
// enabled where it can succeed, and any refusal is shown as the core words it.
#pragma once

#include <triaxcal/session/review.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QGroupBox>
#include <QPointer>
#include <QThread>

#include <array>
#include <cstdint>
#include <optional>

class QLabel;
class QLineEdit;
class QPushButton;

namespace triaxcal::ui {

/// "I performed this calibration." and so on: what a signature of that meaning states.
QString signature_statement(store::SignatureMeaning meaning);
/// A stored UTC time ("2026-12-13T09:41:07.123Z") as shown: "2026-12-13 09:41:07 UTC".
QString shown_utc(const std::string& iso);

class ReviewSignaturesPanel : public QGroupBox {
    Q_OBJECT

public:
    explicit ReviewSignaturesPanel(AppContext& context, QWidget* parent = nullptr);
    ~ReviewSignaturesPanel() override;

    /// Shows the signatures of `session_id`'s review (a new session clears the messages).
    void show_status(std::int64_t session_id, const session::ReviewStatus& status);
    /// Nothing chosen.
    void clear();
    /// Enables what the signed-in user can do now (also after a sign-in as someone else).
    void update_controls();
    /// Whether a password is being checked.
    bool busy() const { return !worker_.isNull(); }

signals:
    /// A signature was recorded: the review moved on.
    void signatureRecorded();

private:
    void start_signing();
    void finish_signing(const session::SignaturePlan& plan, bool password_ok);

    AppContext& context_;
    std::int64_t session_id_ = 0;
    std::optional<session::ReviewStatus> status_;
    std::array<QLabel*, 3> states_{};
    QLabel* statement_ = nullptr;
    QLabel* signer_ = nullptr;
    QLineEdit* password_ = nullptr;
    QLineEdit* comment_ = nullptr;
    QPushButton* sign_ = nullptr;
    QLabel* hint_ = nullptr;
    QLabel* progress_ = nullptr;
    QLabel* notice_ = nullptr;
    QLabel* error_ = nullptr;
    QPointer<QThread> worker_;
};

} // namespace triaxcal::ui
