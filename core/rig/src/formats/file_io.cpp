// Whole-file reads and atomic writes (file_io.hpp).
#include "file_io.hpp"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

namespace triaxcal::rig::formats {

Result<QByteArray> read_whole_file(const QString& path, const char* what) {
    const QFileInfo info(path);
    if (!info.exists()) {
        return make_error(to_std(path) + ": no such file (expected " + what + ")");
    }
    if (info.isDir()) {
        return make_error(to_std(path) + ": is a directory; expected " + what);
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return make_error(to_std(path) + ": cannot open " + what + " (" +
                          to_std(file.errorString()) + ")");
    }
    QByteArray bytes = file.readAll();
    if (file.error() != QFileDevice::NoError) {
        return make_error(to_std(path) + ": cannot read " + what + " (" +
                          to_std(file.errorString()) + ")");
    }
    return bytes;
}

Result<bool> write_file_atomically(const QString& path, QByteArrayView bytes, const char* what) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        return make_error(to_std(path) + ": cannot create " + what + " (" +
                          to_std(file.errorString()) + ")");
    }
    if (file.write(bytes.data(), bytes.size()) != bytes.size() || !file.commit()) {
        return make_error(to_std(path) + ": cannot write " + what + " (" +
                          to_std(file.errorString()) + ")");
    }
    return true;
}

} // namespace triaxcal::rig::formats
