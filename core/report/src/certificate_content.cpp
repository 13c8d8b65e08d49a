// The certificate's content in canonical JSON, its hashes and its completeness check
// (certificate_content.hpp).
#include <triaxcal/report/certificate_content.hpp>
#include <triaxcal/report/lab_key.hpp>

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <cstdio>
#include <limits>

namespace triaxcal::report {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

/// A number as JSON; a non-finite one becomes null (completeness refuses it before issue).
QJsonValue num(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

template <std::size_t N> QJsonArray nums(const std::array<double, N>& a) {
    QJsonArray out;
    for (double v : a) {
        out.append(num(v));
    }
    return out;
}

QJsonArray strings(const std::vector<std::string>& v) {
    QJsonArray out;
    for (const std::string& s : v) {
        out.append(q(s));
    }
    return out;
}

QJsonObject party_json(const Party& p) {
    return {{"name", q(p.name)},
            {"address", q(p.address)},
            {"contact", q(p.contact)},
            {"accreditation", q(p.accreditation)}};
}

QJsonObject result_json(const FrequencyResult& r) {
    QJsonArray transverse;
    QJsonArray transverse_U;
    for (std::size_t k = 0; k < 3; ++k) {
        transverse.append(nums(r.transverse_percent[k]));
        transverse_U.append(nums(r.transverse_U_percent[k]));
    }
    QJsonObject out{{"frequency_hz", num(r.frequency_hz)},
                    {"S", nums(r.S)},
                    {"U", nums(r.U)},
                    {"k", nums(r.k)},
                    {"transverse_percent", transverse},
                    {"transverse_U_percent", transverse_U},
                    {"max_transverse_percent", nums(r.max_transverse_percent)},
                    {"gum_validated", r.gum_validated},
                    {"gum_not_validated", strings(r.gum_not_validated)}};
    if (r.deviation_from_nominal_percent) {
        out.insert("deviation_from_nominal_percent", nums(*r.deviation_from_nominal_percent));
    }
    return out;
}

std::string hash_of(const QJsonObject& object) {
    return sha256_hex(QJsonDocument(object).toJson(QJsonDocument::Compact));
}

bool blank(const std::string& s) {
    return s.find_first_not_of(" \t\r\n") == std::string::npos;
}

/// YYYY-MM-DD with a plausible month and day (the calendar itself is the caller's business).
bool is_date(const std::string& s) {
    if (s.size() != 10 || s[4] != '-' || s[7] != '-') {
        return false;
    }
    for (std::size_t i : {0U, 1U, 2U, 3U, 5U, 6U, 8U, 9U}) {
        if (s[i] < '0' || s[i] > '9') {
            return false;
        }
    }
    const int month = std::stoi(s.substr(5, 2));
    const int day = std::stoi(s.substr(8, 2));
    return month >= 1 && month <= 12 && day >= 1 && day <= 31;
}

constexpr const char* clause_general = "ISO/IEC 17025:2017 §7.8.2.1 ";
constexpr const char* clause_calibration = "ISO/IEC 17025:2017 §7.8.4.1 ";

} // namespace

QJsonObject body_json(const CertificateContent& c) {
    QJsonArray planes;
    for (const PlaneUsed& p : c.planes) {
        QJsonArray rotations;
        for (double r : p.rotations_deg) {
            rotations.append(num(r));
        }
        planes.append(QJsonObject{{"code", q(p.code)},
                                  {"tilt_deg", num(p.tilt_deg)},
                                  {"characterised_on", q(p.characterised_on)},
                                  {"rotations_deg", rotations}});
    }
    QJsonArray results;
    for (const FrequencyResult& r : c.results) {
        results.append(result_json(r));
    }
    const Item& i = c.item;
    const Traceability& t = c.traceability;
    return QJsonObject{
        {"format", "triaxcal-certificate/1"},
        {"title", q(c.title)},
        {"number", q(c.number)},
        {"laboratory", party_json(c.laboratory)},
        {"place", q(c.place)},
        {"customer", party_json(c.customer)},
        {"method", q(c.method)},
        {"correction_model", q(c.correction_model)},
        {"planes", planes},
        {"item",
         QJsonObject{{"description", q(i.description)},
                     {"manufacturer", q(i.manufacturer)},
                     {"model", q(i.model)},
                     {"serial", q(i.serial)},
                     {"nominal_lsb_per_g", num(i.nominal_lsb_per_g)},
                     {"range_g", num(i.range_g)},
                     {"odr_hz", num(i.odr_hz)},
                     {"condition", q(i.condition)}}},
        {"received_on", q(c.received_on)},
        {"calibrated_from", q(c.calibrated_from)},
        {"calibrated_to", q(c.calibrated_to)},
        {"scope_statement", q(c.scope_statement)},
        {"unit", q(c.unit)},
        {"results", results},
        {"deviations", strings(c.deviations)},
        {"uncertainty_statement", q(c.uncertainty_statement)},
        {"coverage_probability", num(c.coverage_probability)},
        {"conditions",
         QJsonObject{{"temperature", q(c.conditions.temperature)},
                     {"humidity", q(c.conditions.humidity)},
                     {"pressure", q(c.conditions.pressure)}}},
        {"traceability",
         QJsonObject{{"reference", q(t.reference_description)},
                     {"certificate_number", q(t.certificate_number)},
                     {"calibrated_by", q(t.calibrated_by)},
                     {"calibrated_on", q(t.calibrated_on)},
                     {"due_on", q(t.due_on)},
                     {"statement", q(t.statement)}}},
        {"adjustment", q(c.adjustment)},
        {"conformity", q(c.conformity)},
        {"session_uuid", q(c.session_uuid)},
        {"result_revision", c.result_revision},
        {"software", q(c.software)},
        {"remarks", q(c.remarks)},
        {"supersedes_number", q(c.supersedes_number)},
        {"supersedes_reason", q(c.supersedes_reason)},
    };
}

QJsonObject content_json(const CertificateContent& c) {
    QJsonObject out = body_json(c);
    QJsonArray signatures;
    for (const SignatureManifestation& s : c.signatures) {
        signatures.append(QJsonObject{{"meaning", q(s.meaning)},
                                      {"signer_name", q(s.signer_name)},
                                      {"signer_role", q(s.signer_role)},
                                      {"signed_at", q(s.signed_at)}});
    }
    out.insert("signatures", signatures);
    out.insert("authorised_by", q(c.authorised_by));
    out.insert("authorised_by_role", q(c.authorised_by_role));
    out.insert("issued_on", q(c.issued_on));
    out.insert("issued_by", q(c.issued_by));
    return out;
}

namespace {

/// Reads the fields of body_json/content_json back; `bad` names the first field that is not as
/// written (wrong type), absent fields stay as default-constructed.
class Reader {
public:
    std::string bad;

    std::string text(const QJsonObject& o, const char* key) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isUndefined() && !v.isString()) {
            fail(key);
        }
        return v.toString().toStdString();
    }
    double number(const QJsonObject& o, const char* key) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isNull()) {
            return std::numeric_limits<double>::quiet_NaN(); // written for a non-finite number
        }
        if (!v.isUndefined() && !v.isDouble()) {
            fail(key);
        }
        return v.toDouble();
    }
    template <std::size_t N> std::array<double, N> numbers(const QJsonValue& v, const char* key) {
        std::array<double, N> out{};
        const QJsonArray a = v.toArray();
        if (!v.isUndefined() && (!v.isArray() || a.size() != static_cast<qsizetype>(N))) {
            fail(key);
            return out;
        }
        for (std::size_t i = 0; i < N && i < static_cast<std::size_t>(a.size()); ++i) {
            const QJsonValue x = a[static_cast<qsizetype>(i)];
            out[i] = x.isNull() ? std::numeric_limits<double>::quiet_NaN() : x.toDouble();
        }
        return out;
    }
    std::vector<std::string> texts(const QJsonObject& o, const char* key) {
        std::vector<std::string> out;
        for (const QJsonValue& v : o.value(QLatin1String(key)).toArray()) {
            out.push_back(v.toString().toStdString());
        }
        return out;
    }
    Party party(const QJsonObject& o, const char* key) {
        const QJsonObject p = o.value(QLatin1String(key)).toObject();
        return {text(p, "name"), text(p, "address"), text(p, "contact"),
                text(p, "accreditation")};
    }

private:
    void fail(const char* key) {
        if (bad.empty()) {
            bad = key;
        }
    }
};

} // namespace

Result<CertificateContent> content_from_json(const QJsonObject& o) {
    Reader r;
    CertificateContent c;
    if (o.value("format").toString() != QLatin1String("triaxcal-certificate/1")) {
        return make_error("certificate content: format is not triaxcal-certificate/1");
    }
    c.title = r.text(o, "title");
    c.number = r.text(o, "number");
    c.laboratory = r.party(o, "laboratory");
    c.place = r.text(o, "place");
    c.customer = r.party(o, "customer");
    c.method = r.text(o, "method");
    c.correction_model = r.text(o, "correction_model");
    for (const QJsonValue& v : o.value("planes").toArray()) {
        const QJsonObject p = v.toObject();
        PlaneUsed plane{r.text(p, "code"), r.number(p, "tilt_deg"), r.text(p, "characterised_on"),
                        {}};
        for (const QJsonValue& rot : p.value("rotations_deg").toArray()) {
            plane.rotations_deg.push_back(rot.toDouble());
        }
        c.planes.push_back(std::move(plane));
    }
    const QJsonObject item = o.value("item").toObject();
    c.item = {r.text(item, "description"), r.text(item, "manufacturer"), r.text(item, "model"),
              r.text(item, "serial"), r.number(item, "nominal_lsb_per_g"),
              r.number(item, "range_g"), r.number(item, "odr_hz"), r.text(item, "condition")};
    c.received_on = r.text(o, "received_on");
    c.calibrated_from = r.text(o, "calibrated_from");
    c.calibrated_to = r.text(o, "calibrated_to");
    c.scope_statement = r.text(o, "scope_statement");
    c.unit = r.text(o, "unit");
    for (const QJsonValue& v : o.value("results").toArray()) {
        const QJsonObject j = v.toObject();
        FrequencyResult f;
        f.frequency_hz = r.number(j, "frequency_hz");
        f.S = r.numbers<3>(j.value("S"), "S");
        f.U = r.numbers<3>(j.value("U"), "U");
        f.k = r.numbers<3>(j.value("k"), "k");
        const QJsonArray t = j.value("transverse_percent").toArray();
        const QJsonArray tu = j.value("transverse_U_percent").toArray();
        for (std::size_t k = 0; k < 3; ++k) {
            f.transverse_percent[k] =
                r.numbers<2>(t.at(static_cast<qsizetype>(k)), "transverse_percent");
            f.transverse_U_percent[k] =
                r.numbers<2>(tu.at(static_cast<qsizetype>(k)), "transverse_U_percent");
        }
        f.max_transverse_percent = r.numbers<3>(j.value("max_transverse_percent"),
                                                "max_transverse_percent");
        if (j.contains("deviation_from_nominal_percent")) {
            f.deviation_from_nominal_percent = r.numbers<3>(
                j.value("deviation_from_nominal_percent"), "deviation_from_nominal_percent");
        }
        f.gum_validated = j.value("gum_validated").toBool(true);
        f.gum_not_validated = r.texts(j, "gum_not_validated");
        c.results.push_back(std::move(f));
    }
    c.deviations = r.texts(o, "deviations");
    c.uncertainty_statement = r.text(o, "uncertainty_statement");
    c.coverage_probability = r.number(o, "coverage_probability");
    const QJsonObject cond = o.value("conditions").toObject();
    c.conditions = {r.text(cond, "temperature"), r.text(cond, "humidity"),
                    r.text(cond, "pressure")};
    const QJsonObject t = o.value("traceability").toObject();
    c.traceability = {r.text(t, "reference"),     r.text(t, "certificate_number"),
                      r.text(t, "calibrated_by"), r.text(t, "calibrated_on"),
                      r.text(t, "due_on"),        r.text(t, "statement")};
    c.adjustment = r.text(o, "adjustment");
    c.conformity = r.text(o, "conformity");
    c.session_uuid = r.text(o, "session_uuid");
    c.result_revision = o.value("result_revision").toInt();
    c.software = r.text(o, "software");
    c.remarks = r.text(o, "remarks");
    c.supersedes_number = r.text(o, "supersedes_number");
    c.supersedes_reason = r.text(o, "supersedes_reason");
    for (const QJsonValue& v : o.value("signatures").toArray()) {
        const QJsonObject j = v.toObject();
        c.signatures.push_back({r.text(j, "meaning"), r.text(j, "signer_name"),
                                r.text(j, "signer_role"), r.text(j, "signed_at")});
    }
    c.authorised_by = r.text(o, "authorised_by");
    c.authorised_by_role = r.text(o, "authorised_by_role");
    c.issued_on = r.text(o, "issued_on");
    c.issued_by = r.text(o, "issued_by");
    if (!r.bad.empty()) {
        return make_error("certificate content: the field '" + r.bad + "' is not as written");
    }
    return c;
}

std::string body_sha256(const CertificateContent& content) { return hash_of(body_json(content)); }
std::string content_sha256(const CertificateContent& content) {
    return hash_of(content_json(content));
}

std::vector<MissingItem> check_completeness(const CertificateContent& c, Completeness level) {
    std::vector<MissingItem> missing;
    const auto need = [&missing](bool present, const char* key, const char* clause,
                                 const char* letter, std::string what) {
        if (!present) {
            missing.push_back({key, std::string(clause) + letter, std::move(what)});
        }
    };
    const char* g = clause_general;
    need(!blank(c.title), "title", g, "a", "the title");
    need(!blank(c.laboratory.name), "laboratory", g, "b", "the laboratory's name");
    need(!blank(c.laboratory.address), "laboratory_address", g, "b", "the laboratory's address");
    need(!blank(c.place), "place", g, "c", "the place where the calibration was performed");
    need(!blank(c.number), "number", g, "d", "the certificate's unique number");
    need(!blank(c.customer.name), "customer", g, "e", "the customer's name");
    need(!blank(c.customer.address) || !blank(c.customer.contact), "customer_contact", g, "e",
         "the customer's address or contact");
    need(!blank(c.method), "method", g, "f", "the method used");
    need(!blank(c.correction_model), "correction_model", g, "f",
         "the plane correction and the model used");
    need(!c.planes.empty(), "planes", g, "f", "the inclined planes used and their characterisations");
    for (const PlaneUsed& p : c.planes) {
        need(is_date(p.characterised_on), "plane_characterisation", g, "f",
             "the date of plane " + p.code + "'s characterisation");
    }
    need(!blank(c.item.model) && !blank(c.item.serial), "item", g, "g",
         "the item's unambiguous identification (model and serial number)");
    need(!blank(c.item.condition), "item_condition", g, "g", "the condition of the item on receipt");
    need(is_date(c.received_on), "received_on", g, "h", "the date of receipt of the item");
    need(is_date(c.calibrated_from) && is_date(c.calibrated_to) &&
             c.calibrated_from <= c.calibrated_to,
         "calibrated_on", g, "i", "the date(s) of calibration");
    need(!blank(c.scope_statement), "scope_statement", g, "l",
         "the statement that the results relate only to the item calibrated");
    need(!blank(c.unit), "unit", g, "m", "the unit of the results");
    need(!c.results.empty(), "results", g, "m", "the results");
    for (const FrequencyResult& r : c.results) {
        bool finite = std::isfinite(r.frequency_hz) && r.frequency_hz > 0.0;
        for (std::size_t k = 0; k < 3; ++k) {
            finite = finite && std::isfinite(r.S[k]) && std::isfinite(r.U[k]) &&
                     std::isfinite(r.k[k]) && r.U[k] >= 0.0 && r.k[k] > 0.0 &&
                     std::isfinite(r.max_transverse_percent[k]);
            for (std::size_t j = 0; j < 2; ++j) {
                finite = finite && std::isfinite(r.transverse_percent[k][j]) &&
                         std::isfinite(r.transverse_U_percent[k][j]);
            }
        }
        char hz[32];
        std::snprintf(hz, sizeof hz, "%g Hz", r.frequency_hz);
        need(finite, "results", g, "m",
             std::string("finite results with their uncertainties at ") + hz);
        need(r.gum_validated || !r.gum_not_validated.empty(), "gum_validation", clause_calibration,
             "a", std::string("the elements whose GUM result Monte Carlo did not validate at ") + hz);
    }
    const char* cal = clause_calibration;
    need(!blank(c.uncertainty_statement), "uncertainty_statement", cal, "a",
         "the statement of the measurement uncertainty");
    need(c.coverage_probability > 0.0 && c.coverage_probability < 1.0, "coverage_probability",
         cal, "a", "the coverage probability");
    need(!blank(c.conditions.temperature), "conditions", cal, "b",
         "the environmental conditions (at least the temperature)");
    need(!blank(c.traceability.reference_description) &&
             !blank(c.traceability.certificate_number) && !blank(c.traceability.calibrated_by),
         "traceability", cal, "c",
         "the metrological traceability: the reference sensor and its certificate");
    need(!blank(c.adjustment), "adjustment", cal, "d",
         "the results before and after adjustment, or that no adjustment was made");
    need(!blank(c.conformity), "conformity", cal, "e",
         "the statement of conformity, or that none is made");
    if (!blank(c.supersedes_number)) {
        need(!blank(c.supersedes_reason), "supersedes_reason", g, "d",
             "the reason for the reissue");
    }
    if (level == Completeness::issued) {
        need(is_date(c.issued_on), "issued_on", g, "j", "the date of issue");
        need(!blank(c.authorised_by), "authorised_by", g, "o",
             "the person authorising the certificate");
        need(!blank(c.issued_by), "issued_by", g, "o", "who issued the certificate");
        for (const char* meaning : {"performed", "reviewed", "approved"}) {
            bool found = false;
            for (const SignatureManifestation& s : c.signatures) {
                found = found || (s.meaning == meaning && !blank(s.signer_name) &&
                                  !blank(s.signed_at));
            }
            need(found, meaning == std::string("approved") ? "approved_signature"
                        : meaning == std::string("reviewed") ? "reviewed_signature"
                                                             : "performed_signature",
                 g, "o", std::string("the electronic signature '") + meaning + "'");
        }
    }
    return missing;
}

std::string describe_missing(const std::vector<MissingItem>& missing) {
    std::string out;
    for (const MissingItem& m : missing) {
        if (!out.empty()) {
            out += ", ";
        }
        out += m.what + " (" + m.clause + ")";
    }
    return out;
}

} // namespace triaxcal::report
