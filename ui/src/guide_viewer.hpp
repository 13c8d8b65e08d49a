// The user guides in a window of their own, beside the application (not modal): a guide's
// Markdown in a QTextBrowser with its images (paths relative to the guide, scaled down to the
// window's width), links to other Markdown files followed in the same window, web links opened
// in the desktop's browser (QDesktopServices), Back and Forward. When no folder has the guide
// (guides.hpp), the window says which folders it looked in instead of staying blank.
#pragma once

#include <triaxcal/ui/guides.hpp>

#include <QTextBrowser>
#include <QWidget>

class QLabel;
class QStackedWidget;
class QToolButton;

namespace triaxcal::ui {

/// The Markdown view: a QTextBrowser whose images are scaled down to fit the window and whose
/// links to a section (#anchor) find its heading.
class GuideBrowser : public QTextBrowser {
    Q_OBJECT

public:
    using QTextBrowser::QTextBrowser;
    QVariant loadResource(int type, const QUrl& name) override;
    /// Scrolls to the heading whose GitHub-style anchor is `anchor` ("#the-files"); false when
    /// the page has none.
    bool scroll_to_heading(const QString& anchor);
};

class GuideViewer : public QWidget {
    Q_OBJECT

public:
    /// A window of its own (Qt::Window), owned by `parent`.
    explicit GuideViewer(QWidget* parent = nullptr);

    /// Shows the guide, found by find_guide(), or the folders looked in.
    void show_guide(Guide guide);
    /// Shows `file_name` (a Markdown file) from the guides' folders, or the folders looked in.
    void show_file(const QString& file_name);

    /// The file shown, absolute; empty while the window says a guide was not found.
    QString shown_file() const;
    /// Whether the window says a guide was not found (and where it looked).
    bool showing_missing() const;
    /// The text of the not-found message.
    QString missing_text() const;
    QTextBrowser& browser() { return *browser_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    /// A link clicked in a guide.
    void follow(const QUrl& url);
    void show_markdown(const QUrl& url);
    void show_missing(const QString& file_name, const QStringList& looked_in);
    void go_back();
    void go_forward();
    void update_navigation();
    void update_title();
    void retranslate();

    QStackedWidget* pages_ = nullptr; ///< the browser | the not-found message
    GuideBrowser* browser_ = nullptr;
    QLabel* missing_ = nullptr;
    QLabel* status_ = nullptr;
    QToolButton* back_ = nullptr;
    QToolButton* forward_ = nullptr;
    QString missing_file_;
    QStringList missing_folders_;
};

} // namespace triaxcal::ui
