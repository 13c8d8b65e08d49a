// The checks of check(), on any connection (the open database, or a backup read-only), private
// to core/store.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/check.hpp>
#include <triaxcal/store/raw_store.hpp>

#include <QSqlDatabase>

namespace triaxcal::store::detail {

/// Runs every check of check() on `connection`, whose raw folder is `raw`; `what` names the
/// database in messages.
Result<CheckReport> check_connection(QSqlDatabase& connection, const RawStore& raw,
                                     const std::string& what);

} // namespace triaxcal::store::detail
