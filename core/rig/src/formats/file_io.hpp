// Whole-file reads and atomic writes for the format readers and writers (private to core/rig).
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <string>

namespace triaxcal::rig::formats {

/// The bytes of a file; the error names the path and what `what` the file was meant to be.
Result<QByteArray> read_whole_file(const QString& path, const char* what);

/// Writes `bytes` through QSaveFile: the file is either the old one or the new one, never half
/// written. The error names the path.
Result<bool> write_file_atomically(const QString& path, QByteArrayView bytes, const char* what);

inline std::string to_std(const QString& s) {
    return s.toStdString();
}

} // namespace triaxcal::rig::formats
