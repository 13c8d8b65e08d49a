// The record pages driven offscreen by keys and clicks: a metrologist adds a reference sensor,
// edits it with a reason, imports its certificate table through the (non-modal) file chooser,
// sees the due date, days left and points, withdraws the calibration with a reason, and finds
// all of it in the histories; a past-due reference says so in words; an operator sees the
// references read-only with a sentence saying who can edit; anyone signed in adds a customer
// and a device for it, whose bad range is refused naming the field.
#include "audit_view.hpp"
#include "devices_page.hpp"
#include "references_page.hpp"

#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QAbstractItemModel>
#include <QComboBox>
#include <QDate>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <optional>

using namespace triaxcal;
using namespace triaxcal::ui;

namespace {

template <class T> T* child(QWidget& parent, const char* name) {
    return parent.findChild<T*>(QString::fromLatin1(name));
}

QList<QStringList> audit_lines(const AuditView& view) {
    QList<QStringList> out;
    const QStandardItemModel& m = view.model();
    for (int r = 0; r < m.rowCount(); ++r) {
        QStringList line;
        for (int c = 0; c < m.columnCount(); ++c) {
            line << m.index(r, c).data().toString();
        }
        out << line;
    }
    return out;
}

/// Whether a line of `view` has action `what` and reason `reason`.
bool has_line(const AuditView& view, const QString& what, const QString& reason) {
    for (const QStringList& line : audit_lines(view)) {
        if (line[AuditView::What] == what && line[AuditView::Reason] == reason) {
            return true;
        }
    }
    return false;
}

QString cell(QTableView* table, int row, int column) {
    return table->model()->index(row, column).data().toString();
}

} // namespace

class TestGuiRecords : public QObject {
    Q_OBJECT

    std::optional<QTemporaryDir> dir_;
    std::optional<store::Database> db_;
    std::unique_ptr<AppContext> context_;
    std::int64_t admin_id_ = 0;

    store::Database& db() { return *db_; }

    void sign_in_as(store::Role role, const char* username) {
        auto hash = session::hash_password("a long enough password");
        QVERIFY2(hash.ok(), hash ? "" : hash.error().message.c_str());
        store::User user;
        user.username = username;
        user.full_name = username;
        user.role = role;
        auto added = session::add_user(db(), admin_id_, user, *hash);
        QVERIFY2(added.ok(), added ? "" : added.error().message.c_str());
        context_->set_user(*added);
    }

    QString write_table(const QString& name, const QDate& calibrated, const QDate& due) {
        const QString path = dir_->filePath(name);
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
            return {};
        }
        file.write(QStringLiteral("# triaxcal-reference/1 model=\"B&K 8305\" serial=123456 "
                                  "calibrated=%1 due=%2 lab=INRiM\n"
                                  "frequency_hz,sensitivity_v_per_ms2,phase_deg,U_rel_percent,k\n"
                                  "80,0.010021,-0.1,0.3,2\n"
                                  "160,0.010018,-0.2,0.35,2\n"
                                  "1000,0.010002,-0.6,0.4,2\n")
                       .arg(calibrated.toString(Qt::ISODate), due.toString(Qt::ISODate))
                       .toUtf8());
        return path;
    }

private slots:
    void init() {
        dir_.emplace();
        const QString path = dir_->filePath(QStringLiteral("lab.db"));
        auto opened = store::Database::open(path);
        QVERIFY2(opened.ok(), opened ? "" : opened.error().message.c_str());
        db_.emplace(std::move(*opened));
        context_ = std::make_unique<AppContext>(*db_, path, rig::RigConfig{});
        store::Laboratory lab;
        lab.name = "Vibration Lab";
        auto admin = session::create_first_administrator(db(), lab, "admin", "Ada Administrator",
                                                         "correct horse battery");
        QVERIFY2(admin.ok(), admin ? "" : admin.error().message.c_str());
        admin_id_ = admin->id;
    }
    void cleanup() {
        context_.reset();
        db_.reset();
        dir_.reset();
    }

    void metrologist_manages_a_reference_sensor() {
        sign_in_as(store::Role::metrologist, "mia");
        ReferencesPage page(*context_);
        page.resize(1400, 900);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        auto* read_only = child<QLabel>(page, "referencesReadOnly");
        auto* table = child<QTableView>(page, "referencesTable");
        auto* forms = child<QTabWidget>(page, "referenceForms");
        auto* points = child<QTableView>(page, "calibrationPointsTable");
        auto* calibrations = child<QTableView>(page, "calibrationsTable");
        auto* sensor_audit = child<AuditView>(page, "sensorAudit");
        auto* calibration_audit = child<AuditView>(page, "calibrationAudit");
        QVERIFY(read_only && table && forms && points && calibrations && sensor_audit &&
                calibration_audit);
        QVERIFY(!read_only->isVisible());

        // Add a sensor by typing and clicking; a missing serial is refused first.
        forms->setCurrentIndex(0);
        QTest::keyClicks(child<QLineEdit>(page, "newSensorModel"), QStringLiteral("B&K 8305"));
        QTest::mouseClick(child<QPushButton>(page, "createSensorButton"), Qt::LeftButton);
        auto* create_error = child<QLabel>(page, "createSensorError");
        QVERIFY(create_error->isVisible());
        QVERIFY2(create_error->text().contains(QStringLiteral("serial")),
                 qPrintable(create_error->text()));
        QCOMPARE(table->model()->rowCount(), 0);
        QTest::keyClicks(child<QLineEdit>(page, "newSensorSerial"), QStringLiteral("123456"));
        QTest::keyClicks(child<QLineEdit>(page, "newSensorManufacturer"), QStringLiteral("B&K"));
        QTest::mouseClick(child<QPushButton>(page, "createSensorButton"), Qt::LeftButton);
        QTRY_COMPARE(table->model()->rowCount(), 1);
        QVERIFY(!create_error->isVisible());
        QVERIFY(page.selected_sensor_id().has_value());
        QCOMPARE(cell(table, 0, 0), QStringLiteral("B&K 8305"));
        QCOMPARE(cell(table, 0, 7), QStringLiteral("No valid calibration"));

        // Edit it with a reason.
        forms->setCurrentIndex(1);
        auto* manufacturer = child<QLineEdit>(page, "editSensorManufacturer");
        QCOMPARE(manufacturer->text(), QStringLiteral("B&K"));
        manufacturer->clear();
        QTest::keyClicks(manufacturer, QStringLiteral("HBK"));
        QTest::keyClicks(child<QLineEdit>(page, "editSensorReason"),
                         QStringLiteral("manufacturer renamed"));
        QTest::mouseClick(child<QPushButton>(page, "saveSensorButton"), Qt::LeftButton);
        QTRY_COMPARE(cell(table, 0, 2), QStringLiteral("HBK"));

        // A file that is not there: the error names it, nothing is added.
        forms->setCurrentIndex(2);
        auto missing = page.import_calibration_file(dir_->filePath(QStringLiteral("none.csv")));
        QVERIFY(!missing.ok());
        auto* import_error = child<QLabel>(page, "importCalibrationError");
        QVERIFY(import_error->isVisible());
        QVERIFY2(import_error->text().contains(QStringLiteral("none.csv")),
                 qPrintable(import_error->text()));

        // Import the certificate's table through the non-modal file chooser.
        const QDate today = QDate::currentDate();
        const QString path =
            write_table(QStringLiteral("8305.csv"), today.addDays(-30), today.addDays(335));
        QVERIFY(!path.isEmpty());
        QTest::keyClicks(child<QLineEdit>(page, "importCertificateNumber"),
                         QStringLiteral("INRIM-26-0042"));
        QTest::mouseClick(child<QPushButton>(page, "importCalibrationButton"), Qt::LeftButton);
        auto* dialog = child<QFileDialog>(page, "importCalibrationDialog");
        QVERIFY(dialog);
        QTRY_VERIFY(dialog->isVisible());
        dialog->selectFile(path);
        static_cast<QDialog*>(dialog)
            ->accept(); // what the user's Open does: fileSelected, then the import
        QTRY_COMPARE(cell(table, 0, 4), QStringLiteral("INRIM-26-0042"));
        QVERIFY(!import_error->isVisible());
        QCOMPARE(cell(table, 0, 5), today.addDays(-30).toString(Qt::ISODate));
        QCOMPARE(cell(table, 0, 6), today.addDays(335).toString(Qt::ISODate));
        // Plural forms come from the translation ("335 days"); untranslated they read "day(s)".
        QCOMPARE(cell(table, 0, 7), ReferencesPage::tr("%n day(s)", nullptr, 335));
        QCOMPARE(points->model()->rowCount(), 3);
        QCOMPARE(cell(points, 0, 0), QStringLiteral("80"));
        QCOMPARE(cell(points, 2, 1), QStringLiteral("0.010002"));
        QCOMPARE(calibrations->model()->rowCount(), 1);
        QCOMPARE(cell(calibrations, 0, 3), QStringLiteral("Valid"));

        // Withdraw it: a reason is required.
        auto* withdraw = child<QPushButton>(page, "withdrawCalibrationButton");
        QVERIFY(withdraw->isEnabled());
        QTest::mouseClick(withdraw, Qt::LeftButton);
        QVERIFY(child<QLabel>(page, "withdrawCalibrationError")->isVisible());
        QTest::keyClicks(child<QLineEdit>(page, "withdrawReason"),
                         QStringLiteral("wrong table entered"));
        QTest::mouseClick(withdraw, Qt::LeftButton);
        QTRY_COMPARE(cell(calibrations, 0, 3), QStringLiteral("Withdrawn"));
        QCOMPARE(cell(calibrations, 0, 4), QStringLiteral("wrong table entered"));
        QCOMPARE(cell(table, 0, 7), QStringLiteral("No valid calibration"));
        QVERIFY(!withdraw->isEnabled());

        // The histories: the sensor's insert and update, the calibration's insert and withdrawal.
        QTRY_VERIFY(has_line(*sensor_audit, QStringLiteral("Insert"),
                             QStringLiteral("reference sensor added")));
        QVERIFY(has_line(*sensor_audit, QStringLiteral("Update"),
                         QStringLiteral("manufacturer renamed")));
        QVERIFY(has_line(*calibration_audit, QStringLiteral("Insert"),
                         QStringLiteral("reference calibration imported")));
        QVERIFY(has_line(*calibration_audit, QStringLiteral("Update"),
                         QStringLiteral("wrong table entered")));
    }

    void a_past_due_reference_says_so_in_words() {
        sign_in_as(store::Role::metrologist, "mia");
        const auto actor = context_->actor("test");
        auto id = store::insert_reference_sensor(db(), actor, {0, "PCB", "301A12", "77", true, {}});
        QVERIFY(id.ok());
        const QDate today = QDate::currentDate();
        store::ReferenceCalibration c;
        c.sensor_id = *id;
        c.certificate_number = "C-1";
        c.calibrated_on = today.addDays(-400).toString(Qt::ISODate).toStdString();
        c.due_on = today.addDays(-10).toString(Qt::ISODate).toStdString();
        c.points = {{100.0, 0.01, 0.0, 0.5, 2.0}};
        QVERIFY(store::add_reference_calibration(db(), actor, c).ok());
        ReferencesPage page(*context_);
        auto* table = child<QTableView>(page, "referencesTable");
        QCOMPARE(table->model()->rowCount(), 1);
        QCOMPARE(cell(table, 0, 7), ReferencesPage::tr("Past due by %n day(s)", nullptr, 10));
        QVERIFY(cell(table, 0, 7).startsWith(QStringLiteral("Past due")));
    }

    void operator_sees_references_read_only() {
        sign_in_as(store::Role::operator_, "otto");
        ReferencesPage page(*context_);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        QVERIFY(!page.can_edit());
        auto* read_only = child<QLabel>(page, "referencesReadOnly");
        QVERIFY(read_only->isVisible());
        QVERIFY2(read_only->text().contains(QStringLiteral("Only a metrologist or an "
                                                           "administrator can edit")),
                 qPrintable(read_only->text()));
        for (const char* name : {"createSensorButton", "saveSensorButton",
                                 "importCalibrationButton", "withdrawCalibrationButton"}) {
            QVERIFY2(!child<QPushButton>(page, name)->isEnabled(), name);
        }
        QVERIFY(!child<QLineEdit>(page, "newSensorModel")->isEnabled());
        QVERIFY(!page.import_calibration_file(QStringLiteral("any.csv")).ok());

        // Promoted while the page is open: it becomes editable.
        auto user = *context_->user();
        user.role = store::Role::metrologist;
        context_->set_user(user);
        QVERIFY(!read_only->isVisible());
        QVERIFY(child<QPushButton>(page, "createSensorButton")->isEnabled());
    }

    void customer_and_device_for_it() {
        sign_in_as(store::Role::operator_, "otto");
        DevicesPage page(*context_);
        page.resize(1400, 900);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        QVERIFY(!child<QLabel>(page, "devicesRefusal")->isVisible());

        page.show_tab(DevicesPage::CustomersTab);
        auto* customers = child<QTableView>(page, "customersTable");
        QTest::keyClicks(child<QLineEdit>(page, "customerName"), QStringLiteral("Acme Sensors"));
        QTest::keyClicks(child<QPlainTextEdit>(page, "customerAddress"),
                         QStringLiteral("1 Main Street, Springfield"));
        QTest::keyClicks(child<QLineEdit>(page, "customerContact"),
                         QStringLiteral("qa@acme.example"));
        QTest::mouseClick(child<QPushButton>(page, "createCustomerButton"), Qt::LeftButton);
        QTRY_COMPARE(customers->model()->rowCount(), 1);
        QCOMPARE(cell(customers, 0, 0), QStringLiteral("Acme Sensors"));
        auto* customer_audit = child<AuditView>(page, "customerAudit");
        QTRY_VERIFY(
            has_line(*customer_audit, QStringLiteral("Insert"), QStringLiteral("customer added")));

        page.show_tab(DevicesPage::DevicesTab);
        auto* devices = child<QTableView>(page, "devicesTable");
        QTest::keyClicks(child<QLineEdit>(page, "deviceManufacturer"), QStringLiteral("Bosch"));
        QTest::keyClicks(child<QLineEdit>(page, "deviceModel"), QStringLiteral("BMI088"));
        QTest::keyClicks(child<QLineEdit>(page, "deviceSerial"), QStringLiteral("SN-0001"));
        auto* customer = child<QComboBox>(page, "deviceCustomer");
        const int acme = customer->findText(QStringLiteral("Acme Sensors"));
        QVERIFY(acme > 0);
        customer->setCurrentIndex(acme);
        QTest::keyClicks(child<QLineEdit>(page, "deviceLsbPerG"), QStringLiteral("1365"));
        auto* range = child<QLineEdit>(page, "deviceRangeG");
        QTest::keyClicks(range, QStringLiteral("-3"));
        QTest::keyClicks(child<QLineEdit>(page, "deviceOdrHz"), QStringLiteral("1600"));
        auto* create = child<QPushButton>(page, "createDeviceButton");
        QTest::mouseClick(create, Qt::LeftButton);
        auto* error = child<QLabel>(page, "deviceError");
        QVERIFY(error->isVisible());
        QVERIFY2(error->text().startsWith(QStringLiteral("Range (±g)")), qPrintable(error->text()));
        QCOMPARE(devices->model()->rowCount(), 0);

        range->clear();
        QTest::keyClicks(range, QStringLiteral("3"));
        QTest::mouseClick(create, Qt::LeftButton);
        QTRY_COMPARE(devices->model()->rowCount(), 1);
        QVERIFY(!error->isVisible());
        QCOMPARE(cell(devices, 0, 1), QStringLiteral("BMI088"));
        QCOMPARE(cell(devices, 0, 3), QStringLiteral("Acme Sensors"));
        QCOMPARE(cell(devices, 0, 5), QStringLiteral("3"));
        QVERIFY(page.selected_device_id().has_value());

        auto* device_audit = child<AuditView>(page, "deviceAudit");
        QTRY_VERIFY(
            has_line(*device_audit, QStringLiteral("Insert"), QStringLiteral("device added")));
        bool range_line = false;
        for (const QStringList& line : audit_lines(*device_audit)) {
            range_line = range_line || (line[AuditView::Field] == QStringLiteral("range g") &&
                                        line[AuditView::NewValue] == QStringLiteral("3"));
        }
        QVERIFY(range_line);
    }
};

QTEST_MAIN(TestGuiRecords)
#include "test_gui_records.moc"
