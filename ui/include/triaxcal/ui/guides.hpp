// Where the user guides are (docs/operator-guide.md, docs/metrologist-guide.md,
// docs/administrator-guide.md, Markdown with images beside them) and which one a role reads.
// Looked for, in order: the folder named by the environment variable TRIAXCAL_DOCS_DIR (a
// laboratory's own guides, the tests), the installed folder <bin>/../share/triaxcal/docs (the
// Debian package: /usr/bin/triaxcal, /usr/share/triaxcal/docs), and the source tree's docs
// folder (a build tree, TRIAXCAL_SOURCE_DOCS_DIR). The first folder that has the file wins.
#pragma once

#include <triaxcal/store/users.hpp>

#include <QString>
#include <QStringList>

#include <optional>

namespace triaxcal::ui {

enum class Guide { operator_guide, metrologist_guide, administrator_guide };

/// "operator-guide.md", "metrologist-guide.md", "administrator-guide.md".
QString guide_file_name(Guide guide);

/// The guide of a role: the operator's, the metrologist's or the administrator's; before
/// sign-in (nothing), the operator's.
Guide guide_for_role(std::optional<store::Role> role);

/// The folders the guides are looked for in, in order, as absolute clean paths (TRIAXCAL_DOCS_DIR
/// only when it is set and not empty; the source tree's only in a build that knows it).
QStringList guide_folders();

struct GuideLookup {
    QString path;          ///< the file found, absolute; empty when no folder has it
    QStringList looked_in; ///< guide_folders() at the time of the lookup
};

/// Looks for `file_name` (e.g. "operator-guide.md") in guide_folders().
GuideLookup find_guide(const QString& file_name);

} // namespace triaxcal::ui
