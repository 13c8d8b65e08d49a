// The review and certificate screen driven offscreen (review_page.hpp) over the certificate
// test laboratory (tests/session/certificate_lab.hpp: a completed, evaluated calibration by the
// operator olivia; marco and giulia metrologists; ada administrator): olivia prepares the draft
// and sees it in the PDF view, signs "performed" (a wrong password is refused and records
// nothing), cannot review; marco reviews and approves, issues; the issued PDF and DCC are saved
// to a folder and both verify as intact, also through the screen's own check. The main window
// reaches the screen through its navigation.
#include "../session/certificate_lab.hpp"
#include "review_certificate.hpp"
#include "review_page.hpp"

#include <triaxcal/session/certificate_issue.hpp>
#include <triaxcal/session/lab_identity.hpp>
#include <triaxcal/session/review.hpp>
#include <triaxcal/store/certificates.hpp>
#include <triaxcal/ui/app_context.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPdfDocument>
#include <QPdfView>
#include <QPushButton>
#include <QStackedWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <optional>

using namespace triaxcal;
using namespace triaxcal::test;
using namespace triaxcal::ui;
using session::ReviewStage;

namespace {

// Rendering and issuing (PDF, DCC, signatures, schema validation) in a debug build on a busy CI
// machine, and Argon2id; with margin.
constexpr int work_timeout_ms = 180000;

template <class T> T* child(QWidget& parent, const char* name) {
    T* found = parent.findChild<T*>(QString::fromLatin1(name));
    if (!found) {
        qWarning("no child %s", name);
    }
    return found;
}

store::User user(store::Database& db, std::int64_t id) {
    auto u = store::get_user(db, id);
    if (!u) {
        qFatal("%s", u.error().message.c_str());
    }
    return *u;
}

std::size_t signature_count(store::Database& db, std::int64_t session_id) {
    auto s = store::list_signatures(db, session_id);
    return s ? s->size() : 0;
}

QByteArray read(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestGuiReview : public QObject {
    Q_OBJECT

    CertificateLabs labs_;

    CertificateLab lab(bool with_customer = true) { return labs_.make(with_customer); }

    /// Types `password` and signs; waits for the answer.
    static void sign(ReviewPage& page, const QString& password) {
        auto* field = child<QLineEdit>(page, "signaturePassword");
        auto* button = child<QPushButton>(page, "signButton");
        QVERIFY(field && button);
        QVERIFY(button->isEnabled());
        QTest::keyClicks(field, password);
        QTest::mouseClick(button, Qt::LeftButton);
        QVERIFY(!button->isEnabled()); // checking the password off the GUI thread
        QTRY_VERIFY_WITH_TIMEOUT(child<QLabel>(page, "signatureProgress")->text().isEmpty(),
                                 work_timeout_ms);
    }

private slots:
    void initTestCase() {
        QVERIFY(labs_.init());
    }

    void draft_signatures_issue_and_verify() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        // As the application makes it on first start on the simulated bench.
        auto key = session::ensure_laboratory_key(db, lab_actor);
        QVERIFY2(key, key ? "" : key.error().message.c_str());
        AppContext context(db, db.path(), rig::RigConfig{});
        context.set_user(user(db, l.operator_id));

        ReviewPage page(context);
        page.resize(1500, 950);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        page.refresh();
        auto* list = child<QTableWidget>(page, "reviewCalibrations");
        auto* title = child<QLabel>(page, "reviewTitle");
        auto* error = child<QLabel>(page, "reviewError");
        auto* prepare = child<QPushButton>(page, "prepareDraftButton");
        auto* view = child<QPdfView>(page, "certificatePdfView");
        auto* statement = child<QLabel>(page, "signatureStatement");
        auto* signer = child<QLabel>(page, "signatureSigner");
        auto* sign_error = child<QLabel>(page, "signatureError");
        auto* sign_button = child<QPushButton>(page, "signButton");
        auto* hint = child<QLabel>(page, "signatureHint");
        auto* issue = child<QPushButton>(page, "issueCertificateButton");
        auto* save = child<QPushButton>(page, "saveCertificateButton");
        QVERIFY(list && title && error && prepare && view && statement && signer && sign_error &&
                sign_button && hint && issue && save);

        // The completed calibration is listed and chosen; nothing to sign before a draft.
        QCOMPARE(list->rowCount(), 1);
        QCOMPARE(page.selected_session(), std::optional<std::int64_t>(l.session_id));
        QCOMPARE(page.status()->stage, ReviewStage::not_ready);
        QCOMPARE(list->item(0, ReviewPage::StageColumn)->text(),
                 stage_name(ReviewStage::not_ready));
        QVERIFY(!sign_button->isVisible());
        QVERIFY(!issue->isEnabled());
        QVERIFY(!save->isEnabled());
        QVERIFY(prepare->isEnabled());
        QCOMPARE(prepare->text().remove(QLatin1Char('&')), QStringLiteral("Prepare draft"));

        // Olivia prepares the draft; it is shown with QtPdf.
        QTest::keyClicks(child<QLineEdit>(page, "detailsCondition"),
                         QStringLiteral("no visible damage"));
        QTest::mouseClick(prepare, Qt::LeftButton);
        QVERIFY(page.busy());
        QVERIFY(!prepare->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), work_timeout_ms);
        QVERIFY2(!error->isVisible(), qPrintable(error->text()));
        QCOMPARE(page.status()->stage, ReviewStage::awaiting_performed);
        QVERIFY(page.status()->draft);
        auto details = session::certificate_details(db, l.session_id);
        QVERIFY(details);
        QCOMPARE(details->item_condition, std::string("no visible damage"));
        QVERIFY(view->document());
        QTRY_COMPARE_WITH_TIMEOUT(view->document()->status(), QPdfDocument::Status::Ready,
                                  work_timeout_ms);
        QVERIFY(view->document()->pageCount() > 0);
        QVERIFY2(page.preview().caption().contains(QStringLiteral("Draft of certificate")),
                 qPrintable(page.preview().caption()));

        // The signature asked for, its meaning and who signs.
        QVERIFY(sign_button->isVisible() && sign_button->isEnabled());
        QVERIFY2(statement->text().contains(QStringLiteral("I performed this calibration.")),
                 qPrintable(statement->text()));
        QVERIFY2(signer->text().contains(QStringLiteral("Full olivia")),
                 qPrintable(signer->text()));

        // A wrong password: refused, nothing signed.
        sign(page, QStringLiteral("not my password"));
        QVERIFY(sign_error->isVisible());
        QVERIFY2(sign_error->text().contains(QStringLiteral("Wrong password")),
                 qPrintable(sign_error->text()));
        QCOMPARE(signature_count(db, l.session_id), std::size_t{0});
        QCOMPARE(page.status()->stage, ReviewStage::awaiting_performed);

        // The right one: her signature is listed with her name, role, date and time.
        sign(page, QString::fromLatin1(lab_password.data(), lab_password.size()));
        QVERIFY2(!sign_error->isVisible(), qPrintable(sign_error->text()));
        QCOMPARE(signature_count(db, l.session_id), std::size_t{1});
        QCOMPARE(page.status()->stage, ReviewStage::awaiting_review);
        const QString performed = child<QLabel>(page, "signatureState_performed")->text();
        QVERIFY2(performed.contains(QStringLiteral("Full olivia")) &&
                     performed.contains(QStringLiteral("operator")) &&
                     performed.contains(QStringLiteral("UTC")),
                 qPrintable(performed));
        QVERIFY(
            child<QLabel>(page, "signatureNotice")->text().contains(QStringLiteral("Full olivia")));
        QCOMPARE(list->item(0, ReviewPage::StageColumn)->text(),
                 stage_name(ReviewStage::awaiting_review));

        // Olivia cannot review (nor approve, nor issue): an operator.
        QVERIFY(!sign_button->isEnabled());
        QVERIFY(hint->isVisible());
        QVERIFY2(hint->text().contains(QStringLiteral("metrologist")), qPrintable(hint->text()));
        QVERIFY(!issue->isEnabled());

        // Marco reviews, then approves.
        context.set_user(user(db, l.metrologist_id));
        QVERIFY(sign_button->isEnabled());
        QVERIFY2(statement->text().contains(QStringLiteral("I reviewed")),
                 qPrintable(statement->text()));
        QVERIFY(signer->text().contains(QStringLiteral("Full marco")));
        sign(page, QString::fromLatin1(lab_password.data(), lab_password.size()));
        QVERIFY2(!sign_error->isVisible(), qPrintable(sign_error->text()));
        QCOMPARE(page.status()->stage, ReviewStage::awaiting_approval);
        QVERIFY2(statement->text().contains(QStringLiteral("I approve this certificate.")),
                 qPrintable(statement->text()));
        QVERIFY(!issue->isEnabled());
        sign(page, QString::fromLatin1(lab_password.data(), lab_password.size()));
        QVERIFY2(!sign_error->isVisible(), qPrintable(sign_error->text()));
        QCOMPARE(page.status()->stage, ReviewStage::approved);
        QCOMPARE(signature_count(db, l.session_id), std::size_t{3});
        QVERIFY(child<QLabel>(page, "signatureState_approved")
                    ->text()
                    .contains(QStringLiteral("Full marco")));
        QVERIFY(!sign_button->isVisible());

        // Only a metrologist issues: not olivia.
        context.set_user(user(db, l.operator_id));
        QVERIFY(!issue->isEnabled());
        context.set_user(user(db, l.metrologist_id));
        QVERIFY(issue->isEnabled());
        QTest::mouseClick(issue, Qt::LeftButton);
        QVERIFY(page.busy());
        QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), work_timeout_ms);
        QVERIFY2(!error->isVisible(), qPrintable(error->text()));
        QCOMPARE(page.status()->stage, ReviewStage::issued);
        QVERIFY(page.status()->issued);
        QVERIFY2(title->text().contains(QStringLiteral("Issued")), qPrintable(title->text()));
        QCOMPARE(list->item(0, ReviewPage::StageColumn)->text(), QStringLiteral("Issued"));
        QVERIFY2(page.preview().caption().contains(QStringLiteral("issued")),
                 qPrintable(page.preview().caption()));
        QTRY_COMPARE_WITH_TIMEOUT(view->document()->status(), QPdfDocument::Status::Ready,
                                  work_timeout_ms);
        QVERIFY(view->document()->pageCount() > 0);
        QCOMPARE(prepare->text().remove(QLatin1Char('&')), QStringLiteral("Prepare reissue"));
        QVERIFY(child<QLineEdit>(page, "detailsReissueReason")->isVisible());

        // Saved to a folder, both files are intact.
        QVERIFY(save->isEnabled());
        const QString out = labs_.path(QStringLiteral("issued"));
        QVERIFY(QDir().mkpath(out));
        page.save_files(out);
        QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), work_timeout_ms);
        QVERIFY2(!error->isVisible(), qPrintable(error->text()));
        const QStringList pdfs = QDir(out).entryList({QStringLiteral("*.pdf")}, QDir::Files);
        const QStringList xmls = QDir(out).entryList({QStringLiteral("*.xml")}, QDir::Files);
        QCOMPARE(pdfs.size(), 1);
        QCOMPARE(xmls.size(), 1);
        for (const QString& name : {pdfs.front(), xmls.front()}) {
            auto report = session::verify_certificate_file(db, read(QDir(out).filePath(name)));
            QVERIFY2(report, report ? "" : report.error().message.c_str());
            QVERIFY2(report->intact,
                     report->problems.empty() ? "" : report->problems.front().c_str());
            QCOMPARE(report->number, page.status()->issued->number);
        }

        // The screen's own check says so too, and that a changed file is not.
        auto* verify_result = child<QLabel>(page, "verifyResult");
        page.verify_file(QDir(out).filePath(pdfs.front()));
        QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), work_timeout_ms);
        QVERIFY2(verify_result->text().contains(QStringLiteral("is intact")),
                 qPrintable(verify_result->text()));
        QByteArray changed = read(QDir(out).filePath(xmls.front()));
        const auto at = changed.size() / 2;
        changed[at] = static_cast<char>(changed[at] ^ 0x01);
        const QString changed_path = labs_.path(QStringLiteral("changed.xml"));
        QFile f(changed_path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(changed);
        f.close();
        page.verify_file(changed_path);
        QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), work_timeout_ms);
        QVERIFY2(!verify_result->text().contains(QStringLiteral("is intact")),
                 qPrintable(verify_result->text()));
    }

    void the_navigation_reaches_the_review() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        AppContext context(db, db.path(), rig::RigConfig{});
        context.set_user(user(db, l.metrologist_id));
        MainWindow window(context);
        auto* navigation = window.findChild<QListWidget*>(QStringLiteral("navigation"));
        auto* page = window.findChild<ReviewPage*>();
        QVERIFY(navigation && page);
        const int row = static_cast<int>(MainWindow::Screen::review);
        QCOMPARE(navigation->item(row)->text(), QStringLiteral("Review"));
        QCOMPARE(navigation->item(row - 1)->text(), QStringLiteral("Results"));
        window.show_screen(MainWindow::Screen::review);
        QCOMPARE(page->selected_session(), std::optional<std::int64_t>(l.session_id));
        QCOMPARE(page->status()->stage, ReviewStage::not_ready);
    }
};

QTEST_MAIN(TestGuiReview)
#include "test_gui_review.moc"
