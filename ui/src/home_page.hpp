// Home: what to do next. Sessions that can be continued ("continue the calibration of …, 14 of
// 58 points done"), the recent calibrations, and warnings: reference sensors near or past their
// due date, planes whose characterisation is missing or old.
#pragma once

#include <triaxcal/ui/app_context.hpp>

#include <QWidget>

class QLabel;
class QListWidget;

namespace triaxcal::ui {

class HomePage : public QWidget {
    Q_OBJECT

public:
    explicit HomePage(AppContext& context, QWidget* parent = nullptr);

    /// Reads the lists again from the database.
    void refresh();

    /// A reference sensor due within this many days is warned about.
    static constexpr int reference_warning_days = 30;
    /// A plane characterisation older than this many days is warned about.
    static constexpr int characterisation_warning_days = 365;

signals:
    void continueRequested(std::int64_t session_id);
    void newCalibrationRequested();
    void resultsRequested(std::int64_t session_id);

private:
    AppContext& context_;
    QLabel* greeting_ = nullptr;
    QListWidget* resumable_ = nullptr;
    QListWidget* recent_ = nullptr;
    QListWidget* warnings_ = nullptr;
};

} // namespace triaxcal::ui
