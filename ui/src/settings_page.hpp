// Settings: the language (English or Italian, from the next start), the sweep the calibration
// wizard offers first, and the bench: the driver of each instrument as configured (the
// simulated rig when no hardware is configured) with the drivers that exist, and the serial
// ports present for a MEMS board.
#pragma once

#include <triaxcal/ui/app_context.hpp>

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QTableWidget;

namespace triaxcal::ui {

class SettingsPage : public QWidget {
    Q_OBJECT

public:
    explicit SettingsPage(AppContext& context, QWidget* parent = nullptr);

    /// Reads the rig configuration and the serial ports again.
    void refresh();

signals:
    void languageChosen(const QString& code);

private:
    AppContext& context_;
    QComboBox* language_ = nullptr;
    QLabel* language_note_ = nullptr;
    QCheckBox* short_sweep_ = nullptr;
    QTableWidget* instruments_ = nullptr;
    QListWidget* ports_ = nullptr;
};

} // namespace triaxcal::ui
