// The content-addressed raw-record folder (raw_store.hpp). POSIX calls where Qt has no
// equivalent: fsync of a file and of a folder, link() that refuses to replace a file.
#include <triaxcal/store/raw_store.hpp>

#include <QCryptographicHash>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryFile>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <optional>
#include <stdio.h> // renameat2
#include <sys/stat.h>
#include <unistd.h>

namespace triaxcal::store {

namespace {

std::string errno_text() {
    return std::strerror(errno);
}

/// Makes a folder's entries (a new file name, a new subfolder) durable.
bool fsync_directory(const QString& dir) {
    const QByteArray name = QFile::encodeName(dir);
    const int fd = ::open(name.constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        return false;
    }
    const bool ok = ::fsync(fd) == 0;
    ::close(fd);
    return ok;
}

/// mkpath, then fsync the parent of every folder that was created, so the file's path survives
/// a crash together with the file.
bool make_durable_path(const QString& dir) {
    QStringList created;
    QString d = QDir::cleanPath(QFileInfo(dir).absoluteFilePath());
    while (!QFileInfo::exists(d)) {
        created.prepend(d);
        const QString parent = QFileInfo(d).absolutePath();
        if (parent == d) {
            break;
        }
        d = parent;
    }
    if (!QDir().mkpath(dir)) {
        return false;
    }
    for (const QString& c : created) {
        if (!fsync_directory(QFileInfo(c).absolutePath())) {
            return false;
        }
    }
    return true;
}

bool is_hex(QStringView s) {
    for (QChar c : s) {
        if (!((c >= QLatin1Char('0') && c <= QLatin1Char('9')) ||
              (c >= QLatin1Char('a') && c <= QLatin1Char('f')))) {
            return false;
        }
    }
    return true;
}

/// The hash a file in the folder stands for, when it is named root/ab/<62 hex>.bin.
std::optional<std::string> record_name(const QFileInfo& fi, const QString& root_abs) {
    const QString sub = fi.dir().dirName();
    const QString name = fi.fileName();
    const bool well_named = fi.dir().absolutePath() == root_abs + QLatin1Char('/') + sub &&
                            sub.size() == 2 && is_hex(sub) && name.size() == 66 &&
                            name.endsWith(QLatin1String(".bin")) &&
                            is_hex(QStringView(name).left(62));
    if (!well_named) {
        return std::nullopt;
    }
    return (sub + name.left(62)).toStdString();
}

/// Links `from` to `to`, never replacing `to`: link(2) where the filesystem has hard links,
/// otherwise renameat2(RENAME_NOREPLACE). Returns 0, or the errno (EEXIST when `to` exists).
int place_without_replacing(const QString& from, const QString& to, bool& linked) {
    const QByteArray f = QFile::encodeName(from);
    const QByteArray t = QFile::encodeName(to);
    linked = false;
    if (::link(f.constData(), t.constData()) == 0) {
        linked = true;
        return 0;
    }
    if (errno == EEXIST) {
        return EEXIST;
    }
    if (::renameat2(AT_FDCWD, f.constData(), AT_FDCWD, t.constData(), RENAME_NOREPLACE) == 0) {
        return 0;
    }
    return errno;
}

} // namespace

RawStore::RawStore(QString root) : root_(std::move(root)) {}

bool RawStore::is_valid_hash(std::string_view sha256) {
    if (sha256.size() != 64) {
        return false;
    }
    for (char c : sha256) {
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) {
            return false;
        }
    }
    return true;
}

std::string RawStore::sha256_hex(QByteArrayView data) {
    return QCryptographicHash::hash(data, QCryptographicHash::Sha256).toHex().toStdString();
}

QString RawStore::file_path(std::string_view sha256) const {
    const QString hex = QString::fromLatin1(sha256.data(), static_cast<qsizetype>(sha256.size()));
    return root_ + QLatin1Char('/') + hex.left(2) + QLatin1Char('/') + hex.mid(2) +
           QStringLiteral(".bin");
}

RawFileState RawStore::verify(std::string_view sha256, std::int64_t expected_size) const {
    if (!is_valid_hash(sha256)) {
        return RawFileState::corrupt;
    }
    QFile file(file_path(sha256));
    if (!file.exists()) {
        return RawFileState::missing;
    }
    if (!file.open(QIODevice::ReadOnly)) {
        return RawFileState::unreadable;
    }
    if (expected_size >= 0 && file.size() != expected_size) {
        return RawFileState::corrupt;
    }
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!hash.addData(&file)) {
        return RawFileState::unreadable;
    }
    return hash.result().toHex().toStdString() == sha256 ? RawFileState::ok : RawFileState::corrupt;
}

Result<QByteArray> RawStore::get(std::string_view sha256) const {
    const std::string name(sha256);
    if (!is_valid_hash(sha256)) {
        return make_error("'" + name + "' is not a SHA-256 (64 lowercase hex digits)");
    }
    const QString path = file_path(sha256);
    QFile file(path);
    if (!file.exists()) {
        return make_error("raw record " + name + " is missing (" + path.toStdString() +
                          "): restore the raw folder from a backup");
    }
    if (!file.open(QIODevice::ReadOnly)) {
        return make_error("cannot read raw record " + path.toStdString() + ": " +
                          file.errorString().toStdString());
    }
    QByteArray data = file.readAll();
    if (file.error() != QFileDevice::NoError) {
        return make_error("cannot read raw record " + path.toStdString() + ": " +
                          file.errorString().toStdString());
    }
    const std::string actual = sha256_hex(data);
    if (actual != name) {
        return make_error("raw record " + path.toStdString() +
                          " is corrupt: its content hashes to " + actual +
                          "; restore it from a backup");
    }
    return data;
}

Result<RawRef> RawStore::put(QByteArrayView data) const {
    RawRef ref{sha256_hex(data), static_cast<std::int64_t>(data.size())};
    const QString path = file_path(ref.sha256);
    const auto existing = [&]() -> Result<RawRef> {
        switch (verify(ref.sha256, ref.size_bytes)) {
        case RawFileState::ok:
            return ref;
        case RawFileState::corrupt:
            return make_error("raw record " + path.toStdString() +
                              " exists but is corrupt; it is never overwritten: restore it from a "
                              "backup (db check lists every damaged record)");
        default:
            return make_error("raw record " + path.toStdString() + " exists but cannot be read");
        }
    };
    if (QFileInfo::exists(path)) {
        return existing();
    }
    const QString dir = QFileInfo(path).absolutePath();
    if (!make_durable_path(dir)) {
        return make_error("cannot create the raw-record folder " + dir.toStdString() + ": " +
                          errno_text());
    }
    QTemporaryFile tmp(dir + QStringLiteral("/.tmp-XXXXXX"));
    if (!tmp.open()) {
        return make_error("cannot write in the raw-record folder " + dir.toStdString() + ": " +
                          tmp.errorString().toStdString());
    }
    if (tmp.write(data.data(), data.size()) != data.size() || !tmp.flush()) {
        return make_error("cannot write raw record " + path.toStdString() + ": " +
                          tmp.errorString().toStdString() + " (is the disk full?)");
    }
    if (::fsync(tmp.handle()) != 0) {
        return make_error("cannot flush raw record " + path.toStdString() +
                          " to disk: " + errno_text());
    }
    if (::fchmod(tmp.handle(), 0444) != 0) {
        return make_error("cannot make raw record " + path.toStdString() +
                          " read-only: " + errno_text());
    }
    bool linked = false;
    const int placed = place_without_replacing(tmp.fileName(), path, linked);
    // After a link the temporary name goes (the record keeps its own); after a rename there is
    // no temporary name left to remove.
    tmp.setAutoRemove(linked || placed != 0);
    if (placed == EEXIST) {
        return existing(); // written meanwhile by another writer of the same bytes
    }
    if (placed != 0) {
        return make_error("cannot store raw record " + path.toStdString() + ": " +
                          std::strerror(placed));
    }
    tmp.close();
    if (linked) {
        (void)tmp.remove(); // if it stays, db check lists it as a stray file; harmless
    }
    if (!fsync_directory(dir)) {
        return make_error("cannot flush the raw-record folder " + dir.toStdString() + ": " +
                          errno_text());
    }
    return ref;
}

std::vector<std::string> RawStore::list() const {
    std::vector<std::string> hashes;
    const QString root_abs = QFileInfo(root_).absoluteFilePath();
    QDirIterator it(root_, QDir::Files | QDir::Hidden | QDir::System, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QFileInfo fi(it.nextFileInfo());
        if (auto hash = record_name(fi, root_abs)) {
            hashes.push_back(std::move(*hash));
        }
    }
    return hashes;
}

std::vector<QString> RawStore::stray_files() const {
    std::vector<QString> stray;
    const QString root_abs = QFileInfo(root_).absoluteFilePath();
    QDirIterator it(root_, QDir::Files | QDir::Hidden | QDir::System, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QFileInfo fi(it.nextFileInfo());
        if (!record_name(fi, root_abs)) {
            stray.push_back(fi.absoluteFilePath());
        }
    }
    return stray;
}

} // namespace triaxcal::store
