// The two certificate widgets of the review screen (review_page.hpp): the form of what only a
// person can state on a certificate (date of receipt, condition of the item, deviations,
// remarks, place; and for a reissue, why), and the preview of a certificate's PDF with QtPdf
// (the draft with its watermark before approval, the issued one after), with a line above it
// saying what is shown or what is being prepared.
#pragma once

#include <triaxcal/session/certificate_issue.hpp>

#include <QByteArray>
#include <QGroupBox>
#include <QString>
#include <QWidget>

class QBuffer;
class QDateEdit;
class QLabel;
class QLineEdit;
class QPdfDocument;
class QPdfView;
class QPlainTextEdit;
class QPushButton;

namespace triaxcal::ui {

class CertificateDetailsForm : public QGroupBox {
    Q_OBJECT

public:
    explicit CertificateDetailsForm(QWidget* parent = nullptr);

    /// Fills the form (`today` when the details state no date of receipt yet, YYYY-MM-DD).
    void set_details(const session::CertificateDetails& details, const QString& today);
    session::CertificateDetails details() const;

    /// A reissue asks for its reason, and the button says what it does.
    void set_reissue(bool reissue, const QString& reason = {});
    bool reissue() const { return reissue_; }
    QString reissue_reason() const;

    /// Whether the form can be used (a calibration is chosen, nothing is running).
    void set_editable(bool editable);

signals:
    void prepareRequested();

private:
    bool reissue_ = false;
    QDateEdit* received_on_ = nullptr;
    QLineEdit* condition_ = nullptr;
    QPlainTextEdit* deviations_ = nullptr;
    QPlainTextEdit* remarks_ = nullptr;
    QLineEdit* place_ = nullptr;
    QLabel* reason_label_ = nullptr;
    QLineEdit* reason_ = nullptr;
    QPushButton* prepare_ = nullptr;
};

class CertificatePreview : public QWidget {
    Q_OBJECT

public:
    explicit CertificatePreview(QWidget* parent = nullptr);

    /// Shows a PDF (kept in a buffer of this widget, which the document reads) under `caption`.
    void show_pdf(const QByteArray& pdf, const QString& caption);
    /// Shows nothing but `text` (what is being prepared, or why there is nothing to show).
    void show_message(const QString& text);

    QPdfDocument& document() const { return *document_; }
    QString caption() const;

private:
    QLabel* caption_ = nullptr;
    QPdfDocument* document_ = nullptr;
    QBuffer* buffer_ = nullptr;
    QPdfView* view_ = nullptr;
};

} // namespace triaxcal::ui
