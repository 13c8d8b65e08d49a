// Private helpers of the evaluation files: numbers in messages and the JSON forms of matrices
// and vectors. Qt 6 writes a double in its shortest form that reads back exactly, so these JSON
// numbers round-trip bit for bit; a non-finite number (an infinite dof) becomes null.
#pragma once

#include <triaxcal/engine/types.hpp>

#include <Eigen/Core>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>

#include <array>
#include <charconv>
#include <cmath>
#include <string>

namespace triaxcal::session::detail {

/// The shortest decimal that reads back as `v` ("80", "0.1", "1e-05").
inline std::string number(double v) {
    std::array<char, 32> buf{};
    const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return ec == std::errc{} ? std::string(buf.data(), end) : std::string("?");
}

inline QJsonValue number_or_null(double v) {
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

inline QJsonArray matrix_json(const Eigen::Matrix3d& m) {
    QJsonArray rows;
    for (int r = 0; r < 3; ++r) {
        rows.append(QJsonArray{number_or_null(m(r, 0)), number_or_null(m(r, 1)),
                               number_or_null(m(r, 2))});
    }
    return rows;
}

inline QJsonArray vector_json(const Eigen::Vector3d& v) {
    return QJsonArray{number_or_null(v(0)), number_or_null(v(1)), number_or_null(v(2))};
}

inline QJsonArray complex_vector_json(const Vector3c& v) {
    QJsonArray out;
    for (int k = 0; k < 3; ++k) {
        out.append(QJsonArray{number_or_null(v(k).real()), number_or_null(v(k).imag())});
    }
    return out;
}

inline std::string compact(const QJsonObject& o) {
    return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}
inline std::string compact(const QJsonArray& a) {
    return QJsonDocument(a).toJson(QJsonDocument::Compact).toStdString();
}

inline QString qstr(const std::string& s) { return QString::fromStdString(s); }

/// "x", "y", "z".
inline QString axis_name(int k) {
    static const char* const names[] = {"x", "y", "z"};
    return QString::fromLatin1(names[k]);
}

} // namespace triaxcal::session::detail
