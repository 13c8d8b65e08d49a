// JSON forms of the engine's vectors, matrices and figures, for the *_json columns (private to
// core/store). Numbers are written in their shortest exact form (Qt's), so they read back bit
// for bit; an infinite number of degrees of freedom is written as null.
#pragma once

#include <triaxcal/engine/quality.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/types.hpp>

#include <Eigen/Core>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <string>
#include <string_view>

namespace triaxcal::store::detail {

QJsonArray matrix_to_json(const Eigen::Matrix3d& m); ///< [[row 0], [row 1], [row 2]]
Result<Eigen::Matrix3d> matrix_from_json(const QJsonValue& v, std::string_view field);
QJsonArray vector_to_json(const Eigen::Vector3d& v);
Result<Eigen::Vector3d> vector_from_json(const QJsonValue& v, std::string_view field);
QJsonArray complex_vector_to_json(const Vector3c& v); ///< [[re, im], [re, im], [re, im]]
Result<Vector3c> complex_vector_from_json(const QJsonValue& v, std::string_view field);

/// A number, or null when it is not finite (an infinite dof).
QJsonValue number_or_null(double v);
/// The number, infinity for null; nothing for anything else.
std::optional<double> number_or_infinity(const QJsonValue& v);

QJsonObject quality_to_json(const engine::QualityFigures& q);
Result<engine::QualityFigures> quality_from_json(const QJsonValue& v, std::string_view field);

/// Parses JSON text (object, array or scalar); an error names `what`.
Result<QJsonValue> parse_json(std::string_view text, std::string_view what);
Result<QJsonObject> parse_json_object(std::string_view text, std::string_view what);

/// A required number member of an object; an error names `field`.
Result<double> number_member(const QJsonObject& o, const char* key, std::string_view field);

} // namespace triaxcal::store::detail
