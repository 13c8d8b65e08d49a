// The DCC writer (libxml2 tree API). Where each content item goes is listed in dcc_layout below;
// the validation against the embedded XSDs and the identity a DCC states are in dcc_schema.cpp.
#include "dcc_xml.hpp"

#include <triaxcal/report/dcc.hpp>

#include <QFile>
#include <QLocale>
#include <QString>

#include <array>
#include <cmath>
#include <cstdio>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>
#include <libxml/xmlschemas.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace triaxcal::report {
namespace {

using namespace detail;

// dcc_layout: where the content goes (DCC 3.1.2 elements under dcc:digitalCalibrationCertificate)
//   administrativeData/dccSoftware              software ("TriaxCal 0.1.0": name and release)
//   administrativeData/coreData                 country (from the laboratory's address), language
//       "en", uniqueIdentifier = number, identifications (session, result revision), receiptDate,
//       begin/endPerformanceDate, performanceLocation "laboratory", previousReport (supersedes)
//   administrativeData/items/item               item: name, description (condition, range, ODR,
//       nominal sensitivity), manufacturer, model, identifications (serial number)
//   administrativeData/calibrationLaboratory    accreditation as calibrationLaboratoryCode, contact
//   administrativeData/respPersons              one per signature (approved: mainSigner), the
//       authorising person when no approval names them, the issuer
//   administrativeData/customer                 customer
//   administrativeData/statements               scope, place, conformity, adjustment,
//       traceability, uncertainty, each deviation, supersedes, issue, remarks (refType triaxcal_*)
//   measurementResults/measurementResult        usedMethods (method, correction model),
//       usedSoftware, measuringEquipments (reference, planes), influenceConditions, results (one
//       per axis: frequency, S_kk with expanded U, transverse ratios and their U, maximum
//       transverse ratio, deviation from nominal), measurementMetaData (GUM validation per f)
//   comment                                     triaxcal:certificate (number, contentSha256) and
//       triaxcal:signature, the placeholder sign_dcc puts ds:Signature in
constexpr const char* xsi_namespace = "http://www.w3.org/2001/XMLSchema-instance";
// When the laboratory's address names no country we can recognise: ISO 3166's user-assigned
// "ZZ" (unknown) rather than a plausible but possibly wrong country.
constexpr const char* unknown_country = "ZZ";



// XML 1.0 Char over UTF-8: libxml2 writes whatever it is given, so a control character or broken
// UTF-8 in the content would make a DCC that no parser reads.
bool is_xml_text(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const auto b = static_cast<unsigned char>(s[i]);
        const std::size_t n = b < 0x80         ? 1
                              : (b >> 5) == 6  ? 2
                              : (b >> 4) == 14 ? 3
                              : (b >> 3) == 30 ? 4
                                               : 0;
        if (n == 0 || i + n > s.size()) {
            return false;
        }
        char32_t cp = n == 1 ? b : b & (0x7F >> n);
        for (std::size_t j = 1; j < n; ++j) {
            const auto c = static_cast<unsigned char>(s[i + j]);
            if ((c >> 6) != 2) {
                return false;
            }
            cp = (cp << 6) | (c & 0x3F);
        }
        const bool overlong =
            (n == 2 && cp < 0x80) || (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
        const bool allowed = cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
                             (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
        if (overlong || !allowed) {
            return false;
        }
        i += n;
    }
    return true;
}

// Values to 15 significant digits: every decimal the engine's numbers came from survives, the
// binary noise of arithmetic (1671.8600000000001) does not.
std::string format_number(double v) {
    std::array<char, 32> buf{};
    std::snprintf(buf.data(), buf.size(), "%.15g", v);
    return buf.data();
}

// Numbers inside sentences, as a reader wants them.
std::string short_number(double v) {
    std::array<char, 32> buf{};
    std::snprintf(buf.data(), buf.size(), "%.6g", v);
    return buf.data();
}

// "LSB" (a least significant bit of the output code) is a count: a quantity of dimension one,
// whose coherent unit 1 is not written in a product (SI brochure §5.4.7). D-SI writes products of
// units by juxtaposition, so LSB/(m/s^2) = 1·s²/m is \metre\tothe{-1}\second\tothe{2}; the name
// of each quantity says LSB.
std::optional<std::string> dsi_unit(std::string_view unit) {
    constexpr std::string_view per_acceleration = "\\metre\\tothe{-1}\\second\\tothe{2}";
    for (std::string_view a : {"/(m/s^2)", "/(m/s²)", "/(m s^-2)"}) {
        if (unit.size() > a.size() && unit.substr(unit.size() - a.size()) == a) {
            const std::string_view num = unit.substr(0, unit.size() - a.size());
            if (num == "LSB") {
                return std::string(per_acceleration);
            }
            for (auto [name, dsi] :
                 {std::pair{"V", "\\volt"}, {"mV", "\\milli\\volt"}, {"pC", "\\pico\\coulomb"}}) {
                if (num == name) {
                    return std::string(dsi) + std::string(per_acceleration);
                }
            }
        }
    }
    return std::nullopt;
}

// The country of a postal address written "…, City, Country": its last part as an English
// country name or a two-letter code.
std::optional<std::string> country_code(std::string_view address) {
    const QString a = QString::fromUtf8(address.data(), static_cast<qsizetype>(address.size()));
    const QString last = a.section(QLatin1Char(','), -1).trimmed();
    if (last.size() == 2 && last.toUpper() == last && last.at(0).isLetter() &&
        last.at(1).isLetter()) {
        return last.toStdString();
    }
    for (int t = 1; t <= int(QLocale::LastTerritory); ++t) {
        const auto territory = static_cast<QLocale::Territory>(t);
        if (QLocale::territoryToString(territory).compare(last, Qt::CaseInsensitive) == 0) {
            return QLocale::territoryToCode(territory).toStdString();
        }
    }
    return std::nullopt;
}

struct Statement {
    Statement(const char* ref, std::string text) : ref_type(ref), declaration(std::move(text)) {}
    const char* ref_type;
    std::string declaration;
    std::optional<bool> traceable;
    std::string norm;
    std::string reference;
    std::optional<bool> valid;
    std::string date;
    std::optional<double> frequency_hz; ///< stated as dcc:data (GUM validation per frequency)
    std::string location;
};

class Writer {
public:
    explicit Writer(const CertificateContent& c) : c_(c) {}
    Result<std::string> run();

private:
    const CertificateContent& c_;
    DocPtr doc_;
    xmlNs* dcc_ = nullptr;
    xmlNs* si_ = nullptr;
    xmlNs* tx_ = nullptr;
    std::string si_unit_;
    std::string error_; // the first thing wrong; the rest is not worth reporting on top of it

    void fail(std::string message) {
        if (error_.empty()) {
            error_ = std::move(message);
        }
    }
    // `value` checked as the text of `name` under `parent` ("@name" for an attribute).
    std::string text(xmlNode* parent, const std::string& name, std::string_view value) {
        if (is_xml_text(value)) {
            return std::string(value);
        }
        std::unique_ptr<xmlChar, decltype(xmlFree)> path(xmlGetNodePath(parent), xmlFree);
        fail("the text for " + to_std(path.get()) + "/" + name +
             " has broken UTF-8 or a control character: correct it");
        return {};
    }
    xmlNode* add(xmlNode* parent, const char* name, xmlNs* ns = nullptr) {
        return xmlNewChild(parent, ns ? ns : dcc_, xc(name), nullptr);
    }
    xmlNode* add(xmlNode* parent, const char* name, std::string_view value, xmlNs* ns = nullptr) {
        xmlNs* n = ns ? ns : dcc_;
        const std::string qualified = to_std(n->prefix) + ":" + name;
        return xmlNewTextChild(parent, n, xc(name), xc(text(parent, qualified, value).c_str()));
    }
    void attr(xmlNode* node, const char* name, std::string_view value) {
        xmlNewProp(node, xc(name), xc(text(node, std::string("@") + name, value).c_str()));
    }
    // dcc:textType and dcc:richContentType: text in English.
    xmlNode* add_text(xmlNode* parent, const char* name, const std::vector<std::string>& lines) {
        xmlNode* n = add(parent, name);
        for (const std::string& line : lines) {
            attr(add(n, "content", line), "lang", "en");
        }
        return n;
    }
    std::string number(double v, const std::string& what) {
        if (!std::isfinite(v)) {
            fail(what + " is not a finite number: the result is incomplete");
        }
        return format_number(v);
    }
    xmlNode* si_list(xmlNode* parent, const std::vector<double>& v, const std::string& unit,
                     const std::string& what);
    void identification(xmlNode* list, const char* issuer, std::string_view value,
                        std::string_view name);
    void contact(xmlNode* parent, const char* name, const Party& p);
    void statement(xmlNode* parent, const char* name, const Statement& s);

    void core_data(xmlNode* admin);
    void items(xmlNode* admin);
    void resp_persons(xmlNode* admin);
    void statements(xmlNode* admin);
    void measurement_result(xmlNode* results);
    void equipment(xmlNode* result);
    void conditions(xmlNode* result);
    void axis_result(xmlNode* results, std::size_t axis);
};

xmlNode* Writer::si_list(xmlNode* parent, const std::vector<double>& v, const std::string& unit,
                         const std::string& what) {
    std::string values;
    for (std::size_t i = 0; i < v.size(); ++i) {
        values += (i ? " " : "") + number(v[i], what);
    }
    xmlNode* list = add(parent, "realListXMLList", si_);
    add(list, "valueXMLList", values, si_);
    add(list, "unitXMLList", unit, si_);
    return list;
}

void Writer::identification(xmlNode* list, const char* issuer, std::string_view value,
                            std::string_view name) {
    xmlNode* id = add(list, "identification");
    add(id, "issuer", issuer);
    add(id, "value", value);
    add_text(id, "name", {std::string(name)});
}

void Writer::contact(xmlNode* parent, const char* name, const Party& p) {
    xmlNode* n = add(parent, name);
    add_text(n, "name", {p.name});
    // eMail is mandatory in dcc:contactType: a telephone number goes to phone, eMail stays empty.
    const bool email = p.contact.find('@') != std::string::npos;
    add(n, "eMail", email ? p.contact : "");
    if (!email && !p.contact.empty()) {
        add(n, "phone", p.contact);
    }
    xmlNode* location = add(n, "location");
    if (const auto country = country_code(p.address)) {
        add(location, "countryCode", *country);
    }
    add_text(location, "further", {p.address});
}

void Writer::statement(xmlNode* parent, const char* name, const Statement& s) {
    xmlNode* n = add(parent, name);
    attr(n, "refType", s.ref_type);
    if (s.traceable) {
        add(n, "traceable", *s.traceable ? "true" : "false");
    }
    if (!s.norm.empty()) {
        add(n, "norm", s.norm);
    }
    if (!s.reference.empty()) {
        add(n, "reference", s.reference);
    }
    add_text(n, "declaration", {s.declaration});
    if (s.valid) {
        add(n, "valid", *s.valid ? "true" : "false");
    }
    if (!s.date.empty()) {
        add(n, "date", s.date);
    }
    if (s.frequency_hz) {
        xmlNode* q = add(add(n, "data"), "quantity");
        attr(q, "refType", "triaxcal_frequency");
        add_text(q, "name", {"Frequency"});
        xmlNode* real = add(q, "real", si_);
        add(real, "value", number(*s.frequency_hz, "a frequency"), si_);
        add(real, "unit", "\\hertz", si_);
    }
    if (!s.location.empty()) {
        add_text(add(n, "location"), "further", {s.location});
    }
}

void Writer::core_data(xmlNode* admin) {
    xmlNode* core = add(admin, "coreData");
    add(core, "countryCodeISO3166_1",
        country_code(c_.laboratory.address).value_or(unknown_country));
    add(core, "usedLangCodeISO639_1", "en");
    add(core, "mandatoryLangCodeISO639_1", "en");
    add(core, "uniqueIdentifier", c_.number);
    if (!c_.session_uuid.empty()) {
        xmlNode* ids = add(core, "identifications");
        identification(ids, "calibrationLaboratory", c_.session_uuid, "Calibration session");
        identification(ids, "calibrationLaboratory", std::to_string(c_.result_revision),
                       "Revision of the results");
    }
    if (!c_.received_on.empty()) {
        add(core, "receiptDate", c_.received_on);
    }
    add(core, "beginPerformanceDate", c_.calibrated_from);
    add(core, "endPerformanceDate",
        c_.calibrated_to.empty() ? c_.calibrated_from : c_.calibrated_to);
    add(core, "performanceLocation", "laboratory");
    if (!c_.supersedes_number.empty()) {
        // dcc:hashType wants the superseded report's hash, which the content does not record:
        // the procedure says so and the value stays empty.
        xmlNode* prev = add(core, "previousReport");
        add_text(prev, "referral",
                 {"Superseded certificate " + c_.supersedes_number +
                  (c_.supersedes_reason.empty() ? "" : ": " + c_.supersedes_reason)});
        add(prev, "referralID", c_.supersedes_number);
        add(prev, "procedure", "none");
        add(prev, "value", "");
    }
}

void Writer::items(xmlNode* admin) {
    const Item& it = c_.item;
    xmlNode* item = add(add(admin, "items"), "item");
    add_text(item, "name", {it.description});
    std::vector<std::string> lines;
    if (!it.condition.empty()) {
        lines.push_back("Condition on receipt: " + it.condition);
    }
    if (it.range_g > 0) {
        lines.push_back("Full scale: ±" + short_number(it.range_g) + " g");
    }
    if (it.odr_hz > 0) {
        lines.push_back("Nominal output data rate: " + short_number(it.odr_hz) + " Hz");
    }
    if (it.nominal_lsb_per_g > 0) {
        lines.push_back("Declared nominal sensitivity: " + short_number(it.nominal_lsb_per_g) +
                        " LSB/g");
    }
    if (!lines.empty()) {
        add_text(item, "description", lines);
    }
    add_text(add(item, "manufacturer"), "name", {it.manufacturer});
    if (!it.model.empty()) {
        add(item, "model", it.model);
    }
    identification(add(item, "identifications"), "manufacturer", it.serial, "Serial number");
}

void Writer::resp_persons(xmlNode* admin) {
    xmlNode* list = add(admin, "respPersons");
    auto person = [&](const std::string& name, const std::string& description,
                      const std::string& role, bool main_signer) {
        xmlNode* p = add(list, "respPerson");
        add_text(add(p, "person"), "name", {name});
        add_text(p, "description", {description});
        if (!role.empty()) {
            add(p, "role", role);
        }
        add(p, "mainSigner", main_signer ? "true" : "false");
    };
    bool authoriser_signed = false;
    for (const SignatureManifestation& s : c_.signatures) {
        const bool approved = s.meaning == "approved";
        authoriser_signed |= approved && s.signer_name == c_.authorised_by;
        person(s.signer_name, "Signed as " + s.meaning + " at " + s.signed_at, s.signer_role,
               approved);
    }
    if (!c_.authorised_by.empty() && !authoriser_signed) {
        person(c_.authorised_by, "Authorised the certificate", c_.authorised_by_role, true);
    }
    if (!c_.issued_by.empty()) {
        person(c_.issued_by,
               "Issued the certificate" + (c_.issued_on.empty() ? "" : " on " + c_.issued_on),
               "issuer", false);
    }
    if (list->children == nullptr) {
        fail("the DCC names no responsible person: the content has no signatures, no authorising "
             "person and no issuer; sign or authorise the certificate first");
    }
}

void Writer::statements(xmlNode* admin) {
    xmlNode* list = add(admin, "statements");
    auto add_statement = [&](const Statement& st) {
        statement(list, "statement", st);
    };
    add_statement({"triaxcal_scope", c_.scope_statement});
    if (!c_.place.empty()) {
        Statement place("triaxcal_place", "Place of calibration: " + c_.place);
        place.location = c_.place;
        add_statement(place);
    }
    add_statement({"triaxcal_conformity", c_.conformity});
    add_statement({"triaxcal_adjustment", c_.adjustment});
    const Traceability& t = c_.traceability;
    Statement chain("triaxcal_traceability",
                    t.statement + " Reference: " + t.reference_description + ", certificate " +
                        t.certificate_number + " by " + t.calibrated_by + ", calibrated on " +
                        t.calibrated_on +
                        (t.due_on.empty() ? "" : ", next calibration due " + t.due_on) + ".");
    chain.traceable = true;
    chain.reference = t.certificate_number;
    chain.date = t.calibrated_on;
    add_statement(chain);
    add_statement({"triaxcal_uncertainty", c_.uncertainty_statement});
    for (const std::string& d : c_.deviations) {
        add_statement({"triaxcal_deviation", d});
    }
    if (c_.deviations.empty()) {
        add_statement(
            {"triaxcal_deviation", "Deviations from the method, additions and exclusions: none."});
    }
    if (!c_.supersedes_number.empty()) {
        Statement sup(
            "triaxcal_supersedes",
            "This certificate replaces certificate " + c_.supersedes_number +
                (c_.supersedes_reason.empty() ? "." : ". Reason: " + c_.supersedes_reason));
        sup.reference = c_.supersedes_number;
        add_statement(sup);
    }
    // DCC 3.1.2 has no issue date in coreData: the authorisation and issue are a statement.
    std::string issue;
    if (!c_.authorised_by.empty()) {
        issue = "Authorised by " + c_.authorised_by +
                (c_.authorised_by_role.empty() ? "" : " (" + c_.authorised_by_role + ")");
    }
    if (!c_.issued_on.empty()) {
        issue += (issue.empty() ? "Issued on " : "; issued on ") + c_.issued_on +
                 (c_.issued_by.empty() ? "" : " by " + c_.issued_by);
    }
    if (!issue.empty()) {
        Statement issued("triaxcal_issue", issue + ".");
        issued.date = c_.issued_on;
        add_statement(issued);
    }
    if (!c_.remarks.empty()) {
        add_statement({"triaxcal_remarks", c_.remarks});
    }
}

void Writer::equipment(xmlNode* result) {
    xmlNode* list = add(result, "measuringEquipments");
    const Traceability& t = c_.traceability;
    xmlNode* ref = add(list, "measuringEquipment");
    attr(ref, "refType", "triaxcal_reference");
    add_text(ref, "name", {t.reference_description});
    add_text(ref, "description",
             {"Reference accelerometer, calibrated by " + t.calibrated_by + " on " +
              t.calibrated_on + (t.due_on.empty() ? "" : ", next calibration due " + t.due_on)});
    identification(add(ref, "identifications"), "other", t.certificate_number,
                   "Calibration certificate of the reference (" + t.calibrated_by + ")");
    for (const PlaneUsed& p : c_.planes) {
        xmlNode* plane = add(list, "measuringEquipment");
        attr(plane, "refType", "triaxcal_inclinedPlane");
        add_text(plane, "name", {"Inclined plane " + p.code});
        add_text(plane, "description",
                 {"Tilt " + short_number(p.tilt_deg) + "°; spurious motion characterised on " +
                  p.characterised_on});
        identification(add(plane, "identifications"), "calibrationLaboratory", p.code,
                       "Plane code");
        xmlNode* quantities = add(plane, "measuringEquipmentQuantities");
        xmlNode* tilt = add(quantities, "measuringEquipmentQuantity");
        attr(tilt, "refType", "triaxcal_tilt");
        add_text(tilt, "name", {"Tilt"});
        xmlNode* real = add(tilt, "real", si_);
        add(real, "value", number(p.tilt_deg, "the tilt of plane " + p.code), si_);
        add(real, "unit", "\\degree", si_);
        if (!p.rotations_deg.empty()) {
            xmlNode* rot = add(quantities, "measuringEquipmentQuantity");
            attr(rot, "refType", "triaxcal_rotations");
            add_text(rot, "name", {"Rotations ω of the item mounted on the plane"});
            si_list(rot, p.rotations_deg, "\\degree", "a rotation on plane " + p.code);
        }
    }
}

void Writer::conditions(xmlNode* result) {
    xmlNode* list = add(result, "influenceConditions");
    for (auto [ref, name, value] :
         {std::tuple{"triaxcal_temperature", "Ambient temperature", &c_.conditions.temperature},
          {"triaxcal_humidity", "Relative humidity", &c_.conditions.humidity},
          {"triaxcal_pressure", "Ambient pressure", &c_.conditions.pressure}}) {
        if (value->empty()) {
            continue;
        }
        xmlNode* cond = add(list, "influenceCondition");
        attr(cond, "refType", ref);
        add_text(cond, "name", {name});
        add_text(add(cond, "data"), "text", {*value});
    }
    if (list->children == nullptr) {
        fail("the environmental conditions are missing: state at least the temperature");
    }
}

void Writer::axis_result(xmlNode* results, std::size_t axis) {
    static constexpr std::array<char, 3> names{'x', 'y', 'z'};
    const std::string k(1, names[axis]);
    const std::string main = "S_" + k + k;
    const auto& rs = c_.results;
    auto column = [&](auto&& get) {
        std::vector<double> v;
        for (const FrequencyResult& r : rs) {
            v.push_back(get(r));
        }
        return v;
    };
    xmlNode* result = add(results, "result");
    attr(result, "refType", "triaxcal_axis_" + k);
    add_text(result, "name", {"Sensitivity of the " + k + " axis"});
    xmlNode* list = add(add(result, "data"), "list");
    auto quantity = [&](const char* ref_type, const std::string& name) {
        xmlNode* q = add(list, "quantity");
        attr(q, "refType", ref_type);
        add_text(q, "name", {name});
        return q;
    };
    si_list(quantity("triaxcal_frequency", "Frequency"),
            column([](auto& r) { return r.frequency_hz; }), "\\hertz", "a frequency");

    xmlNode* s =
        si_list(quantity("triaxcal_mainSensitivity", "Main sensitivity " + main + " in " + c_.unit),
                column([&](auto& r) { return r.S[axis]; }), si_unit_, main);
    std::string u, kk, p;
    for (const FrequencyResult& r : rs) {
        const std::string at = " at " + short_number(r.frequency_hz) + " Hz";
        if (!(r.U[axis] >= 0)) {
            fail("the expanded uncertainty of " + main + at + " is negative or not a number");
        }
        if (!(r.k[axis] >= 1)) {
            fail("the coverage factor of " + main + at + " is " + format_number(r.k[axis]) +
                 ": a coverage factor is at least 1");
        }
        u += (u.empty() ? "" : " ") + number(r.U[axis], "U(" + main + ")" + at);
        kk += (kk.empty() ? "" : " ") + format_number(r.k[axis]);
        p += (p.empty() ? "" : " ") + format_number(c_.coverage_probability);
    }
    if (!(c_.coverage_probability > 0 && c_.coverage_probability <= 1)) {
        fail("the coverage probability " + format_number(c_.coverage_probability) +
             " is not in (0, 1]");
    }
    xmlNode* unc = add(s, "expandedUncXMLList", si_);
    add(unc, "uncertaintyXMLList", u, si_);
    add(unc, "coverageFactorXMLList", kk, si_);
    add(unc, "coverageProbabilityXMLList", p, si_);

    // Transverse ratios: the content gives their expanded uncertainties but no coverage factor of
    // their own, so U is a quantity beside the ratio rather than an si:expandedUncXMLList.
    static constexpr std::array<std::array<std::size_t, 2>, 3> others{{{1, 2}, {0, 2}, {0, 1}}};
    for (std::size_t j = 0; j < 2; ++j) {
        const std::string ratio = "S_" + k + names[others[axis][j]] + "/" + main;
        si_list(quantity("triaxcal_transverseRatio", "Transverse sensitivity ratio " + ratio),
                column([&](auto& r) { return r.transverse_percent[axis][j]; }), "\\percent", ratio);
        si_list(quantity("triaxcal_transverseRatioU",
                         "Expanded uncertainty of " + ratio + " (coverage probability as stated)"),
                column([&](auto& r) { return r.transverse_U_percent[axis][j]; }), "\\percent",
                "U(" + ratio + ")");
    }
    si_list(quantity("triaxcal_maxTransverseRatio",
                     "Maximum transverse sensitivity ratio of the " + k + " axis"),
            column([&](auto& r) { return r.max_transverse_percent[axis]; }), "\\percent",
            "the maximum transverse ratio");
    std::size_t with_nominal = 0;
    for (const FrequencyResult& r : rs) {
        with_nominal += r.deviation_from_nominal_percent.has_value();
    }
    if (with_nominal == rs.size()) {
        si_list(quantity("triaxcal_deviationFromNominal",
                         "Deviation of " + main + " from the nominal sensitivity"),
                column([&](auto& r) { return (*r.deviation_from_nominal_percent)[axis]; }),
                "\\percent", "a deviation from nominal");
    } else if (with_nominal != 0) {
        fail(
            "the deviation from the nominal sensitivity is given at some frequencies only: give it "
            "at every frequency or at none");
    }
}

void Writer::measurement_result(xmlNode* results) {
    xmlNode* mr = add(results, "measurementResult");
    add_text(mr, "name", {"Sensitivity matrix of the 3-axis accelerometer"});
    add_text(mr, "description",
             {"Main sensitivities with their expanded uncertainties and transverse sensitivity "
              "ratios per frequency. Unit of the sensitivities: " +
              c_.unit + "; LSB, the least significant bit of the item's output code, is a count."});
    xmlNode* methods = add(mr, "usedMethods");
    for (auto [ref, name, description] :
         {std::tuple{"triaxcal_method", "Calibration method", &c_.method},
          {"triaxcal_correctionModel", "Correction model", &c_.correction_model}}) {
        xmlNode* m = add(methods, "usedMethod");
        attr(m, "refType", ref);
        add_text(m, "name", {name});
        add_text(m, "description", {*description});
    }
    const auto space = c_.software.find(' ');
    xmlNode* sw = add(add(mr, "usedSoftware"), "software");
    add_text(sw, "name", {c_.software.substr(0, space)});
    add(sw, "release", space == std::string::npos ? "unknown" : c_.software.substr(space + 1));
    add(sw, "type", "application");
    equipment(mr);
    conditions(mr);
    xmlNode* list = add(mr, "results");
    for (std::size_t axis = 0; axis < 3; ++axis) {
        axis_result(list, axis);
    }
    xmlNode* meta = add(mr, "measurementMetaData");
    for (const FrequencyResult& r : c_.results) {
        std::string failed;
        for (const std::string& e : r.gum_not_validated) {
            failed += (failed.empty() ? "" : ", ") + e;
        }
        const std::string f = short_number(r.frequency_hz) + " Hz";
        Statement gum("triaxcal_gumValidation",
                      r.gum_validated
                          ? "At " + f + " the GUM uncertainty agrees with the Monte Carlo result."
                          : "At " + f + " the GUM uncertainty was not validated by Monte Carlo" +
                                (failed.empty() ? "." : " for " + failed + "."));
        gum.norm = "JCGM 101:2008 §8";
        gum.valid = r.gum_validated;
        gum.frequency_hz = r.frequency_hz;
        statement(meta, "metaData", gum);
    }
}

Result<std::string> Writer::run() {
    if (c_.number.empty()) {
        return make_error("the certificate has no number: the DCC's uniqueIdentifier needs one");
    }
    if (c_.results.empty()) {
        return make_error("the certificate " + c_.number +
                          " has no results: a DCC needs at least one frequency");
    }
    const auto unit = dsi_unit(c_.unit);
    if (!unit) {
        return make_error("the unit \"" + c_.unit +
                          "\" has no D-SI form here: use LSB/(m/s^2), "
                          "V/(m/s^2), mV/(m/s^2) or pC/(m/s^2)");
    }
    si_unit_ = *unit;
    doc_.reset(xmlNewDoc(xc("1.0")));
    xmlNode* root =
        xmlNewDocNode(doc_.get(), nullptr, xc("digitalCalibrationCertificate"), nullptr);
    xmlDocSetRootElement(doc_.get(), root);
    dcc_ = xmlNewNs(root, xc(dcc_namespace.data()), xc("dcc"));
    si_ = xmlNewNs(root, xc(si_namespace.data()), xc("si"));
    tx_ = xmlNewNs(root, xc(triaxcal_namespace.data()), xc("triaxcal"));
    xmlNs* xsi = xmlNewNs(root, xc(xsi_namespace), xc("xsi"));
    xmlSetNs(root, dcc_);
    xmlNewNsProp(root, xsi, xc("schemaLocation"),
                 xc("https://ptb.de/dcc https://ptb.de/dcc/v3.1.2/dcc.xsd"));
    xmlNewProp(root, xc("schemaVersion"), xc("3.1.2"));

    xmlNode* admin = add(root, "administrativeData");
    const auto space = c_.software.find(' ');
    xmlNode* sw = add(add(admin, "dccSoftware"), "software");
    add_text(sw, "name", {c_.software.substr(0, space)});
    add(sw, "release", space == std::string::npos ? "unknown" : c_.software.substr(space + 1));
    add(sw, "type", "application");
    core_data(admin);
    items(admin);
    xmlNode* lab = add(admin, "calibrationLaboratory");
    if (!c_.laboratory.accreditation.empty()) {
        add(lab, "calibrationLaboratoryCode", c_.laboratory.accreditation);
    }
    contact(lab, "contact", c_.laboratory);
    resp_persons(admin);
    contact(admin, "customer", c_.customer);
    statements(admin);
    measurement_result(add(root, "measurementResults"));

    xmlNode* comment = add(root, "comment");
    xmlNode* id = add(comment, "certificate", tx_);
    attr(id, "number", c_.number);
    attr(id, "contentSha256", content_sha256(c_));
    add(comment, "signature", tx_);
    if (!error_.empty()) {
        return make_error("cannot write the DCC of certificate " + c_.number + ": " + error_);
    }
    xmlChar* buf = nullptr;
    int size = 0;
    xmlDocDumpFormatMemoryEnc(doc_.get(), &buf, &size, "UTF-8", 1);
    std::string xml(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(size));
    xmlFree(buf);
    // What is written is checked against the schemas: an invalid DCC (a date not YYYY-MM-DD, …)
    // is never handed out.
    if (auto valid = validate_dcc(xml); !valid) {
        return make_error("the DCC of certificate " + c_.number +
                          " would not be valid; correct the "
                          "content: " +
                          valid.error().message);
    }
    return xml;
}

} // namespace

Result<std::string> write_dcc(const CertificateContent& content) {
    xmlInitParser();
    return Writer(content).run();
}

} // namespace triaxcal::report
