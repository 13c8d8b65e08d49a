// Settings (settings_page.hpp).
#include "settings_page.hpp"

#include <triaxcal/rig/rig_config.hpp>
#include <triaxcal/ui/language.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QSerialPortInfo>
#include <QTableWidget>
#include <QVBoxLayout>

namespace triaxcal::ui {

namespace {

QString q(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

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
    language_note_ = new QLabel(general);
    language_note_->setObjectName(QStringLiteral("languageNote"));
    language_note_->setWordWrap(true);
    short_sweep_ = new QCheckBox(tr("Offer the &short sweep (4 frequencies) first"), general);
    short_sweep_->setObjectName(QStringLiteral("shortSweepCheck"));
    short_sweep_->setChecked(context_.fast_sweep());
    form->addRow(tr("&Language:"), language_);
    form->addRow(QString(), language_note_);
    form->addRow(QString(), short_sweep_);
    layout->addWidget(general);

    auto* bench = new QGroupBox(tr("Bench"), this);
    auto* bench_layout = new QVBoxLayout(bench);
    instruments_ = new QTableWidget(bench);
    instruments_->setObjectName(QStringLiteral("instrumentsTable"));
    instruments_->setColumnCount(3);
    instruments_->setHorizontalHeaderLabels(
        {tr("Instrument"), tr("Driver"), tr("Drivers available")});
    instruments_->verticalHeader()->setVisible(false);
    instruments_->horizontalHeader()->setStretchLastSection(true);
    instruments_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    bench_layout->addWidget(instruments_);
    bench_layout->addWidget(
        new QLabel(tr("Serial ports present (for a MEMS board on TXB/1):"), bench));
    ports_ = new QListWidget(bench);
    ports_->setObjectName(QStringLiteral("serialPortsList"));
    bench_layout->addWidget(ports_);
    layout->addWidget(bench, 1);

    connect(language_, &QComboBox::currentIndexChanged, this, [this] {
        const QString code = language_->currentData().toString();
        save_language(code);
        language_note_->setText(tr("TriaxCal starts in this language the next time it is opened."));
        emit languageChosen(code);
    });
    connect(short_sweep_, &QCheckBox::toggled, this,
            [this](bool on) { context_.set_fast_sweep(on); });
    refresh();
}

void SettingsPage::refresh() {
    const rig::RigConfig& config = context_.rig_config();
    const std::array<std::pair<rig::InstrumentKind, const rig::BackendConfig*>, 5> kinds{{
        {rig::InstrumentKind::exciter, &config.exciter},
        {rig::InstrumentKind::daq, &config.daq},
        {rig::InstrumentKind::vibrometer, &config.vibrometer},
        {rig::InstrumentKind::mems_board, &config.mems_board},
        {rig::InstrumentKind::fixture, &config.fixture},
    }};
    instruments_->setRowCount(static_cast<int>(kinds.size()));
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        QStringList available;
        for (const rig::DriverInfo& d : rig::registered_drivers()) {
            if (d.kind == kinds[i].first) {
                available << q(d.name) + QStringLiteral(" (") + q(d.description) + QLatin1Char(')');
            }
        }
        const int row = static_cast<int>(i);
        instruments_->setItem(row, 0, new QTableWidgetItem(q(rig::to_string(kinds[i].first))));
        instruments_->setItem(row, 1, new QTableWidgetItem(q(kinds[i].second->driver)));
        instruments_->setItem(row, 2, new QTableWidgetItem(available.join(QStringLiteral("; "))));
    }
    instruments_->resizeColumnsToContents();
    ports_->clear();
    for (const QSerialPortInfo& port : QSerialPortInfo::availablePorts()) {
        ports_->addItem(port.systemLocation() + (port.description().isEmpty()
                                                     ? QString()
                                                     : QStringLiteral(" — ") + port.description()));
    }
    if (ports_->count() == 0) {
        ports_->addItem(tr("No serial port found."));
    }
}

} // namespace triaxcal::ui
