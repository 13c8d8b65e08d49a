// Planes: the plane library and the guided characterisation (issue 5). The library lists every
// active plane with its tilt, the date and age of its current characterisation; below, the
// selected plane's characterisations (valid and withdrawn, with the reason) and a withdrawal
// with a reason typed inline, and the history of the selected characterisation. Beside it the
// plots of the paper's figures 6-13 for the planes ticked in a list (one or several overlaid).
// The second tab is the guided characterisation (CharacterisationWizard). Anyone signed in
// characterises; withdrawing is for metrologists and administrators, as for reference sensors.
#pragma once

#include <triaxcal/store/planes.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QString>
#include <QWidget>

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QStandardItemModel;
class QTableView;
class QTabWidget;

namespace triaxcal::ui {

class AuditView;
class CharacterisationWizard;
class PlanePlots;

class PlanesPage : public QWidget {
    Q_OBJECT

public:
    enum Tab { LibraryTab, CharacteriseTab };
    enum PlaneColumn { PlaneCode, Tilt, Current, Age, Points, Description };
    enum HistoryColumn { Measured, Frequencies, Level, Status, Reason, Notes };

    explicit PlanesPage(AppContext& context, QWidget* parent = nullptr);

    /// Reads the library again (call when the page is shown).
    void refresh();
    void show_tab(Tab tab);
    /// Whether the signed-in user may withdraw characterisations.
    bool can_withdraw() const;

    std::optional<std::int64_t> selected_plane_id() const;
    void select_plane(std::int64_t plane_id);
    std::optional<std::int64_t> selected_characterisation_id() const;
    void select_characterisation(std::int64_t characterisation_id);
    /// Ticks (or unticks) a plane in the overlay list; only planes with a current
    /// characterisation are listed.
    bool set_plane_overlaid(std::int64_t plane_id, bool overlaid);

    CharacterisationWizard& wizard() { return *wizard_; }
    PlanePlots& plots() { return *plots_; }

private:
    void reload();
    void plane_changed();
    void characterisation_changed();
    void update_overlay();
    void withdraw();
    void characterise_selected();

    AppContext& context_;
    QTabWidget* tabs_ = nullptr;
    std::vector<store::PlaneStatus> planes_;
    /// Each plane's current characterisation, by plane id (planes never characterised: none).
    std::map<std::int64_t, store::PlaneCharacterisationRecord> current_;
    QStandardItemModel* planes_model_ = nullptr;
    QTableView* planes_table_ = nullptr;
    QLabel* empty_ = nullptr;
    std::vector<store::PlaneCharacterisationRecord> history_;
    QStandardItemModel* history_model_ = nullptr;
    QTableView* history_table_ = nullptr;
    AuditView* audit_ = nullptr;
    QWidget* withdraw_box_ = nullptr;
    QLabel* withdraw_access_ = nullptr;
    QLineEdit* withdraw_reason_ = nullptr;
    QPushButton* withdraw_ = nullptr;
    QLabel* withdraw_error_ = nullptr;
    QLabel* status_ = nullptr;
    QListWidget* overlay_ = nullptr;
    PlanePlots* plots_ = nullptr;
    CharacterisationWizard* wizard_ = nullptr;
    bool reloading_ = false;
};

} // namespace triaxcal::ui
