// The certificate's details form and its PDF preview (review_certificate.hpp).
#include "review_certificate.hpp"

#include <QBuffer>
#include <QDateEdit>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPdfDocument>
#include <QPdfView>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace triaxcal::ui {

namespace {

constexpr auto date_format = "yyyy-MM-dd";

QPlainTextEdit* text_box(QWidget* parent, const QString& object_name, int lines) {
    auto* edit = new QPlainTextEdit(parent);
    edit->setObjectName(object_name);
    edit->setTabChangesFocus(true);
    edit->setFixedHeight(edit->fontMetrics().lineSpacing() * lines + 12);
    return edit;
}

} // namespace

CertificateDetailsForm::CertificateDetailsForm(QWidget* parent)
    : QGroupBox(tr("Certificate details"), parent) {
    setObjectName(QStringLiteral("certificateDetails"));
    received_on_ = new QDateEdit(this);
    received_on_->setObjectName(QStringLiteral("detailsReceivedOn"));
    received_on_->setDisplayFormat(QString::fromLatin1(date_format));
    received_on_->setCalendarPopup(true);
    condition_ = new QLineEdit(this);
    condition_->setObjectName(QStringLiteral("detailsCondition"));
    condition_->setPlaceholderText(tr("e.g. no visible damage"));
    deviations_ = text_box(this, QStringLiteral("detailsDeviations"), 3);
    deviations_->setPlaceholderText(tr("One per line; none when empty"));
    remarks_ = text_box(this, QStringLiteral("detailsRemarks"), 2);
    place_ = new QLineEdit(this);
    place_->setObjectName(QStringLiteral("detailsPlace"));
    place_->setPlaceholderText(tr("At the laboratory"));
    reason_ = new QLineEdit(this);
    reason_->setObjectName(QStringLiteral("detailsReissueReason"));
    reason_->setPlaceholderText(tr("What the reissue corrects"));
    prepare_ = new QPushButton(this);
    prepare_->setObjectName(QStringLiteral("prepareDraftButton"));

    auto* form = new QFormLayout;
    form->addRow(tr("&Received on:"), received_on_);
    form->addRow(tr("&Condition on receipt:"), condition_);
    form->addRow(tr("&Deviations:"), deviations_);
    form->addRow(tr("R&emarks:"), remarks_);
    form->addRow(tr("&Place:"), place_);
    reason_label_ = new QLabel(tr("Reason for the &reissue:"), this);
    reason_label_->setBuddy(reason_);
    form->addRow(reason_label_, reason_);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(prepare_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);

    connect(prepare_, &QPushButton::clicked, this, &CertificateDetailsForm::prepareRequested);
    set_reissue(false);
    set_editable(false);
}

void CertificateDetailsForm::set_details(const session::CertificateDetails& details,
                                         const QString& today) {
    const QString received = QString::fromStdString(details.received_on);
    const QDate date =
        QDate::fromString(received.isEmpty() ? today : received, QString::fromLatin1(date_format));
    received_on_->setDate(date.isValid() ? date : QDate::currentDate());
    condition_->setText(QString::fromStdString(details.item_condition));
    QStringList deviations;
    for (const std::string& d : details.deviations) {
        deviations << QString::fromStdString(d);
    }
    deviations_->setPlainText(deviations.join(QLatin1Char('\n')));
    remarks_->setPlainText(QString::fromStdString(details.remarks));
    place_->setText(QString::fromStdString(details.place));
}

session::CertificateDetails CertificateDetailsForm::details() const {
    session::CertificateDetails d;
    d.received_on = received_on_->date().toString(QString::fromLatin1(date_format)).toStdString();
    d.item_condition = condition_->text().trimmed().toStdString();
    for (const QString& line : deviations_->toPlainText().split(QLatin1Char('\n'))) {
        if (!line.trimmed().isEmpty()) {
            d.deviations.push_back(line.trimmed().toStdString());
        }
    }
    d.remarks = remarks_->toPlainText().trimmed().toStdString();
    d.place = place_->text().trimmed().toStdString();
    return d;
}

void CertificateDetailsForm::set_reissue(bool reissue, const QString& reason) {
    reissue_ = reissue;
    reason_label_->setVisible(reissue);
    reason_->setVisible(reissue);
    reason_->setText(reason);
    prepare_->setText(reissue ? tr("Prepare &reissue") : tr("Prepare &draft"));
    prepare_->setToolTip(reissue ? tr("A new draft that corrects the issued certificate; it is "
                                      "signed and issued again")
                                 : tr("The certificate draft from the records and these details, "
                                      "for review"));
}

QString CertificateDetailsForm::reissue_reason() const {
    return reason_->text().trimmed();
}

void CertificateDetailsForm::set_editable(bool editable) {
    for (QWidget* w : std::initializer_list<QWidget*>{received_on_, condition_, deviations_,
                                                      remarks_, place_, reason_, prepare_}) {
        w->setEnabled(editable);
    }
}

CertificatePreview::CertificatePreview(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("certificatePreview"));
    caption_ = new QLabel(this);
    caption_->setObjectName(QStringLiteral("certificatePreviewCaption"));
    caption_->setWordWrap(true);
    document_ = new QPdfDocument(this);
    buffer_ = new QBuffer(this);
    view_ = new QPdfView(this);
    view_->setObjectName(QStringLiteral("certificatePdfView"));
    view_->setPageMode(QPdfView::PageMode::MultiPage);
    view_->setZoomMode(QPdfView::ZoomMode::FitToWidth);
    view_->setDocument(document_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(caption_);
    layout->addWidget(view_, 1);
    connect(document_, &QPdfDocument::statusChanged, this, [this](QPdfDocument::Status status) {
        if (status == QPdfDocument::Status::Error) {
            caption_->setText(tr("The certificate cannot be shown: its PDF cannot be read."));
        }
    });
    show_message(tr("Choose a calibration to see its certificate."));
}

void CertificatePreview::show_pdf(const QByteArray& pdf, const QString& caption) {
    // The document reads the buffer while it is open: close it before the bytes change.
    document_->close();
    buffer_->close();
    buffer_->setData(pdf);
    buffer_->open(QIODevice::ReadOnly);
    caption_->setText(caption);
    document_->load(buffer_);
}

void CertificatePreview::show_message(const QString& text) {
    document_->close();
    buffer_->close();
    buffer_->setData(QByteArray());
    caption_->setText(text);
}

QString CertificatePreview::caption() const {
    return caption_->text();
}

} // namespace triaxcal::ui
