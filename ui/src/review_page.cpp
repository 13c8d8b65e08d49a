// The review and certificate screen (review_page.hpp).
#include "review_page.hpp"

#include "review_certificate.hpp"
#include "review_jobs.hpp"
#include "review_signatures.hpp"
#include "sign_in_page.hpp"

#include <triaxcal/session/certificate_issue.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <utility>

namespace triaxcal::ui {

namespace {

/// What the preview shows for `status`: the draft under review (its body), else the issued
/// certificate, else nothing.
QString preview_key(const session::ReviewStatus& status) {
    if (status.draft && status.stage != session::ReviewStage::not_ready) {
        return QStringLiteral("draft %1 %2")
            .arg(status.draft->id)
            .arg(QString::fromStdString(status.body_sha256));
    }
    if (status.issued) {
        return QStringLiteral("issued %1").arg(status.issued->id);
    }
    return QStringLiteral("none ") + QString::fromStdString(status.reason);
}

/// A file name of the certificate's number ("TXC-2026-0001"), whatever it contains.
QString file_base(const store::Certificate& certificate) {
    QString base = QString::fromStdString(certificate.number);
    base.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9._-]")), QStringLiteral("_"));
    return base.isEmpty() ? QStringLiteral("certificate") : base;
}

QString draft_caption(const store::Certificate& draft) {
    return ReviewPage::tr("Draft of certificate %1, for review: not valid until issued.")
        .arg(QString::fromStdString(draft.number));
}

QString issued_caption(const store::Certificate& issued) {
    return ReviewPage::tr("Certificate %1, issued %2.")
        .arg(QString::fromStdString(issued.number),
             shown_utc(issued.issued_at.value_or(std::string())));
}

/// A label shown only while it says something.
void show_text(QLabel* label, const QString& text) {
    label->setText(text);
    label->setVisible(!text.isEmpty());
}

QTableWidgetItem* cell(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return item;
}

} // namespace

QString stage_name(session::ReviewStage stage) {
    switch (stage) {
    case session::ReviewStage::not_ready:
        return ReviewPage::tr("Not ready");
    case session::ReviewStage::awaiting_performed:
        return ReviewPage::tr("Awaiting the operator's signature");
    case session::ReviewStage::awaiting_review:
        return ReviewPage::tr("Awaiting review");
    case session::ReviewStage::awaiting_approval:
        return ReviewPage::tr("Awaiting approval");
    case session::ReviewStage::approved:
        return ReviewPage::tr("Approved");
    case session::ReviewStage::issued:
        return ReviewPage::tr("Issued");
    }
    return {};
}

ReviewPage::ReviewPage(AppContext& context, QWidget* parent) : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("reviewPage"));

    // The calibrations, and checking any certificate file.
    auto* left = new QWidget(this);
    auto* left_layout = new QVBoxLayout(left);
    left_layout->setContentsMargins(0, 0, 0, 0);
    auto* list_title = new QLabel(tr("<h2>Review</h2><p>Completed calibrations</p>"), left);
    list_ = new QTableWidget(0, ColumnCount, left);
    list_->setObjectName(QStringLiteral("reviewCalibrations"));
    list_->setHorizontalHeaderLabels({tr("Calibration"), tr("Stage"), tr("Device")});
    list_->setSelectionBehavior(QAbstractItemView::SelectRows);
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    list_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    list_->verticalHeader()->hide();
    list_->horizontalHeader()->setStretchLastSection(true);
    list_->horizontalHeader()->setMinimumSectionSize(24);
    list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    list_->setWordWrap(false);
    verify_ = new QPushButton(tr("&Verify a certificate file…"), left);
    verify_->setObjectName(QStringLiteral("verifyFileButton"));
    verify_result_ = new QLabel(left);
    verify_result_->setObjectName(QStringLiteral("verifyResult"));
    verify_result_->setWordWrap(true);
    verify_result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    left_layout->addWidget(list_title);
    left_layout->addWidget(list_, 1);
    left_layout->addWidget(verify_, 0, Qt::AlignLeft);
    left_layout->addWidget(verify_result_);

    // The chosen calibration: details, signatures, issue.
    auto* middle = new QWidget;
    auto* middle_layout = new QVBoxLayout(middle);
    title_ = new QLabel(middle);
    title_->setObjectName(QStringLiteral("reviewTitle"));
    title_->setWordWrap(true);
    title_->setTextFormat(Qt::RichText);
    details_ = new CertificateDetailsForm(middle);
    signatures_ = new ReviewSignaturesPanel(context_, middle);
    auto* certificate = new QGroupBox(tr("Certificate"), middle);
    issue_ = new QPushButton(tr("&Issue certificate"), certificate);
    issue_->setObjectName(QStringLiteral("issueCertificateButton"));
    save_ = new QPushButton(tr("Save P&DF and DCC…"), certificate);
    save_->setObjectName(QStringLiteral("saveCertificateButton"));
    action_progress_ = new QLabel(certificate);
    action_progress_->setObjectName(QStringLiteral("reviewProgress"));
    notice_ = new QLabel(certificate);
    notice_->setObjectName(QStringLiteral("reviewNotice"));
    notice_->setWordWrap(true);
    notice_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    error_ = make_error_label(certificate, QStringLiteral("reviewError"));
    auto* certificate_buttons = new QHBoxLayout;
    certificate_buttons->addWidget(issue_);
    certificate_buttons->addWidget(save_);
    certificate_buttons->addStretch(1);
    auto* certificate_layout = new QVBoxLayout(certificate);
    certificate_layout->addLayout(certificate_buttons);
    certificate_layout->addWidget(action_progress_);
    certificate_layout->addWidget(notice_);
    certificate_layout->addWidget(error_);
    middle_layout->addWidget(title_);
    middle_layout->addWidget(details_);
    middle_layout->addWidget(signatures_);
    middle_layout->addWidget(certificate);
    middle_layout->addStretch(1);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(middle);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

    preview_ = new CertificatePreview(this);

    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(left);
    splitter->addWidget(scroll);
    splitter->addWidget(preview_);
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 0);
    splitter->setStretchFactor(2, 1);
    splitter->setSizes({300, 420, 560});
    left->setMinimumWidth(220);
    middle->setMinimumWidth(360);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(splitter);

    connect(list_, &QTableWidget::itemSelectionChanged, this, [this] {
        const int row = list_->currentRow();
        const QTableWidgetItem* item = row >= 0 ? list_->item(row, CalibrationColumn) : nullptr;
        if (item) {
            select_session(item->data(Qt::UserRole).toLongLong());
        }
    });
    connect(details_, &CertificateDetailsForm::prepareRequested, this, &ReviewPage::prepare_draft);
    connect(signatures_, &ReviewSignaturesPanel::signatureRecorded, this, [this] {
        show_action_result({}, {}); // the panel says what was signed
        show_selected();
    });
    connect(issue_, &QPushButton::clicked, this, &ReviewPage::issue_certificate);
    connect(save_, &QPushButton::clicked, this, &ReviewPage::ask_folder);
    connect(verify_, &QPushButton::clicked, this, &ReviewPage::ask_verify_file);
    connect(&context_, &AppContext::userChanged, this, [this] {
        signatures_->update_controls();
        update_actions();
    });
    show_text(action_progress_, {});
    show_action_result({}, {});
    show_selected();
}

ReviewPage::~ReviewPage() {
    for (const QPointer<QThread>& thread : std::as_const(threads_)) {
        if (thread) {
            thread->wait(); // their answers are then dropped (this is gone)
        }
    }
}

void ReviewPage::keep_thread(QThread* thread) {
    threads_.removeIf([](const QPointer<QThread>& t) { return t.isNull(); });
    threads_.append(thread);
}

template <class Work, class Done>
void ReviewPage::run_action(const QString& progress, Work work, Done done) {
    show_action_result({}, {});
    show_text(action_progress_, progress);
    action_ = run_in_background(this, std::move(work),
                                [this, done = std::move(done)](auto result) mutable {
                                    action_.clear(); // finished: the thread deletes itself
                                    show_text(action_progress_, {});
                                    done(std::move(result));
                                    update_actions();
                                    emit actionFinished();
                                });
    keep_thread(action_);
    update_actions();
}

template <class Work>
void ReviewPage::run_preview(const QString& progress, const QString& caption, Work work) {
    const int generation = ++preview_generation_;
    preview_->show_message(progress);
    preview_job_ = run_in_background(
        this, std::move(work), [this, generation, caption](Result<QByteArray> pdf) {
            if (generation != preview_generation_) {
                return; // another calibration or certificate is shown by now
            }
            preview_job_.clear();
            if (pdf) {
                preview_->show_pdf(*pdf, caption);
            } else {
                preview_->show_message(ReviewPage::tr("The certificate cannot be shown: %1")
                                           .arg(sentence(pdf.error())));
            }
        });
    keep_thread(preview_job_);
}

void ReviewPage::refresh() {
    store::SessionFilter filter;
    filter.states = {store::SessionState::completed};
    auto sessions = store::list_sessions(context_.db(), filter);
    if (!sessions) {
        show_error(error_,
                   tr("The calibrations cannot be read: %1").arg(sentence(sessions.error())));
        return;
    }
    {
        const QSignalBlocker block(list_);
        list_->setRowCount(static_cast<int>(sessions->size()));
        for (std::size_t i = 0; i < sessions->size(); ++i) {
            const store::SessionSummary& s = (*sessions)[i];
            const int row = static_cast<int>(i);
            auto* id = cell(QString::number(s.session.id));
            id->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(s.session.id));
            id->setToolTip(QString::fromStdString(s.session.uuid));
            list_->setItem(row, CalibrationColumn, id);
            const QString finished =
                shown_utc(s.session.finished_at.value_or(s.session.created_at));
            auto* device = cell(QString::fromStdString(s.device_label));
            device->setData(Qt::UserRole, finished);
            device->setToolTip(tr("%1, finished %2").arg(device->text(), finished));
            list_->setItem(row, DeviceColumn, device);
            auto status = session::review_status(context_.db(), s.session.id);
            list_->setItem(row, StageColumn,
                           cell(status ? stage_name(status->stage) : tr("Cannot be read")));
        }
        // The device takes what is left (elided; its tooltip has it whole).
        for (int column : {CalibrationColumn, StageColumn}) {
            list_->resizeColumnToContents(column);
        }
    }
    std::optional<std::int64_t> chosen = session_id_;
    if (!chosen && !sessions->empty()) {
        chosen = sessions->front().session.id;
    }
    session_id_.reset();
    if (!chosen || !select_session(*chosen)) {
        show_selected();
    }
}

bool ReviewPage::select_session(std::int64_t session_id) {
    for (int row = 0; row < list_->rowCount(); ++row) {
        if (list_->item(row, CalibrationColumn)->data(Qt::UserRole).toLongLong() != session_id) {
            continue;
        }
        {
            const QSignalBlocker block(list_);
            list_->selectRow(row);
        }
        if (session_id_ != session_id) {
            session_id_ = session_id;
            show_action_result({}, {});
            show_selected();
        }
        return true;
    }
    return false;
}

void ReviewPage::show_selected(std::optional<QByteArray> pdf) {
    status_.reset();
    if (session_id_) {
        auto status = session::review_status(context_.db(), *session_id_);
        if (status) {
            status_ = std::move(*status);
        } else {
            show_error(error_, sentence(status.error()));
        }
    }
    if (!status_) {
        title_->setText(tr("<h3>No calibration chosen</h3><p>Choose a completed calibration to "
                           "review it and issue its certificate.</p>"));
        form_session_.reset();
        signatures_->clear();
        previewed_.clear();
        ++preview_generation_;
        preview_->show_message(tr("Choose a calibration to see its certificate."));
        update_actions();
        return;
    }
    const session::ReviewStatus& status = *status_;
    QString state = tr("Stage: <b>%1</b>").arg(stage_name(status.stage));
    if (status.stage == session::ReviewStage::not_ready) {
        state += QStringLiteral("<br>") + sentence(make_error(status.reason)).toHtmlEscaped();
    }
    const auto& certificate = status.draft ? status.draft : status.issued;
    QString device;
    for (int row = 0; row < list_->rowCount(); ++row) {
        if (list_->item(row, CalibrationColumn)->data(Qt::UserRole).toLongLong() == *session_id_) {
            const QTableWidgetItem* item = list_->item(row, DeviceColumn);
            device = tr("%1, finished %2")
                         .arg(item->text(), item->data(Qt::UserRole).toString())
                         .toHtmlEscaped();
        }
    }
    const QString stage_line =
        certificate ? tr("Certificate %1. %2")
                          .arg(QString::fromStdString(certificate->number).toHtmlEscaped(), state)
                    : state;
    title_->setText(tr("<h3>Calibration %1</h3><p>%2</p><p>%3</p>")
                        .arg(QString::number(*session_id_), device, stage_line));

    // The form holds what the user types until another calibration is chosen, or the
    // certificate is issued (a correction is then a reissue).
    const bool reissue = status.issued.has_value();
    if (form_session_ != session_id_ || form_reissue_ != reissue) {
        auto details = session::certificate_details(context_.db(), *session_id_);
        details_->set_details(details ? *details : session::CertificateDetails{},
                              QString::fromStdString(context_.db().today()));
        details_->set_reissue(reissue, status.draft && status.draft->supersedes_id
                                           ? QString::fromStdString(status.draft->reissue_reason)
                                           : QString());
        form_session_ = session_id_;
        form_reissue_ = reissue;
    }
    signatures_->show_status(*session_id_, status);
    const QString key = preview_key(status);
    if (pdf || key != previewed_) {
        previewed_ = key;
        ++preview_generation_; // what an earlier preview job answers is stale now
        const bool draft = status.draft && status.stage != session::ReviewStage::not_ready;
        if (pdf && (draft || status.issued)) {
            preview_->show_pdf(*pdf, draft ? draft_caption(*status.draft)
                                           : issued_caption(*status.issued));
        } else if (draft) {
            show_draft_pdf();
        } else if (status.issued) {
            show_issued_pdf();
        } else {
            preview_->show_message(sentence(make_error(status.reason)));
        }
    }
    update_list_row();
    update_actions();
}

void ReviewPage::update_list_row() {
    if (!session_id_ || !status_) {
        return;
    }
    for (int row = 0; row < list_->rowCount(); ++row) {
        if (list_->item(row, CalibrationColumn)->data(Qt::UserRole).toLongLong() == *session_id_) {
            list_->item(row, StageColumn)->setText(stage_name(status_->stage));
        }
    }
}

void ReviewPage::update_actions() {
    const auto& user = context_.user();
    const bool idle = !busy();
    details_->set_editable(status_ && user && idle);
    const bool approved = status_ && status_->stage == session::ReviewStage::approved;
    const bool metrologist = user && user->role == store::Role::metrologist;
    issue_->setEnabled(approved && metrologist && idle);
    issue_->setToolTip(approved && !metrologist
                           ? tr("Only a metrologist issues a certificate.")
                           : tr("Signs the PDF and the DCC with the laboratory's key and issues "
                                "them"));
    save_->setEnabled(status_ && status_->issued && idle);
    verify_->setEnabled(idle);
}

void ReviewPage::show_draft_pdf() {
    run_preview(tr("Preparing the draft's PDF…"), draft_caption(*status_->draft),
                [path = context_.database_path(), session_id = *session_id_] {
                    return review_jobs::draft_pdf(path, session_id);
                });
}

void ReviewPage::show_issued_pdf() {
    run_preview(tr("Reading the issued certificate…"), issued_caption(*status_->issued),
                [path = context_.database_path(), issued = *status_->issued] {
                    return review_jobs::issued_pdf(path, issued);
                });
}

void ReviewPage::show_action_result(const QString& error, const QString& notice) {
    show_error(error_, error);
    show_text(notice_, notice);
}

void ReviewPage::prepare_draft() {
    if (busy() || !status_ || !context_.user()) {
        return;
    }
    session::DraftRequest request;
    request.session_id = *session_id_;
    request.details = details_->details();
    if (status_->issued) {
        request.supersedes_id = status_->issued->id;
        request.reissue_reason = details_->reissue_reason().toStdString();
    }
    const std::int64_t by = context_.user()->id;
    run_action(
        status_->issued ? tr("Preparing the reissue…") : tr("Preparing the draft…"),
        [path = context_.database_path(), by, request] {
            return review_jobs::prepare_draft(path, by, request);
        },
        [this, session_id = request.session_id](Result<QByteArray> pdf) {
            if (!pdf) {
                show_action_result(sentence(pdf.error()), {});
                show_selected();
                return;
            }
            emit context_.databaseChanged();
            if (session_id_ != session_id) {
                return; // another calibration was chosen meanwhile
            }
            show_selected(std::move(*pdf)); // the draft just made is the one to show
            if (status_ && status_->draft) {
                show_action_result({}, tr("Draft of certificate %1 prepared: it awaits the "
                                          "signatures.")
                                           .arg(QString::fromStdString(status_->draft->number)));
            }
        });
}

void ReviewPage::issue_certificate() {
    if (busy() || !status_ || !context_.user()) {
        return;
    }
    const std::int64_t by = context_.user()->id;
    run_action(
        tr("Issuing the certificate: signing the PDF and the DCC…"),
        [path = context_.database_path(), by, session_id = *session_id_] {
            return review_jobs::issue(path, by, session_id);
        },
        [this, session_id = *session_id_](Result<session::IssuedFiles> issued) {
            if (!issued) {
                show_action_result(sentence(issued.error()), {});
                show_selected();
                return;
            }
            emit context_.databaseChanged();
            if (session_id_ != session_id) {
                return;
            }
            show_selected(issued->pdf);
            const QString number = QString::fromStdString(issued->certificate.number);
            show_action_result(
                {}, tr("Certificate %1 issued: save its PDF and DCC to send them.").arg(number));
        });
}

void ReviewPage::save_files(const QString& folder) {
    if (busy() || !status_ || !status_->issued) {
        return;
    }
    const store::Certificate issued = *status_->issued;
    const QString base = file_base(issued);
    run_action(
        tr("Saving the certificate…"),
        [path = context_.database_path(), issued, folder, base] {
            return review_jobs::save_files(path, issued, folder, base);
        },
        [this, folder, base](Result<bool> saved) {
            if (!saved) {
                show_action_result(sentence(saved.error()), {});
                return;
            }
            show_action_result(
                {},
                tr("Saved %1.pdf and %1.xml in %2.").arg(base, QDir::toNativeSeparators(folder)));
        });
}

void ReviewPage::verify_file(const QString& path) {
    if (busy()) {
        return;
    }
    verify_result_->setText(tr("Checking %1…").arg(QFileInfo(path).fileName()));
    run_action(
        tr("Checking the certificate file…"),
        [db_path = context_.database_path(), path] {
            return review_jobs::verify_file(db_path, path);
        },
        [this, name = QFileInfo(path).fileName()](Result<session::VerifyReport> report) {
            if (!report) {
                verify_result_->setText(
                    tr("%1 cannot be checked: %2").arg(name, sentence(report.error())));
                return;
            }
            const QString number = QString::fromStdString(report->number);
            if (!report->intact) {
                QStringList problems;
                for (const std::string& p : report->problems) {
                    problems << sentence(make_error(p));
                }
                verify_result_->setText(tr("%1 is NOT intact (certificate %2): %3")
                                            .arg(name, number, problems.join(QLatin1Char(' '))));
            } else if (report->status == store::CertificateStatus::superseded) {
                verify_result_->setText(
                    tr("%1 is intact, but certificate %2 was superseded by %3: use that one.")
                        .arg(name, number, QString::fromStdString(report->superseded_by)));
            } else {
                QString text = tr("%1 is intact: certificate %2, issued %3, signed by %4.")
                                   .arg(name, number, shown_utc(report->issued_at),
                                        QString::fromStdString(report->signer_subject));
                if (report->earlier_key) {
                    text += QLatin1Char(' ') +
                            tr("It was signed with a key the laboratory has since replaced.");
                }
                verify_result_->setText(text);
            }
        });
}

void ReviewPage::ask_folder() {
    auto* dialog = new QFileDialog(this, tr("Save the certificate's PDF and DCC in"));
    dialog->setFileMode(QFileDialog::Directory);
    dialog->setOption(QFileDialog::ShowDirsOnly);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QFileDialog::fileSelected, this, &ReviewPage::save_files);
    dialog->open(); // not exec(): the event loop keeps running
}

void ReviewPage::ask_verify_file() {
    auto* dialog = new QFileDialog(this, tr("Verify a certificate file"), QString(),
                                   tr("Certificates (*.pdf *.xml);;All files (*)"));
    dialog->setFileMode(QFileDialog::ExistingFile);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QFileDialog::fileSelected, this, &ReviewPage::verify_file);
    dialog->open();
}

} // namespace triaxcal::ui
