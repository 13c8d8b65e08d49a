// The laboratory's signing identity in the database: the X.509 certificate (public) in the
// setting "signing_identity", with the path of its private key file (PEM, readable by its owner
// only) and the certificates of the keys it replaced. On the simulated default,
// ensure_laboratory_key creates a key and a self-signed certificate naming the laboratory on first
// start; a laboratory installs its own with install_laboratory_key (e.g. one issued by its
// organisation's CA).
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/report/lab_key.hpp>
#include <triaxcal/store/database.hpp>

#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace triaxcal::session {

/// The laboratory's certificate (PEM), or nothing before a key exists.
Result<std::optional<std::string>> laboratory_certificate(store::Database& db);

/// Every certificate the laboratory has signed with: the current one first, then those of the
/// keys it replaced, newest first (empty before a key exists). Installing a new key keeps the
/// one it replaces here, so what was issued with it still verifies (verify_certificate_file).
Result<std::vector<std::string>> laboratory_certificates(store::Database& db);

/// The key and certificate; an error says what is missing (no key yet, the key file unreadable,
/// the key not matching the certificate).
Result<report::LabKey> laboratory_key(store::Database& db);

/// The key, created when there is none: an ECDSA P-256 key in the file beside the database
/// (`<database>.signing-key.pem`, mode 0600) and a self-signed certificate for the laboratory.
Result<report::LabKey> ensure_laboratory_key(store::Database& db, const store::Actor& actor);

/// Installs a laboratory's own key file and certificate (checked to belong together), audited.
/// The key is not copied: its path is stored, relative to the database's folder when the key is
/// in it (so the three move together), otherwise absolute.
Result<bool> install_laboratory_key(store::Database& db, const store::Actor& actor,
                                    const QString& key_file, const std::string& certificate_pem);

} // namespace triaxcal::session
