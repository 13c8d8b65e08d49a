// What a calibration certificate says, as plain data: everything ISO/IEC 17025:2017 §7.8.2.1
// and §7.8.4.1 ask of a calibration certificate, the results table and the signatures. The
// session layer fills it from the database (session/certificate_issue.hpp); the PDF
// (pdf_certificate.hpp) and the DCC XML (dcc.hpp) are two renderings of the same content, so
// what one states the other states too.
//
// The content has two layers. The body is what the signatories sign: everything but the
// signature manifestations, the authorising person (the approver), the date of issue and the
// issuer. The issued content adds those.
// Each layer has a canonical JSON form (sorted keys, compact) and its SHA-256: the signatures in
// the database bind body_sha256(), the QR code and the files carry content_sha256().
//
// check_completeness() names every mandatory item that is missing: a certificate that lacks one
// is never issued.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <QJsonObject>

namespace triaxcal::report {

struct Party {
    std::string name;
    std::string address;
    std::string contact;       ///< e-mail or telephone
    std::string accreditation; ///< the laboratory's accreditation, e.g. "ACCREDIA LAT N° 123"
};

/// The calibrated item: a 3-axis digital accelerometer.
struct Item {
    std::string description = "3-axis digital MEMS accelerometer";
    std::string manufacturer;
    std::string model;
    std::string serial;
    double nominal_lsb_per_g = 0.0; ///< the declared scale, 0 when none
    double range_g = 0.0;           ///< full scale ±g
    double odr_hz = 0.0;            ///< nominal output data rate
    std::string condition;          ///< its condition on receipt, e.g. "no visible damage"
};

/// The reference accelerometer and its calibration certificate (the traceability chain).
struct Traceability {
    std::string reference_description; ///< "Brüel & Kjær 8305 s/n 123456"
    std::string certificate_number;
    std::string calibrated_by;  ///< the laboratory that calibrated the reference
    std::string calibrated_on;  ///< YYYY-MM-DD
    std::string due_on;         ///< YYYY-MM-DD
    std::string statement;      ///< the sentence printed, e.g. "traceable to the SI through …"
};

/// One inclined plane used, with the characterisation whose spurious motion corrected it.
struct PlaneUsed {
    std::string code;              ///< "P35"
    double tilt_deg = 0.0;
    std::string characterised_on;  ///< YYYY-MM-DD
    std::vector<double> rotations_deg; ///< the rotations ω mounted on it
};

struct Conditions {
    std::string temperature; ///< e.g. "(23.1 ± 0.4) °C"; required
    std::string humidity;    ///< e.g. "(45 ± 3) %rh"; empty when not measured
    std::string pressure;    ///< e.g. "(1013 ± 2) hPa"; empty when not measured
};

/// The results at one frequency. Axes are x, y, z (index 0, 1, 2).
struct FrequencyResult {
    double frequency_hz = 0.0;
    std::array<double, 3> S{};  ///< main sensitivities S_xx, S_yy, S_zz in CertificateContent::unit
    std::array<double, 3> U{};  ///< their expanded uncertainties, same unit
    std::array<double, 3> k{};  ///< their coverage factors
    /// Transverse sensitivity ratios in %: x: S_xy/S_xx, S_xz/S_xx; y: S_yx/S_yy, S_yz/S_yy;
    /// z: S_zx/S_zz, S_zy/S_zz.
    std::array<std::array<double, 2>, 3> transverse_percent{};
    std::array<std::array<double, 2>, 3> transverse_U_percent{}; ///< their expanded uncertainties
    std::array<double, 3> max_transverse_percent{}; ///< √(S_kj² + S_kl²)/S_kk in %
    /// Deviation of S_kk from the nominal scale in %, when the item declares one.
    std::optional<std::array<double, 3>> deviation_from_nominal_percent;
    bool gum_validated = true; ///< JCGM 101 §8: the GUM result agrees with Monte Carlo
    std::vector<std::string> gum_not_validated; ///< elements that failed it, e.g. "Syx"
};

struct SignatureManifestation {
    std::string meaning;     ///< "performed", "reviewed", "approved"
    std::string signer_name; ///< printed name
    std::string signer_role; ///< "operator", "metrologist", "administrator"
    std::string signed_at;   ///< ISO 8601 UTC, e.g. "2026-12-18T10:00:00Z"
};

struct CertificateContent {
    // --- §7.8.2.1 a-d: title, laboratory, place, identification -----------------------------
    std::string title = "Calibration certificate";
    std::string number; ///< the unique identifier, on every page
    Party laboratory;
    std::string place; ///< where the calibration was performed
    // --- e: customer --------------------------------------------------------------------------
    Party customer;
    // --- f: method ----------------------------------------------------------------------------
    std::string method;           ///< the procedure, in words
    std::string correction_model; ///< "rotation" or "imeko2020", with its description
    std::vector<PlaneUsed> planes;
    // --- g: item --------------------------------------------------------------------------------
    Item item;
    // --- h-j: dates (YYYY-MM-DD) ----------------------------------------------------------------
    std::string received_on;
    std::string calibrated_from; ///< first measurement
    std::string calibrated_to;   ///< last measurement (same as from for one day)
    std::string issued_on;       ///< issued content only
    // --- l: scope -------------------------------------------------------------------------------
    std::string scope_statement = "The results relate only to the item calibrated.";
    // --- m: results -------------------------------------------------------------------------------
    std::string unit = "LSB/(m/s^2)"; ///< of S and U (FORMATS.md §6)
    std::vector<FrequencyResult> results; ///< in frequency order
    // --- n: deviations, additions, exclusions (e.g. frequencies not evaluated) ------------------
    std::vector<std::string> deviations; ///< empty: "none" is printed (the item is still stated)
    // --- §7.8.4.1 -----------------------------------------------------------------------------------
    std::string uncertainty_statement; ///< a: how U, k and the coverage probability are meant
    double coverage_probability = 0.9545;
    Conditions conditions;   ///< b
    Traceability traceability; ///< c
    std::string adjustment = "The item was not adjusted: the results are as received."; ///< d
    std::string conformity = "No statement of conformity to a specification is made."; ///< e
    // --- the record behind it ------------------------------------------------------------------------
    std::string session_uuid;
    int result_revision = 0;
    std::string software; ///< "TriaxCal 0.1.0"
    std::string remarks;
    /// A reissue: the certificate this one replaces and why.
    std::string supersedes_number;
    std::string supersedes_reason;
    // --- issued content only --------------------------------------------------------------------------
    std::vector<SignatureManifestation> signatures; ///< in signing order
    std::string authorised_by;      ///< §7.8.2.1 o: the approving signatory's printed name
    std::string authorised_by_role; ///< their function
    std::string issued_by; ///< who issued it (printed name)
};

/// Canonical JSON of the body (no signatures, authorised_by, issued_on, issued_by).
QJsonObject body_json(const CertificateContent& content);
/// Canonical JSON of the whole content (the body and the issued-only fields).
QJsonObject content_json(const CertificateContent& content);
/// Reads body_json or content_json back (the fields absent stay empty); an error names the
/// field that is not as written.
Result<CertificateContent> content_from_json(const QJsonObject& json);

/// SHA-256 (lower-case hex) of the compact UTF-8 form of body_json / content_json.
std::string body_sha256(const CertificateContent& content);
std::string content_sha256(const CertificateContent& content);

/// A mandatory item that is missing, named for the person who must supply it.
struct MissingItem {
    std::string key;    ///< machine name, e.g. "customer", "received_on"
    std::string clause; ///< e.g. "ISO/IEC 17025:2017 §7.8.2.1 e"
    std::string what;   ///< e.g. "the customer's name"
};

enum class Completeness {
    body,   ///< what must be there before anyone signs
    issued, ///< also the three signatures (performed, reviewed, approved), the issue date, issuer
};

/// Every mandatory item that is missing (empty: complete).
std::vector<MissingItem> check_completeness(const CertificateContent& content,
                                            Completeness level);

/// "the customer's name (ISO/IEC 17025:2017 §7.8.2.1 e), the date of receipt (…)": for errors.
std::string describe_missing(const std::vector<MissingItem>& missing);

} // namespace triaxcal::report
