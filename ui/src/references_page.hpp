// The reference accelerometers of the laboratory: a table of the sensors with their current
// calibration (certificate, calibrated on, due on, days left, past-due rows said in words),
// inline forms to add a sensor and edit the selected one, the selected sensor's calibrations
// with an import of a certificate table (FORMATS.md §8) and a withdrawal with a reason, the
// points of the selected calibration, and below, the history of the sensor and of the
// calibration. Metrologists and administrators edit; anyone else sees it read-only, with a
// sentence saying who can edit.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QString>
#include <QWidget>

#include <cstdint>
#include <optional>
#include <vector>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QStandardItemModel;
class QTableView;
class QTabWidget;

namespace triaxcal::ui {

class AuditView;

class ReferencesPage : public QWidget {
    Q_OBJECT

public:
    explicit ReferencesPage(AppContext& context, QWidget* parent = nullptr);

    /// Whether the signed-in user may edit reference sensors (a metrologist or administrator).
    bool can_edit() const;
    /// The sensor selected in the table, if any.
    std::optional<std::int64_t> selected_sensor_id() const;
    /// Selects the sensor `id` in the table (and shows its calibrations and history).
    void select_sensor(std::int64_t id);
    /// The calibration selected in the calibrations table, if any.
    std::optional<std::int64_t> selected_calibration_id() const;
    /// Selects the calibration `id` of the selected sensor.
    void select_calibration(std::int64_t id);

    /// Reads the reference table at `path` (FORMATS.md §8) and adds it as a calibration of the
    /// selected sensor, with the certificate number and laboratory typed in the form (or taken
    /// from the file's `certificate` and `lab` keys). The error, also shown under the form, says
    /// what to fix. The file chooser of the form calls this with the chosen file.
    Result<bool> import_calibration_file(const QString& path);

private:
    struct SensorRow {
        store::ReferenceSensor sensor;
        std::optional<store::ReferenceCalibration> current;
    };

    const SensorRow* selected_row() const;
    QWidget* build_create_form();
    QWidget* build_edit_form();
    QWidget* build_calibrations_form();
    void update_access();
    void reload();
    void sensor_changed();
    void calibration_changed();
    void create_sensor();
    void save_sensor();
    void choose_calibration_file();
    void withdraw_calibration();
    void done(const QString& status);

    AppContext& context_;
    QLabel* read_only_ = nullptr;
    std::vector<SensorRow> rows_;
    QStandardItemModel* model_ = nullptr;
    QTableView* table_ = nullptr;
    QTabWidget* forms_ = nullptr;
    QLabel* status_ = nullptr;
    QTabWidget* audits_ = nullptr;
    AuditView* sensor_audit_ = nullptr;
    AuditView* calibration_audit_ = nullptr;

    QWidget* create_box_ = nullptr;
    QLineEdit* new_model_ = nullptr;
    QLineEdit* new_serial_ = nullptr;
    QLineEdit* new_manufacturer_ = nullptr;
    QPushButton* create_ = nullptr;
    QLabel* create_error_ = nullptr;

    QWidget* edit_box_ = nullptr;
    QLabel* edit_title_ = nullptr;
    QLineEdit* edit_model_ = nullptr;
    QLineEdit* edit_serial_ = nullptr;
    QLineEdit* edit_manufacturer_ = nullptr;
    QCheckBox* edit_active_ = nullptr;
    QLineEdit* edit_reason_ = nullptr;
    QPushButton* save_ = nullptr;
    QLabel* edit_error_ = nullptr;

    QStandardItemModel* calibrations_model_ = nullptr;
    QTableView* calibrations_table_ = nullptr;
    std::vector<store::ReferenceCalibration> calibrations_;
    QStandardItemModel* points_model_ = nullptr;
    QTableView* points_table_ = nullptr;
    QWidget* import_box_ = nullptr;
    QLineEdit* import_certificate_ = nullptr;
    QLineEdit* import_calibrated_by_ = nullptr;
    QPushButton* import_ = nullptr;
    QLabel* import_error_ = nullptr;
    QWidget* withdraw_box_ = nullptr;
    QLineEdit* withdraw_reason_ = nullptr;
    QPushButton* withdraw_ = nullptr;
    QLabel* withdraw_error_ = nullptr;
};

} // namespace triaxcal::ui
