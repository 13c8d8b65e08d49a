// Settings (settings_page.hpp).
#include "settings_page.hpp"

#include <triaxcal/rig/rig.hpp>
#include <triaxcal/rig/rig_config.hpp>
#include <triaxcal/ui/language.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

namespace triaxcal::ui {

namespace {

QString q(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

constexpr std::array<rig::InstrumentKind, 5> kinds{
    rig::InstrumentKind::exciter, rig::InstrumentKind::daq, rig::InstrumentKind::vibrometer,
    rig::InstrumentKind::mems_board, rig::InstrumentKind::fixture};

QString kind_label(rig::InstrumentKind kind) {
    switch (kind) {
    case rig::InstrumentKind::exciter:
        return SettingsPage::tr("Exciter and amplifier");
    case rig::InstrumentKind::daq:
        return SettingsPage::tr("DAQ (reference and vibrometer channels)");
    case rig::InstrumentKind::vibrometer:
        return SettingsPage::tr("Laser vibrometer");
    case rig::InstrumentKind::mems_board:
        return SettingsPage::tr("MEMS board");
    case rig::InstrumentKind::fixture:
        return SettingsPage::tr("Planes and mounting");
    }
    return {};
}

const QString unit_key = QStringLiteral("sensitivity_unit");

} // namespace

SettingsPage::SettingsPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("settingsPage"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("<h2>Settings</h2>"), this));

    auto* general = new QGroupBox(tr("General"), this);
    auto* form = new QFormLayout(general);
    language_ = new QComboBox(general);
    language_->setObjectName(QStringLiteral("languageCombo"));
    language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
    language_->addItem(QStringLiteral("Italiano"), QStringLiteral("it"));
    language_->setCurrentIndex(std::max(0, language_->findData(chosen_language())));
    short_sweep_ = new QCheckBox(tr("Offer the &short sweep (4 frequencies) first"), general);
    short_sweep_->setObjectName(QStringLiteral("shortSweepCheck"));
    short_sweep_->setChecked(context_.fast_sweep());
    unit_ = new QComboBox(general);
    unit_->setObjectName(QStringLiteral("unitCombo"));
    unit_->addItem(tr("LSB/(m/s²)"), static_cast<int>(AppContext::SensitivityUnit::lsb_per_ms2));
    unit_->addItem(tr("LSB/g (g = 9.80665 m/s²)"),
                   static_cast<int>(AppContext::SensitivityUnit::lsb_per_g));
    const int saved_unit = QSettings().value(unit_key, 0).toInt();
    unit_->setCurrentIndex(std::max(0, unit_->findData(saved_unit)));
    context_.set_sensitivity_unit(
        static_cast<AppContext::SensitivityUnit>(unit_->currentData().toInt()));
    form->addRow(tr("&Language:"), language_);
    form->addRow(QString(), short_sweep_);
    form->addRow(tr("Sensitivity &unit:"), unit_);
    layout->addWidget(general);

    auto* bench = new QGroupBox(tr("Bench"), this);
    auto* bench_layout = new QVBoxLayout(bench);
    instruments_ = new QTableWidget(bench);
    instruments_->setObjectName(QStringLiteral("instrumentsTable"));
    instruments_->setColumnCount(3);
    instruments_->setHorizontalHeaderLabels({tr("Instrument"), tr("Driver"), tr("What it is")});
    instruments_->verticalHeader()->setVisible(false);
    instruments_->horizontalHeader()->setStretchLastSection(true);
    instruments_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    instruments_->setRowCount(static_cast<int>(kinds.size()));
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        const int row = static_cast<int>(i);
        instruments_->setItem(row, 0, new QTableWidgetItem(kind_label(kinds[i])));
        auto* combo = new QComboBox(instruments_);
        combo->setObjectName(QStringLiteral("driverCombo_%1").arg(q(rig::to_string(kinds[i]))));
        for (const rig::DriverInfo& d : rig::registered_drivers()) {
            if (d.kind == kinds[i]) {
                combo->addItem(q(d.name), q(d.description));
            }
        }
        drivers_[i] = combo;
        instruments_->setCellWidget(row, 1, combo);
        instruments_->setItem(row, 2, new QTableWidgetItem);
        connect(combo, &QComboBox::currentIndexChanged, this, &SettingsPage::bench_edited);
    }
    bench_layout->addWidget(instruments_);
    auto* serial = new QFormLayout;
    port_ = new QComboBox(bench);
    port_->setObjectName(QStringLiteral("serialPortCombo"));
    port_->setEditable(true); // a port that is not plugged in yet can be typed
    baud_ = new QSpinBox(bench);
    baud_->setObjectName(QStringLiteral("baudSpin"));
    baud_->setRange(1200, 12'000'000);
    baud_->setValue(921600);
    serial->addRow(tr("Serial &port of the MEMS board (TXB/1):"), port_);
    serial->addRow(tr("&Baud rate:"), baud_);
    bench_layout->addLayout(serial);
    auto* buttons = new QHBoxLayout;
    save_bench_ = new QPushButton(tr("Sa&ve the bench"), bench);
    save_bench_->setObjectName(QStringLiteral("saveBenchButton"));
    auto* rescan = new QPushButton(tr("&Look for serial ports again"), bench);
    rescan->setObjectName(QStringLiteral("rescanPortsButton"));
    buttons->addWidget(save_bench_);
    buttons->addWidget(rescan);
    buttons->addStretch(1);
    bench_layout->addLayout(buttons);
    bench_message_ = new QLabel(bench);
    bench_message_->setObjectName(QStringLiteral("benchMessage"));
    bench_message_->setWordWrap(true);
    bench_layout->addWidget(bench_message_);
    layout->addWidget(bench, 1);

    connect(language_, &QComboBox::currentIndexChanged, this, [this] {
        const QString code = language_->currentData().toString();
        save_language(code);
        emit languageChosen(code);
    });
    connect(short_sweep_, &QCheckBox::toggled, this,
            [this](bool on) { context_.set_fast_sweep(on); });
    connect(unit_, &QComboBox::currentIndexChanged, this, [this] {
        QSettings().setValue(unit_key, unit_->currentData().toInt());
        context_.set_sensitivity_unit(
            static_cast<AppContext::SensitivityUnit>(unit_->currentData().toInt()));
    });
    connect(save_bench_, &QPushButton::clicked, this, [this] {
        auto saved = save_bench();
        bench_message_->setText(
            saved ? tr("Saved. New calibrations use this bench; sessions already started keep "
                       "the bench they were started on.")
                  : tr("Not saved: %1").arg(q(saved.error().message)));
    });
    connect(rescan, &QPushButton::clicked, this, &SettingsPage::refresh);
    connect(&context_, &AppContext::userChanged, this, &SettingsPage::bench_edited);
    refresh();
}

void SettingsPage::refresh() {
    const rig::RigConfig& config = context_.rig_config();
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        const QSignalBlocker block(drivers_[i]);
        drivers_[i]->setCurrentIndex(
            std::max(0, drivers_[i]->findText(q(config.backend(kinds[i]).driver))));
    }
    const QString configured =
        config.mems_board.options.value(QStringLiteral("port")).toString();
    port_->clear();
    for (const QSerialPortInfo& port : QSerialPortInfo::availablePorts()) {
        port_->addItem(port.systemLocation() + (port.description().isEmpty()
                                                    ? QString()
                                                    : QStringLiteral(" — ") + port.description()),
                       port.systemLocation());
    }
    if (!configured.isEmpty() && port_->findData(configured) < 0) {
        port_->addItem(tr("%1 (configured, not present now)").arg(configured), configured);
    }
    port_->setCurrentIndex(std::max(0, port_->findData(configured)));
    if (port_->count() == 0) {
        port_->setPlaceholderText(tr("No serial port found: type one, e.g. /dev/ttyACM0"));
    }
    baud_->setValue(config.mems_board.options.value(QStringLiteral("baud")).toInt(921600));
    bench_edited();
    bench_message_->clear();
}

void SettingsPage::bench_edited() {
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        instruments_->item(static_cast<int>(i), 2)->setText(drivers_[i]->currentData().toString());
    }
    const bool serial = drivers_[3]->currentText() == QLatin1String("txb-serial");
    port_->setEnabled(serial);
    baud_->setEnabled(serial);
    const auto& user = context_.user();
    const bool may_change = user && user->role != store::Role::operator_;
    for (QComboBox* combo : drivers_) {
        combo->setEnabled(may_change);
    }
    save_bench_->setEnabled(may_change);
    save_bench_->setToolTip(may_change ? QString()
                                       : tr("Only a metrologist or an administrator changes the "
                                            "laboratory's bench."));
}

rig::RigConfig SettingsPage::chosen_rig_config() const {
    rig::RigConfig config = context_.rig_config();
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        rig::BackendConfig& b = config.backend(kinds[i]);
        const std::string driver = drivers_[i]->currentText().toStdString();
        if (b.driver != driver) {
            b = rig::BackendConfig{driver, {}};
        }
    }
    if (config.mems_board.driver == "txb-serial") {
        QString port = port_->currentData().toString();
        if (port.isEmpty() || port_->currentText() != port_->itemText(port_->currentIndex())) {
            port = port_->currentText().trimmed(); // typed by hand
        }
        config.mems_board.options.insert(QStringLiteral("port"), port);
        config.mems_board.options.insert(QStringLiteral("baud"), baud_->value());
    }
    return config;
}

Result<bool> SettingsPage::save_bench() {
    const rig::RigConfig config = chosen_rig_config();
    auto saved = save_rig_config(context_.db(), context_.actor("bench changed in Settings"), config);
    if (!saved) {
        return saved.error();
    }
    context_.set_rig_config(config);
    emit context_.databaseChanged();
    return true;
}

} // namespace triaxcal::ui
