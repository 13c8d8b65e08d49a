// The review and certificate screen (issue 6): the completed calibrations with the stage of
// their review, and for the one chosen the certificate's details and its draft, the three
// electronic signatures (performed → reviewed → approved, review_signatures.hpp), the draft or
// issued certificate shown with QtPdf (review_certificate.hpp), its issue by a metrologist once
// approved, saving the issued PDF and DCC, and checking any certificate file against the
// database.
//
// A screen of its own rather than a tab of Results: Results shows the numbers of one
// calibration picked elsewhere, while review is a queue across calibrations (what awaits whose
// signature) done by other people than the operator, signed in for it.
//
// Every rule is the core's (session/review.hpp, session/certificate_issue.hpp): buttons are only
// enabled where an action can succeed, and what the core refuses is shown in its words. What is
// slow (assembling and rendering the PDF, issuing, exporting, verifying) runs on a worker thread
// over a database connection of its own (review_jobs.hpp); the list and the status are a few
// quick queries on the GUI's connection, and so are a signature's two database steps around the
// password check (review_signatures.hpp).
#pragma once

#include <triaxcal/session/review.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QByteArray>
#include <QList>
#include <QPointer>
#include <QThread>
#include <QWidget>

#include <cstdint>
#include <optional>

class QLabel;
class QPushButton;
class QTableWidget;

namespace triaxcal::ui {

class CertificateDetailsForm;
class CertificatePreview;
class ReviewSignaturesPanel;

/// A review stage as the screen names it ("Awaiting review", "Issued", …).
QString stage_name(session::ReviewStage stage);

class ReviewPage : public QWidget {
    Q_OBJECT

public:
    /// The columns of the list of calibrations.
    enum Column { CalibrationColumn, StageColumn, DeviceColumn, ColumnCount };

    explicit ReviewPage(AppContext& context, QWidget* parent = nullptr);
    ~ReviewPage() override;

    /// Lists the completed calibrations again, keeping the one chosen.
    void refresh();
    /// Chooses a listed calibration; false when it is not listed (not completed).
    bool select_session(std::int64_t session_id);
    std::optional<std::int64_t> selected_session() const { return session_id_; }
    /// The chosen calibration's review as last read.
    const std::optional<session::ReviewStatus>& status() const { return status_; }

    /// What the buttons do (the file dialogs ask for the folder and the file).
    void prepare_draft();
    void issue_certificate();
    /// Writes the issued certificate's PDF and DCC XML into `folder`, named by its number.
    void save_files(const QString& folder);
    /// Checks a certificate file (PDF or DCC) against its signature and the database.
    void verify_file(const QString& path);

    /// Whether an action (prepare, issue, save, verify) runs.
    bool busy() const { return !action_.isNull(); }
    /// Whether the preview is being prepared.
    bool rendering() const { return !preview_job_.isNull(); }
    CertificatePreview& preview() const { return *preview_; }

signals:
    /// An action ended, done or refused (its message is shown).
    void actionFinished();

private:
    /// Reads the chosen calibration's review again and shows it. The preview is prepared anew
    /// when what it should show changed, or shows `pdf` when an action just made it.
    void show_selected(std::optional<QByteArray> pdf = std::nullopt);
    void update_actions();
    void show_draft_pdf();
    void show_issued_pdf();
    void show_action_result(const QString& error, const QString& notice);
    void ask_folder();
    void ask_verify_file();
    void update_list_row();
    /// Runs `work` on a worker thread, then `done(result)` here; one action at a time.
    template <class Work, class Done>
    void run_action(const QString& progress, Work work, Done done);
    /// Runs `work` (giving a PDF) for the preview, which shows `progress` until it answers, then
    /// the PDF under `caption`.
    template <class Work>
    void run_preview(const QString& progress, const QString& caption, Work work);
    void keep_thread(QThread* thread);

    AppContext& context_;
    std::optional<std::int64_t> session_id_;
    std::optional<session::ReviewStatus> status_;
    int preview_generation_ = 0; ///< a later choice makes an earlier preview's answer stale
    QString previewed_;          ///< what the preview shows (preview_key), to render it only anew
    std::optional<std::int64_t> form_session_; ///< whose details the form holds
    bool form_reissue_ = false;
    QTableWidget* list_ = nullptr;
    QLabel* title_ = nullptr;
    CertificateDetailsForm* details_ = nullptr;
    ReviewSignaturesPanel* signatures_ = nullptr;
    QPushButton* issue_ = nullptr;
    QPushButton* save_ = nullptr;
    QLabel* action_progress_ = nullptr;
    QLabel* notice_ = nullptr;
    QLabel* error_ = nullptr;
    QLabel* verify_result_ = nullptr;
    CertificatePreview* preview_ = nullptr;
    QPointer<QThread> action_;
    QPointer<QThread> preview_job_;
    QList<QPointer<QThread>> threads_; ///< every worker still running, waited for on destruction
    QPushButton* verify_ = nullptr;
};

} // namespace triaxcal::ui
