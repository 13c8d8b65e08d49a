// The DCC's validation against the embedded XSDs (DCC 3.1.2, D-SI 2.1.0 and TriaxCal's
// extension, schemas/triaxcal_certificate_v1.xsd) and the identity a DCC states (dcc.hpp).
//
// DCC 3.1.2's dcc:comment holds xs:any with the default processContents="strict": a foreign
// element is valid only with a global declaration. The extension declares ours
// (triaxcal:certificate, and triaxcal:signature, which admits the XML-DSig element laxly) and
// imports the DCC schema by its official location, so validating against it validates the whole
// DCC.
#include "dcc_xml.hpp"

#include <triaxcal/report/dcc.hpp>

#include <QByteArray>
#include <QFile>
#include <QString>

#include <libxml/xmlschemas.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

#include <mutex>

// Qt resources in a static library are only registered when referenced (outside any namespace).
static void init_schema_resources() {
    Q_INIT_RESOURCE(schemas);
}

namespace triaxcal::report {

namespace {

using namespace detail;

// The schema loader: libxml2's entity loader is process-wide, so it is swapped only while this
// thread compiles (the mutex keeps a second compile out) and serves only the embedded schemas
// to that thread; other threads' loads go to the loader that was there before.
struct EmbeddedSchemas {
    QByteArray dcc, si, triaxcal;
};
std::mutex loader_mutex;
xmlExternalEntityLoader previous_loader = nullptr;
thread_local const EmbeddedSchemas* compiling = nullptr;

xmlParserInputPtr embedded_loader(const char* url, const char* id, xmlParserCtxtPtr ctxt) {
    if (compiling == nullptr) {
        return previous_loader ? previous_loader(url, id, ctxt) : nullptr;
    }
    const std::string_view u = url ? url : "";
    const QByteArray* data = u == dcc_xsd_url  ? &compiling->dcc
                             : u == si_xsd_url ? &compiling->si
                                               : nullptr;
    if (data == nullptr) {
        return nullptr; // no network or file access for anything else
    }
    xmlParserInputBufferPtr buf = xmlParserInputBufferCreateMem(
        data->constData(), static_cast<int>(data->size()), XML_CHAR_ENCODING_NONE);
    xmlParserInputPtr in = buf ? xmlNewIOInputStream(ctxt, buf, XML_CHAR_ENCODING_NONE) : nullptr;
    if (in == nullptr) {
        xmlFreeParserInputBuffer(buf);
        return nullptr;
    }
    in->filename = reinterpret_cast<const char*>(xmlStrdup(xc(url)));
    return in;
}

struct CompiledSchema {
    xmlSchemaPtr schema = nullptr;
    std::string error;
    CompiledSchema() {
        xmlInitParser();
        init_schema_resources();
        EmbeddedSchemas sources;
        for (auto [path, out] :
             {std::pair{":/triaxcal/schemas/dcc_v3.1.2.xsd", &sources.dcc},
              {":/triaxcal/schemas/SI_Format_v2.1.0.xsd", &sources.si},
              {":/triaxcal/schemas/triaxcal_certificate_v1.xsd", &sources.triaxcal}}) {
            QFile f(QString::fromLatin1(path));
            if (!f.open(QIODevice::ReadOnly)) {
                error =
                    std::string("the embedded schema ") + path + " is missing: the build is broken";
                return;
            }
            *out = f.readAll();
        }
        std::lock_guard lock(loader_mutex);
        previous_loader = xmlGetExternalEntityLoader();
        xmlSetExternalEntityLoader(embedded_loader);
        compiling = &sources;
        Messages m;
        xmlSchemaParserCtxtPtr ctxt =
            xmlSchemaNewMemParserCtxt(sources.triaxcal.constData(),
                                      static_cast<int>(sources.triaxcal.size()));
        xmlSchemaSetParserStructuredErrors(ctxt, &Messages::collect, &m);
        schema = xmlSchemaParse(ctxt);
        xmlSchemaFreeParserCtxt(ctxt);
        compiling = nullptr;
        xmlSetExternalEntityLoader(previous_loader);
        if (schema == nullptr) {
            error = "the embedded DCC 3.1.2 / D-SI 2.1.0 schemas do not compile: " + m.joined();
        }
    }
    ~CompiledSchema() { xmlSchemaFree(schema); }
    CompiledSchema(const CompiledSchema&) = delete;
    CompiledSchema& operator=(const CompiledSchema&) = delete;
};

// Compiled once: a compiled xmlSchema is read-only and shared by the validation contexts.
const CompiledSchema& compiled_schema() {
    static const CompiledSchema s;
    return s;
}

} // namespace

std::string_view dcc_extension_schema() {
    static const QByteArray text = [] {
        init_schema_resources();
        QFile f(QStringLiteral(":/triaxcal/schemas/triaxcal_certificate_v1.xsd"));
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }();
    return {text.constData(), static_cast<std::size_t>(text.size())};
}

Result<bool> validate_dcc(std::string_view xml) {
    const CompiledSchema& compiled = compiled_schema();
    if (compiled.schema == nullptr) {
        return make_error(compiled.error);
    }
    Messages m;
    auto doc = parse(xml, m);
    if (!doc) {
        return doc.error();
    }
    xmlSchemaValidCtxtPtr v = xmlSchemaNewValidCtxt(compiled.schema);
    xmlSchemaSetValidStructuredErrors(v, &Messages::collect, &m);
    const int rc = xmlSchemaValidateDoc(v, doc->get());
    xmlSchemaFreeValidCtxt(v);
    if (rc != 0) {
        return make_error("the DCC is not valid against DCC 3.1.2 / D-SI 2.1.0: " + m.joined());
    }
    return true;
}

Result<DccIdentity> read_dcc_identity(std::string_view xml) {
    Messages m;
    auto doc = parse(xml, m);
    if (!doc) {
        return doc.error();
    }
    std::unique_ptr<xmlXPathContext, decltype(&xmlXPathFreeContext)> ctx(
        xmlXPathNewContext(doc->get()), xmlXPathFreeContext);
    xmlXPathRegisterNs(ctx.get(), xc("dcc"), xc(dcc_namespace.data()));
    xmlXPathRegisterNs(ctx.get(), xc("triaxcal"), xc(triaxcal_namespace.data()));
    auto strings = [&](const char* expr) {
        std::vector<std::string> out;
        std::unique_ptr<xmlXPathObject, decltype(&xmlXPathFreeObject)> r(
            xmlXPathEvalExpression(xc(expr), ctx.get()), xmlXPathFreeObject);
        if (r && r->nodesetval) {
            for (int i = 0; i < r->nodesetval->nodeNr; ++i) {
                std::unique_ptr<xmlChar, decltype(xmlFree)> s(
                    xmlNodeGetContent(r->nodesetval->nodeTab[i]), xmlFree);
                out.push_back(to_std(s.get()));
            }
        }
        return out;
    };
    const auto ids = strings("/dcc:digitalCalibrationCertificate/dcc:comment/triaxcal:certificate");
    if (ids.size() != 1) {
        return make_error(
            "the DCC has " + std::to_string(ids.size()) +
            " triaxcal:certificate elements in "
            "dcc:comment instead of one: it was not written by TriaxCal or was altered");
    }
    const std::string at = "/dcc:digitalCalibrationCertificate/dcc:comment/triaxcal:certificate/@";
    const auto number = strings((at + "number").c_str());
    const auto sha = strings((at + "contentSha256").c_str());
    const auto unique =
        strings("/dcc:digitalCalibrationCertificate/dcc:administrativeData/dcc:coreData/"
                "dcc:uniqueIdentifier");
    if (number.size() != 1 || sha.size() != 1) {
        return make_error(
            "the DCC's triaxcal:certificate lacks its number or contentSha256 attribute");
    }
    if (unique.size() != 1 || unique.front() != number.front()) {
        return make_error("the DCC's uniqueIdentifier (" +
                          (unique.empty() ? "none" : unique.front()) +
                          ") differs from the number in triaxcal:certificate (" + number.front() +
                          "): the file was altered");
    }
    return DccIdentity{number.front(), sha.front()};
}

} // namespace triaxcal::report
