// The application window: sign-in (or the first start's laboratory setup) first, then a
// navigation list on the left (Home, Calibrate, Results, Users) over the screens. Screens talk
// to each other only through this window's connections and the shared AppContext.
#pragma once

#include <triaxcal/ui/app_context.hpp>

#include <QMainWindow>

class QListWidget;
class QStackedWidget;

namespace triaxcal::ui {

class CalibratePage;
class HomePage;
class ResultsPage;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(AppContext& context, QWidget* parent = nullptr);

    enum class Screen { home, calibrate, results, references, devices, users, settings };
    void show_screen(Screen screen);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void signed_in();
    void sign_out();

    AppContext& context_;
    QStackedWidget* outer_ = nullptr; ///< sign-in | first start | the application
    QListWidget* navigation_ = nullptr;
    QStackedWidget* screens_ = nullptr;
    HomePage* home_ = nullptr;
    CalibratePage* calibrate_ = nullptr;
    ResultsPage* results_ = nullptr;
};

} // namespace triaxcal::ui
