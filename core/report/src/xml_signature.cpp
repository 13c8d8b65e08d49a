// The DCC's enveloped XML signature with xmlsec 1.2 (OpenSSL crypto): the template goes into the
// triaxcal:signature placeholder of dcc:comment that write_dcc leaves empty. With the enveloped
// transform the signature is taken out before digesting, so what is signed is exactly the
// unsigned DCC write_dcc produced.
#include <triaxcal/report/dcc.hpp>
#include <triaxcal/report/xml_signature.hpp>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>
#include <limits>
#include <memory>
#include <mutex>
#include <openssl/bio.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <string>
#include <vector>
#include <xmlsec/crypto.h>
#include <xmlsec/errors.h>
#include <xmlsec/keysmngr.h>
#include <xmlsec/openssl/evp.h>
#include <xmlsec/openssl/x509.h>
#include <xmlsec/templates.h>
#include <xmlsec/xmldsig.h>
#include <xmlsec/xmlsec.h>
#include <xmlsec/xmltree.h>

namespace triaxcal::report {
namespace {

const xmlChar* xc(const char* s) {
    return reinterpret_cast<const xmlChar*>(s);
}

template <auto Free> struct Deleter {
    template <class T> void operator()(T* p) const { Free(p); }
};
using DocPtr = std::unique_ptr<xmlDoc, Deleter<xmlFreeDoc>>;
using XPathCtxPtr = std::unique_ptr<xmlXPathContext, Deleter<xmlXPathFreeContext>>;
using XPathObjPtr = std::unique_ptr<xmlXPathObject, Deleter<xmlXPathFreeObject>>;
using DSigCtxPtr = std::unique_ptr<xmlSecDSigCtx, Deleter<xmlSecDSigCtxDestroy>>;
using KeyPtr = std::unique_ptr<xmlSecKey, Deleter<xmlSecKeyDestroy>>;
using KeysMngrPtr = std::unique_ptr<xmlSecKeysMngr, Deleter<xmlSecKeysMngrDestroy>>;
using BioPtr = std::unique_ptr<BIO, Deleter<BIO_free_all>>;

// xmlsec reports through one process-wide callback; each call of ours collects what its own
// thread reports, the rest is dropped.
thread_local std::vector<std::string>* xmlsec_messages = nullptr;

// xmlsec reports each failure once per stack frame; the innermost ones with a message of their
// own say what went wrong, the frames above them only repeat it.
void collect_xmlsec_error(const char* /*file*/, int /*line*/, const char* func,
                          const char* /*object*/, const char* subject, int /*reason*/,
                          const char* msg) {
    std::string text = msg ? msg : "";
    while (!text.empty() && (text.back() == ' ' || text.back() == '\n')) {
        text.pop_back();
    }
    if (xmlsec_messages == nullptr || xmlsec_messages->size() >= 2 || text.empty() ||
        text == "details=NULL") {
        return;
    }
    std::string m = func ? func : "xmlsec";
    if (subject && *subject) {
        m += std::string(" (") + subject + ")";
    }
    xmlsec_messages->push_back(m + ": " + text);
}

class CollectXmlsec {
public:
    CollectXmlsec() : previous_(xmlsec_messages) { xmlsec_messages = &messages_; }
    ~CollectXmlsec() { xmlsec_messages = previous_; }
    CollectXmlsec(const CollectXmlsec&) = delete;
    CollectXmlsec& operator=(const CollectXmlsec&) = delete;
    std::string detail() const {
        std::string out;
        for (const std::string& m : messages_) {
            out += (out.empty() ? " (" : "; ") + m;
        }
        return out.empty() ? out : out + ")";
    }

private:
    std::vector<std::string> messages_;
    std::vector<std::string>* previous_;
};

// xmlsec and its OpenSSL back end are initialised once for the process and never shut down:
// other threads may be signing, and shutting down is only useful right before exit.
const std::string& xmlsec_ready() {
    static std::once_flag once;
    static std::string error;
    std::call_once(once, [] {
        xmlInitParser();
        if (xmlSecInit() < 0) {
            error = "xmlsec could not be initialised";
        } else if (xmlSecCheckVersion() != 1) {
            error = "the xmlsec library loaded is not the version TriaxCal was built with";
        } else if (xmlSecCryptoAppInit(nullptr) < 0 || xmlSecCryptoInit() < 0) {
            error = "xmlsec's OpenSSL back end could not be initialised";
        }
        xmlSecErrorsSetCallback(collect_xmlsec_error);
    });
    return error;
}

Result<DocPtr> parse(std::string_view xml, const char* what) {
    if (xml.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        return make_error(std::string(what) + " is too large to read");
    }
    xmlResetLastError();
    DocPtr doc(xmlReadMemory(xml.data(), static_cast<int>(xml.size()), "dcc.xml", nullptr,
                             XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING |
                                 XML_PARSE_BIG_LINES));
    if (!doc || xmlDocGetRootElement(doc.get()) == nullptr) {
        const xmlError* e = xmlGetLastError();
        std::string detail = e && e->message ? e->message : "no message from libxml2";
        while (!detail.empty() && detail.back() == '\n') {
            detail.pop_back();
        }
        return make_error(std::string(what) + " is not well-formed XML: line " +
                          std::to_string(e ? e->line : 0) + ": " + detail);
    }
    // A DTD could give attributes default values or define entities that one reader applies and
    // another does not, outside what the signature covers; a DCC never has one.
    if (doc->intSubset != nullptr || doc->extSubset != nullptr) {
        return make_error(std::string(what) + " has a DOCTYPE, which a DCC never has: refused");
    }
    return doc;
}

std::vector<xmlNode*> find(xmlDoc& doc, const char* expr) {
    XPathCtxPtr ctx(xmlXPathNewContext(&doc));
    xmlXPathRegisterNs(ctx.get(), xc("dcc"), xc(dcc_namespace.data()));
    xmlXPathRegisterNs(ctx.get(), xc("triaxcal"), xc(triaxcal_namespace.data()));
    xmlXPathRegisterNs(ctx.get(), xc("ds"), xmlSecDSigNs);
    XPathObjPtr r(xmlXPathEvalExpression(xc(expr), ctx.get()));
    std::vector<xmlNode*> out;
    if (r && r->nodesetval) {
        out.assign(r->nodesetval->nodeTab, r->nodesetval->nodeTab + r->nodesetval->nodeNr);
    }
    return out;
}

std::string serialize(xmlDoc& doc) {
    xmlChar* buf = nullptr;
    int size = 0;
    xmlDocDumpMemoryEnc(&doc, &buf, &size, "UTF-8");
    std::string out(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(size));
    xmlFree(buf);
    return out;
}

// Refuses instead of prompting on the terminal for an encrypted key's passphrase.
int no_passphrase(char* /*buf*/, int /*size*/, int /*rwflag*/, void* /*u*/) {
    return -1;
}

const xmlSecByte* bytes(const std::string& s) {
    return reinterpret_cast<const xmlSecByte*>(s.data());
}

Result<std::string> certificate_pem(X509& cert) {
    BioPtr bio(BIO_new(BIO_s_mem()));
    if (!bio || PEM_write_bio_X509(bio.get(), &cert) != 1) {
        return make_error("the signing certificate could not be written as PEM");
    }
    char* data = nullptr;
    const long size = BIO_get_mem_data(bio.get(), &data);
    return std::string(data, static_cast<std::size_t>(size));
}

} // namespace

Result<std::string> sign_dcc(std::string_view xml, const LabKey& key) {
    if (const std::string& e = xmlsec_ready(); !e.empty()) {
        return make_error("cannot sign the DCC: " + e);
    }
    if (auto checked = check_lab_key(key); !checked) {
        return make_error("cannot sign the DCC with this laboratory key: " +
                          checked.error().message);
    }
    auto doc = parse(xml, "the DCC to sign");
    if (!doc) {
        return doc.error();
    }
    const auto places =
        find(**doc, "/dcc:digitalCalibrationCertificate/dcc:comment/triaxcal:signature");
    if (places.size() != 1) {
        return make_error(
            "the DCC has no signature placeholder (triaxcal:signature in dcc:comment): "
            "sign a DCC written by write_dcc");
    }
    if (!find(**doc, "//ds:Signature").empty()) {
        return make_error("the DCC is already signed: sign the unsigned DCC");
    }
    CollectXmlsec messages;
    KeyPtr sign_key(xmlSecCryptoAppKeyLoadMemory(
        bytes(key.private_key_pem), static_cast<xmlSecSize>(key.private_key_pem.size()),
        xmlSecKeyDataFormatPem, nullptr, reinterpret_cast<void*>(&no_passphrase), nullptr));
    if (!sign_key) {
        return make_error("xmlsec cannot read the laboratory's private key" + messages.detail());
    }
    if (xmlSecCryptoAppKeyCertLoadMemory(sign_key.get(), bytes(key.certificate_pem),
                                         static_cast<xmlSecSize>(key.certificate_pem.size()),
                                         xmlSecKeyDataFormatPem) < 0) {
        return make_error("xmlsec cannot read the laboratory's certificate" + messages.detail());
    }
    xmlSecTransformId method = nullptr;
    if (xmlSecKeyDataCheckId(xmlSecKeyGetValue(sign_key.get()), xmlSecKeyDataEcdsaId)) {
        method = xmlSecTransformEcdsaSha256Id;
    } else if (xmlSecKeyDataCheckId(xmlSecKeyGetValue(sign_key.get()), xmlSecKeyDataRsaId)) {
        method = xmlSecTransformRsaSha256Id;
    } else {
        return make_error("the laboratory's key is neither an EC nor an RSA key: the DCC is signed "
                          "with ECDSA-SHA256 or RSA-SHA256 only");
    }

    xmlNode* signature = xmlSecTmplSignatureCreateNsPref(doc->get(), xmlSecTransformExclC14NId,
                                                         method, nullptr, xc("ds"));
    if (signature == nullptr) {
        return make_error("xmlsec cannot create the signature template" + messages.detail());
    }
    xmlAddChild(places.front(), signature);
    xmlNode* ref = xmlSecTmplSignatureAddReference(signature, xmlSecTransformSha256Id, nullptr,
                                                   xc(""), nullptr);
    xmlNode* x509 =
        xmlSecTmplKeyInfoAddX509Data(xmlSecTmplSignatureEnsureKeyInfo(signature, nullptr));
    if (ref == nullptr ||
        xmlSecTmplReferenceAddTransform(ref, xmlSecTransformEnvelopedId) == nullptr ||
        xmlSecTmplReferenceAddTransform(ref, xmlSecTransformExclC14NId) == nullptr ||
        x509 == nullptr || xmlSecTmplX509DataAddCertificate(x509) == nullptr) {
        return make_error("xmlsec cannot fill the signature template" + messages.detail());
    }
    DSigCtxPtr ctx(xmlSecDSigCtxCreate(nullptr));
    if (!ctx) {
        return make_error("xmlsec cannot create a signature context" + messages.detail());
    }
    ctx->signKey = sign_key.release(); // the context owns it from here
    if (xmlSecDSigCtxSign(ctx.get(), signature) < 0) {
        return make_error("xmlsec could not sign the DCC" + messages.detail());
    }
    return serialize(**doc);
}

Result<XmlSignatureCheck> verify_dcc_signature(std::string_view xml) {
    if (const std::string& e = xmlsec_ready(); !e.empty()) {
        return make_error("cannot verify the DCC's signature: " + e);
    }
    auto doc = parse(xml, "the signed DCC");
    if (!doc) {
        return doc.error();
    }
    const auto signatures = find(**doc, "//ds:Signature");
    if (signatures.empty()) {
        return make_error("the DCC is not signed: it has no ds:Signature");
    }
    if (signatures.size() > 1) {
        return make_error("the DCC has " + std::to_string(signatures.size()) +
                          " ds:Signature elements where exactly one belongs: the file was altered");
    }
    CollectXmlsec messages;
    KeysMngrPtr keys(xmlSecKeysMngrCreate());
    if (!keys || xmlSecCryptoAppDefaultKeysMngrInit(keys.get()) < 0) {
        return make_error("xmlsec cannot create a keys manager" + messages.detail());
    }
    DSigCtxPtr ctx(xmlSecDSigCtxCreate(keys.get()));
    if (!ctx) {
        return make_error("xmlsec cannot create a signature context" + messages.detail());
    }
    // The key comes from the certificate in KeyInfo without a chain check: a laboratory's
    // certificate is typically self-signed, so no trust anchor would vouch for it, and trusting
    // the embedded certificate would prove nothing more. Whether it is the laboratory's is the
    // caller's decision: it compares certificate_pem with the one it knows.
    ctx->keyInfoReadCtx.flags |= XMLSEC_KEYINFO_FLAGS_X509DATA_DONT_VERIFY_CERTS;
    // Only what sign_dcc writes is accepted: the whole document (URI ""), enveloped, exclusive
    // c14n, SHA-256, ECDSA or RSA with SHA-256. Nothing else (XSLT, external URIs) is run.
    ctx->enabledReferenceUris = xmlSecTransformUriTypeEmpty;
    for (xmlSecTransformId t :
         {xmlSecTransformEnvelopedId, xmlSecTransformExclC14NId, xmlSecTransformSha256Id}) {
        xmlSecDSigCtxEnableReferenceTransform(ctx.get(), t);
    }
    for (xmlSecTransformId t :
         {xmlSecTransformExclC14NId, xmlSecTransformEcdsaSha256Id, xmlSecTransformRsaSha256Id}) {
        xmlSecDSigCtxEnableSignatureTransform(ctx.get(), t);
    }
    if (xmlSecDSigCtxVerify(ctx.get(), signatures.front()) < 0) {
        return make_error(
            "the DCC's signature cannot be checked: it is malformed, uses an algorithm "
            "other than TriaxCal's or its certificate is unreadable" +
            messages.detail());
    }
    if (ctx->status != xmlSecDSigStatusSucceeded) {
        return make_error("the signature does not match the DCC: the document was changed after "
                          "signing or the signature is damaged");
    }
    const xmlSecSize references = xmlSecPtrListGetSize(&ctx->signedInfoReferences);
    auto* ref = references == 1 ? static_cast<xmlSecDSigReferenceCtx*>(
                                      xmlSecPtrListGetItem(&ctx->signedInfoReferences, 0))
                                : nullptr;
    if (ref == nullptr || ref->uri == nullptr || ref->uri[0] != '\0') {
        return make_error(
            "the DCC's signature does not cover the whole document (one reference with "
            "URI \"\" expected)");
    }
    X509* cert = ctx->signKey ? xmlSecOpenSSLKeyDataX509GetKeyCert(
                                    xmlSecKeyGetData(ctx->signKey, xmlSecOpenSSLKeyDataX509Id))
                              : nullptr;
    if (cert == nullptr) {
        return make_error("the DCC's signature carries no X.509 certificate in ds:KeyInfo");
    }
    // The certificate returned must be the one whose key verified: KeyInfo could carry a second
    // key (a KeyValue) beside someone else's certificate.
    EVP_PKEY* verifying = xmlSecOpenSSLEvpKeyDataGetEvp(xmlSecKeyGetValue(ctx->signKey));
    if (verifying == nullptr || EVP_PKEY_eq(verifying, X509_get0_pubkey(cert)) != 1) {
        return make_error("the DCC's signature was not made with the key of the certificate in "
                          "ds:KeyInfo: the file was altered");
    }
    auto pem = certificate_pem(*cert);
    if (!pem) {
        return pem.error();
    }
    auto summary = summarize_certificate(*pem);
    if (!summary) {
        return summary.error();
    }
    return XmlSignatureCheck{summary->subject, *pem};
}

} // namespace triaxcal::report
