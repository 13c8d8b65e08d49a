// Settings: the language (English or Italian, switched at once), the sweep the calibration
// wizard offers first, the unit sensitivities are shown in, and the bench: a driver for each
// instrument among those that exist (the simulated rig when no hardware is configured) and,
// for a MEMS board on TXB/1, its serial port chosen from the ports present. The bench is the
// laboratory's (saved in the database, audited) and only a metrologist or an administrator
// changes it; the display choices are each user's own (QSettings).
#pragma once

#include <triaxcal/ui/app_context.hpp>

#include <QWidget>

#include <array>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace triaxcal::ui {

class SettingsPage : public QWidget {
    Q_OBJECT

public:
    explicit SettingsPage(AppContext& context, QWidget* parent = nullptr);

    /// Shows the context's rig configuration again and lists the serial ports present.
    void refresh();
    /// The bench as chosen on the screen (drivers, serial port and baud rate).
    rig::RigConfig chosen_rig_config() const;
    /// Checks and saves the chosen bench (also what the Save button does).
    Result<bool> save_bench();

signals:
    void languageChosen(const QString& code);

private:
    void bench_edited();

    AppContext& context_;
    QComboBox* language_ = nullptr;
    QCheckBox* short_sweep_ = nullptr;
    QComboBox* unit_ = nullptr;
    QTableWidget* instruments_ = nullptr;
    std::array<QComboBox*, 5> drivers_{};
    QComboBox* port_ = nullptr;
    QSpinBox* baud_ = nullptr;
    QPushButton* save_bench_ = nullptr;
    QLabel* bench_message_ = nullptr;
};

} // namespace triaxcal::ui
