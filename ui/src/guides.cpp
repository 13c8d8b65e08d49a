// The user guides' folder (guides.hpp).
#include <triaxcal/ui/guides.hpp>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace triaxcal::ui {

QString guide_file_name(Guide guide) {
    switch (guide) {
    case Guide::operator_guide:
        break;
    case Guide::metrologist_guide:
        return QStringLiteral("metrologist-guide.md");
    case Guide::administrator_guide:
        return QStringLiteral("administrator-guide.md");
    }
    return QStringLiteral("operator-guide.md");
}

Guide guide_for_role(std::optional<store::Role> role) {
    if (!role) {
        return Guide::operator_guide;
    }
    switch (*role) {
    case store::Role::operator_:
        break;
    case store::Role::metrologist:
        return Guide::metrologist_guide;
    case store::Role::administrator:
        return Guide::administrator_guide;
    }
    return Guide::operator_guide;
}

QStringList guide_folders() {
    QStringList folders;
    const auto add = [&folders](const QString& folder) {
        const QString clean = QDir::cleanPath(QDir(folder).absolutePath());
        if (!folders.contains(clean)) {
            folders << clean;
        }
    };
    const QString override_folder = qEnvironmentVariable("TRIAXCAL_DOCS_DIR");
    if (!override_folder.isEmpty()) {
        add(override_folder);
    }
    add(QCoreApplication::applicationDirPath() + QStringLiteral("/../share/triaxcal/docs"));
#ifdef TRIAXCAL_SOURCE_DOCS_DIR
    add(QStringLiteral(TRIAXCAL_SOURCE_DOCS_DIR));
#endif
    return folders;
}

GuideLookup find_guide(const QString& file_name) {
    GuideLookup lookup;
    lookup.looked_in = guide_folders();
    for (const QString& folder : lookup.looked_in) {
        const QFileInfo file(QDir(folder).filePath(file_name));
        if (file.isFile() && file.isReadable()) {
            lookup.path = file.absoluteFilePath();
            break;
        }
    }
    return lookup;
}

} // namespace triaxcal::ui
