// The user guides' window (guide_viewer.hpp).
#include "guide_viewer.hpp"

#include <QAbstractTextDocumentLayout>
#include <QDesktopServices>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHash>
#include <QImage>
#include <QLabel>
#include <QScrollBar>
#include <QStackedWidget>
#include <QStyle>
#include <QTextBlock>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace triaxcal::ui {

namespace {

enum Page { browser_page = 0, missing_page = 1 };

bool is_markdown(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("md") || suffix == QLatin1String("markdown");
}

/// A heading's anchor as GitHub makes it, which the guides' links use ("The laboratory's signing
/// key" → "the-laboratorys-signing-key", "Uncertainty (§6)" → "uncertainty-6").
QString heading_anchor(const QString& heading) {
    QString anchor;
    for (const QChar c : heading.trimmed().toLower()) {
        if (c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_')) {
            anchor += c;
        } else if (c.isSpace()) {
            anchor += QLatin1Char('-');
        }
    }
    return anchor;
}

} // namespace

bool GuideBrowser::scroll_to_heading(const QString& anchor) {
    // Qt's Markdown import gives headings no anchor names: they are found by their text, with
    // GitHub's "-1", "-2" for repeated headings.
    QHash<QString, int> seen;
    for (QTextBlock b = document()->begin(); b.isValid(); b = b.next()) {
        if (b.blockFormat().headingLevel() == 0) {
            continue;
        }
        const QString base = heading_anchor(b.text());
        const int n = seen.value(base, 0);
        seen.insert(base, n + 1);
        const QString name = n == 0 ? base : QStringLiteral("%1-%2").arg(base).arg(n);
        if (name.compare(anchor, Qt::CaseInsensitive) == 0) {
            setTextCursor(QTextCursor(b));
            const QRectF where = document()->documentLayout()->blockBoundingRect(b);
            verticalScrollBar()->setValue(static_cast<int>(where.top()));
            return true;
        }
    }
    scrollToAnchor(anchor); // an explicit <a name> in the page, if any
    return false;
}

QVariant GuideBrowser::loadResource(int type, const QUrl& name) {
    QVariant loaded = QTextBrowser::loadResource(type, name);
    if (type != QTextDocument::ImageResource) {
        return loaded;
    }
    QImage image;
    if (loaded.userType() == QMetaType::QByteArray) {
        image.loadFromData(loaded.toByteArray());
    } else if (loaded.userType() == QMetaType::QImage) {
        image = loaded.value<QImage>();
    }
    if (image.isNull()) {
        return loaded;
    }
    // Screenshots are as wide as the application's window: they are shown to fit this one
    // (before it is first shown, its width less its margins and the vertical scroll bar).
    int available = window()->width() - 64;
    if (isVisible()) {
        available = std::min(available, viewport()->width());
    }
    const int margins = 2 * static_cast<int>(document()->documentMargin()) + 8;
    const int widest = std::max(320, available - margins);
    return image.width() > widest ? image.scaledToWidth(widest, Qt::SmoothTransformation) : image;
}

GuideViewer::GuideViewer(QWidget* parent) : QWidget(parent, Qt::Window) {
    setObjectName(QStringLiteral("guideViewer"));
    setAttribute(Qt::WA_DeleteOnClose, false); // kept by its owner, shown again on request
    auto* layout = new QVBoxLayout(this);
    auto* bar = new QHBoxLayout;
    back_ = new QToolButton(this);
    back_->setObjectName(QStringLiteral("guideBack"));
    back_->setIcon(style()->standardIcon(QStyle::SP_ArrowBack));
    back_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    back_->setShortcut(QKeySequence::Back);
    forward_ = new QToolButton(this);
    forward_->setObjectName(QStringLiteral("guideForward"));
    forward_->setIcon(style()->standardIcon(QStyle::SP_ArrowForward));
    forward_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    forward_->setShortcut(QKeySequence::Forward);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("guideStatus"));
    status_->setWordWrap(true);
    bar->addWidget(back_);
    bar->addWidget(forward_);
    bar->addWidget(status_, 1);
    layout->addLayout(bar);

    pages_ = new QStackedWidget(this);
    browser_ = new GuideBrowser(pages_);
    browser_->setObjectName(QStringLiteral("guideBrowser"));
    browser_->setOpenLinks(false); // follow() decides: here, or in the desktop's browser
    missing_ = new QLabel(pages_);
    missing_->setObjectName(QStringLiteral("guideMissing"));
    missing_->setTextFormat(Qt::RichText);
    missing_->setWordWrap(true);
    missing_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    missing_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    missing_->setMargin(24);
    pages_->addWidget(browser_);
    pages_->addWidget(missing_);
    layout->addWidget(pages_, 1);

    connect(back_, &QToolButton::clicked, this, &GuideViewer::go_back);
    connect(forward_, &QToolButton::clicked, this, &GuideViewer::go_forward);
    connect(browser_, &QTextBrowser::anchorClicked, this, &GuideViewer::follow);
    connect(browser_, &QTextBrowser::historyChanged, this, &GuideViewer::update_navigation);
    connect(browser_, &QTextBrowser::sourceChanged, this, &GuideViewer::update_title);
    retranslate();
    update_navigation();
    resize(980, 760);
}

void GuideViewer::show_guide(Guide guide) {
    show_file(guide_file_name(guide));
}

void GuideViewer::show_file(const QString& file_name) {
    const GuideLookup lookup = find_guide(file_name);
    if (lookup.path.isEmpty()) {
        show_missing(file_name, lookup.looked_in);
        return;
    }
    show_markdown(QUrl::fromLocalFile(lookup.path));
}

void GuideViewer::show_markdown(const QUrl& url) {
    status_->clear();
    missing_file_.clear();
    missing_folders_.clear();
    pages_->setCurrentIndex(browser_page);
    if (browser_->source() == url) {
        browser_->reload(); // the file may have changed since
    } else {
        browser_->setSource(url, QTextDocument::MarkdownResource);
    }
    if (url.hasFragment()) {
        browser_->scroll_to_heading(url.fragment());
    }
    update_title();
    update_navigation();
}

void GuideViewer::show_missing(const QString& file_name, const QStringList& looked_in) {
    missing_file_ = file_name;
    missing_folders_ = looked_in;
    QString folders;
    for (const QString& folder : looked_in) {
        folders += QStringLiteral("<li><code>%1</code></li>").arg(folder.toHtmlEscaped());
    }
    missing_->setText(
        tr("<h2>The guide is not here</h2><p>%1 was not found in any of the folders where "
           "TriaxCal looks for its guides:</p><ul>%2</ul><p>The Debian package installs them "
           "in /usr/share/triaxcal/docs; the environment variable TRIAXCAL_DOCS_DIR names "
           "another folder.</p>")
            .arg(QStringLiteral("<code>%1</code>").arg(file_name.toHtmlEscaped()), folders));
    pages_->setCurrentIndex(missing_page);
    status_->clear();
    update_title();
    update_navigation();
}

QString GuideViewer::shown_file() const {
    return showing_missing() ? QString() : browser_->source().toLocalFile();
}

bool GuideViewer::showing_missing() const {
    return pages_->currentIndex() == missing_page;
}

QString GuideViewer::missing_text() const {
    return missing_->text();
}

void GuideViewer::follow(const QUrl& link) {
    status_->clear();
    const QString scheme = link.scheme().toLower();
    if (link.isRelative() && link.path().isEmpty() && link.hasFragment()) {
        show_markdown(browser_->source().resolved(link)); // a section of this page, in history
        return;
    }
    if (!link.isRelative() && scheme != QLatin1String("file")) {
        // http(s), mailto: the desktop's own programs.
        if (!QDesktopServices::openUrl(link)) {
            status_->setText(tr("%1 cannot be opened on this computer.").arg(link.toString()));
        }
        return;
    }
    const QUrl target = browser_->source().resolved(link);
    const QString path = target.toLocalFile();
    if (!QFileInfo::exists(path)) {
        status_->setText(
            tr("The link leads to %1, which is not there.").arg(QDir::toNativeSeparators(path)));
        return;
    }
    if (is_markdown(path)) {
        show_markdown(target);
    } else if (!QDesktopServices::openUrl(QUrl::fromLocalFile(path))) {
        status_->setText(
            tr("%1 cannot be opened on this computer.").arg(QDir::toNativeSeparators(path)));
    }
}

void GuideViewer::go_back() {
    if (showing_missing()) {
        if (!browser_->source().isEmpty()) {
            pages_->setCurrentIndex(browser_page); // what was shown before the missing guide
        }
    } else {
        browser_->backward();
    }
    status_->clear();
    update_title();
    update_navigation();
}

void GuideViewer::go_forward() {
    if (!showing_missing()) {
        browser_->forward();
    }
    status_->clear();
    update_title();
    update_navigation();
}

void GuideViewer::update_navigation() {
    back_->setEnabled(showing_missing() ? !browser_->source().isEmpty()
                                        : browser_->isBackwardAvailable());
    forward_->setEnabled(!showing_missing() && browser_->isForwardAvailable());
}

void GuideViewer::update_title() {
    QString title;
    if (showing_missing()) {
        title = tr("Guide not found");
    } else {
        // The first heading of the page (its "# Title"), else the file's name.
        for (QTextBlock b = browser_->document()->begin(); b.isValid(); b = b.next()) {
            if (b.blockFormat().headingLevel() > 0 && !b.text().trimmed().isEmpty()) {
                title = b.text().trimmed();
                break;
            }
        }
        if (title.isEmpty()) {
            title = QFileInfo(browser_->source().toLocalFile()).completeBaseName();
        }
    }
    setWindowTitle(tr("%1 — TriaxCal").arg(title));
}

void GuideViewer::retranslate() {
    back_->setText(tr("Back"));
    back_->setToolTip(
        tr("The page shown before (%1)")
            .arg(QKeySequence(QKeySequence::Back).toString(QKeySequence::NativeText)));
    forward_->setText(tr("Forward"));
    forward_->setToolTip(
        tr("The page shown next (%1)")
            .arg(QKeySequence(QKeySequence::Forward).toString(QKeySequence::NativeText)));
    if (showing_missing()) {
        show_missing(missing_file_, missing_folders_);
    }
    update_title();
}

void GuideViewer::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

} // namespace triaxcal::ui
