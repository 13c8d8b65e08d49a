// The CMS signature of the PDF certificate (pdf_cms.hpp) with OpenSSL 3. Every OpenSSL object
// is owned by a unique_ptr with its free function, so an early error return leaks nothing; an
// error empties OpenSSL's error queue, so a later failure does not report this one.
#include "pdf_cms.hpp"

#include <QByteArrayView>

#include <algorithm>
#include <array>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::report::detail {

namespace {

template <auto Free> struct Deleter {
    template <class T> void operator()(T* p) const { Free(p); }
};
using BioPtr = std::unique_ptr<BIO, Deleter<BIO_free_all>>;
using PkeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY_free>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509_free>>;
using MdCtxPtr = std::unique_ptr<EVP_MD_CTX, Deleter<EVP_MD_CTX_free>>;

Error openssl_error(const std::string& what) {
    const unsigned long code = ERR_get_error();
    ERR_clear_error();
    std::array<char, 256> text{};
    ERR_error_string_n(code, text.data(), text.size());
    return make_error(what + " (" + (code == 0 ? "no further detail from OpenSSL" : text.data()) +
                      ")");
}

int no_passphrase(char*, int, int, void*) {
    return -1;
}

// The signed attribute SigningCertificateV2 (RFC 5035) with the SHA-256 of the signer's
// certificate: it binds the certificate to the signature (PAdES requires it), so the embedded
// certificate cannot be altered unnoticed. Hash algorithm SHA-256 is the default, hence omitted.
QByteArray signing_certificate_v2(X509& cert) {
    std::array<unsigned char, EVP_MAX_MD_SIZE> hash{};
    unsigned int size = 0;
    if (X509_digest(&cert, EVP_sha256(), hash.data(), &size) != 1 || size != 32) {
        return {};
    }
    // SEQUENCE { SEQUENCE OF { ESSCertIDv2 SEQUENCE { certHash OCTET STRING } } }
    return QByteArray("\x30\x26\x30\x24\x30\x22\x04\x20", 8) +
           QByteArray(reinterpret_cast<const char*>(hash.data()), 32);
}

Error damaged_signature(const std::string& why) {
    ERR_clear_error();
    return make_error("the PDF's signature value is damaged (" + why + ")");
}

// The digest of the signed bytes, by the signer's digest algorithm.
Result<QByteArray> digest(const X509_ALGOR* algorithm, const QByteArray& data) {
    const ASN1_OBJECT* oid = nullptr;
    X509_ALGOR_get0(&oid, nullptr, nullptr, algorithm);
    const EVP_MD* md = EVP_get_digestbyobj(oid);
    MdCtxPtr ctx(EVP_MD_CTX_new());
    std::array<unsigned char, EVP_MAX_MD_SIZE> value{};
    unsigned int size = 0;
    if (md == nullptr || !ctx || EVP_DigestInit_ex(ctx.get(), md, nullptr) != 1 ||
        EVP_DigestUpdate(ctx.get(), data.constData(), static_cast<std::size_t>(data.size())) != 1 ||
        EVP_DigestFinal_ex(ctx.get(), value.data(), &size) != 1) {
        return openssl_error("the PDF's signature uses a digest algorithm that is not supported");
    }
    return QByteArray(reinterpret_cast<const char*>(value.data()), static_cast<qsizetype>(size));
}

// ---- The CMS fields that no signature covers

struct Tlv {
    int tag = 0;
    int cls = 0;
    const unsigned char* content = nullptr;
    long length = 0;
};

// One DER element at `p` (which moves past it), or nullopt if there is none within `end`.
std::optional<Tlv> next_tlv(const unsigned char*& p, const unsigned char* end) {
    Tlv t;
    const unsigned char* q = p;
    const int r = ASN1_get_object(&q, &t.length, &t.tag, &t.cls, end - p);
    if ((r & 0x81) != 0 || t.length > end - q) { // an error, or indefinite length (not DER)
        return std::nullopt;
    }
    t.content = q;
    p = q + t.length;
    return t;
}

struct CmsLayout {
    long signed_data_version = -1;
    std::vector<QByteArrayView> digest_oids; ///< SignedData.digestAlgorithms, OID contents
    long signer_version = -1;
};

// The versions and SignedData.digestAlgorithms, which OpenSSL neither exposes nor compares with
// the signer's fields (RFC 5652 §5.1, §5.3).
std::optional<CmsLayout> cms_layout(const QByteArray& der) {
    const auto* p = reinterpret_cast<const unsigned char*>(der.constData());
    const unsigned char* end = p + der.size();
    auto enter = [&](const std::optional<Tlv>& t) {
        if (t) {
            p = t->content;
            end = t->content + t->length;
        }
        return t.has_value();
    };
    auto small_int = [](const Tlv& t) {
        return t.length == 1 ? long{t.content[0]} : -1L;
    };
    CmsLayout layout;
    // ContentInfo { contentType, [0] { SignedData { version, digestAlgorithms, encap, ...
    if (!enter(next_tlv(p, end)) || !next_tlv(p, end) || !enter(next_tlv(p, end)) ||
        !enter(next_tlv(p, end))) {
        return std::nullopt;
    }
    const auto version = next_tlv(p, end);
    const auto digests = next_tlv(p, end);
    if (!version || !digests || !next_tlv(p, end)) {
        return std::nullopt;
    }
    layout.signed_data_version = small_int(*version);
    const unsigned char* digests_end = digests->content + digests->length;
    for (const unsigned char* d = digests->content; d < digests_end;) {
        const auto algorithm = next_tlv(d, digests_end);
        const unsigned char* a = algorithm ? algorithm->content : nullptr;
        const auto oid = a ? next_tlv(a, algorithm->content + algorithm->length) : std::nullopt;
        if (!oid) {
            return std::nullopt;
        }
        layout.digest_oids.emplace_back(oid->content, oid->length);
    }
    // ... [0] certificates, [1] crls (optional), signerInfos { SignerInfo { version, ...
    auto t = next_tlv(p, end);
    while (t && t->cls == V_ASN1_CONTEXT_SPECIFIC) {
        t = next_tlv(p, end);
    }
    if (!enter(t) || !enter(next_tlv(p, end))) {
        return std::nullopt;
    }
    const auto signer_version = next_tlv(p, end);
    if (!signer_version) {
        return std::nullopt;
    }
    layout.signer_version = small_int(*signer_version);
    return layout;
}

// The fields outside the signed attributes, held to what RFC 5652 prescribes for one signer
// over id-data, so that no byte of /Contents can change unnoticed.
Result<bool> check_unsigned_fields(CMS_ContentInfo& cms, CMS_SignerInfo& si, X509& cert,
                                   const X509_ALGOR& digest_algorithm,
                                   const X509_ALGOR& signature_algorithm) {
    const int size = i2d_CMS_ContentInfo(&cms, nullptr);
    QByteArray der(std::max(size, 0), '\0');
    auto* p = reinterpret_cast<unsigned char*>(der.data());
    const auto layout =
        size > 0 && i2d_CMS_ContentInfo(&cms, &p) == size ? cms_layout(der) : std::nullopt;
    ASN1_OCTET_STRING* key_id = nullptr;
    X509_NAME* issuer = nullptr;
    ASN1_INTEGER* serial = nullptr;
    CMS_SignerInfo_get0_signer_id(&si, &key_id, &issuer, &serial);
    const long version = key_id != nullptr ? 3 : 1; // subjectKeyIdentifier or issuerAndSerial
    // OpenSSL matches the signer's issuer name to the certificate case-insensitively; here every
    // byte must match.
    const unsigned char* name_der[2] = {nullptr, nullptr};
    std::size_t name_size[2] = {0, 0};
    const bool same_signer =
        key_id != nullptr
            ? X509_get0_subject_key_id(&cert) != nullptr &&
                  ASN1_OCTET_STRING_cmp(key_id, X509_get0_subject_key_id(&cert)) == 0
            : issuer != nullptr && serial != nullptr &&
                  X509_NAME_get0_der(issuer, &name_der[0], &name_size[0]) == 1 &&
                  X509_NAME_get0_der(X509_get_issuer_name(&cert), &name_der[1], &name_size[1]) ==
                      1 &&
                  QByteArrayView(name_der[0], static_cast<qsizetype>(name_size[0])) ==
                      QByteArrayView(name_der[1], static_cast<qsizetype>(name_size[1])) &&
                  ASN1_INTEGER_cmp(serial, X509_get0_serialNumber(&cert)) == 0;
    if (!same_signer) {
        return damaged_signature("the signer's identifier is not exactly its certificate's");
    }
    const ASN1_OBJECT* digest_oid = nullptr;
    const ASN1_OBJECT* signature_oid = nullptr;
    X509_ALGOR_get0(&digest_oid, nullptr, nullptr, &digest_algorithm);
    X509_ALGOR_get0(&signature_oid, nullptr, nullptr, &signature_algorithm);
    const QByteArrayView digest_der(OBJ_get0_data(digest_oid), OBJ_length(digest_oid));
    if (!layout || layout->signed_data_version != version || layout->signer_version != version ||
        layout->digest_oids.size() != 1 || layout->digest_oids.front() != digest_der ||
        OBJ_obj2nid(CMS_get0_eContentType(&cms)) != NID_pkcs7_data) {
        return damaged_signature("its CMS structure is not that of a PDF signature");
    }
    // The signature algorithm names the key's type and, combined, the signer's digest.
    const int key_type = EVP_PKEY_get_base_id(X509_get0_pubkey(&cert));
    int md = NID_undef;
    int pk = NID_undef;
    const int signature_nid = OBJ_obj2nid(signature_oid);
    const bool consistent =
        OBJ_find_sigid_algs(signature_nid, &md, &pk) == 1
            ? pk == key_type && (md == NID_undef || md == OBJ_obj2nid(digest_oid))
            : signature_nid == key_type;
    if (!consistent) {
        return damaged_signature("its signature algorithm does not fit the signer's key");
    }
    return true;
}

} // namespace

// ---- Signing (RFC 5652) --------------------------------------------------------------------

Result<QByteArray> cms_sign(const QByteArray& data, const LabKey& key) {
    BioPtr key_bio(
        BIO_new_mem_buf(key.private_key_pem.data(), static_cast<int>(key.private_key_pem.size())));
    BioPtr cert_bio(
        BIO_new_mem_buf(key.certificate_pem.data(), static_cast<int>(key.certificate_pem.size())));
    PkeyPtr pkey(key_bio ? PEM_read_bio_PrivateKey(key_bio.get(), nullptr, no_passphrase, nullptr)
                         : nullptr);
    X509Ptr cert(cert_bio ? PEM_read_bio_X509(cert_bio.get(), nullptr, no_passphrase, nullptr)
                          : nullptr);
    BioPtr in(BIO_new_mem_buf(data.constData(), static_cast<int>(data.size())));
    // The signer's certificate goes in (no CMS_NOCERTS) so that a reader can verify offline.
    constexpr unsigned flags = CMS_DETACHED | CMS_BINARY | CMS_PARTIAL | CMS_NOSMIMECAP;
    CmsPtr cms(CMS_sign(nullptr, nullptr, nullptr, nullptr, flags));
    CMS_SignerInfo* si = pkey && cert && cms ? CMS_add1_signer(cms.get(), cert.get(), pkey.get(),
                                                               EVP_sha256(), flags)
                                             : nullptr;
    auto ess = cert ? signing_certificate_v2(*cert) : QByteArray();
    if (!in || si == nullptr || ess.isEmpty() ||
        CMS_signed_add1_attr_by_NID(si, NID_id_smime_aa_signingCertificateV2, V_ASN1_SEQUENCE,
                                    ess.constData(), static_cast<int>(ess.size())) != 1 ||
        CMS_final(cms.get(), in.get(), nullptr, flags) != 1) {
        return openssl_error("could not create the PDF's CMS signature with the laboratory key");
    }
    const int size = i2d_CMS_ContentInfo(cms.get(), nullptr);
    if (size <= 0) {
        return openssl_error("could not encode the PDF's CMS signature");
    }
    QByteArray der(size, '\0');
    auto* p = reinterpret_cast<unsigned char*>(der.data());
    i2d_CMS_ContentInfo(cms.get(), &p);
    return der;
}

// ---- Verifying -------------------------------------------------------------------------------

// Every byte of /Contents counts: the DER must re-encode to itself and the padding must be
// zeros, so that no byte there can change unnoticed.
Result<CmsPtr> decode_contents(const QByteArray& hex_digits) {
    QByteArray hex = hex_digits;
    hex.replace('\n', "").replace('\r', "").replace(' ', "");
    for (const char c : hex) {
        if (!QByteArrayView("0123456789abcdefABCDEF").contains(c)) {
            return damaged_signature("/Contents holds a character that is not hex");
        }
    }
    // Hex digits of mixed case decode alike; a single one changed in case is still a change.
    if (hex != hex.toUpper() && hex != hex.toLower()) {
        return damaged_signature("/Contents mixes upper- and lower-case hex digits");
    }
    const QByteArray der = QByteArray::fromHex(hex);
    const auto* p = reinterpret_cast<const unsigned char*>(der.constData());
    CmsPtr cms(d2i_CMS_ContentInfo(nullptr, &p, static_cast<long>(der.size())));
    if (!cms) {
        return damaged_signature("/Contents is not a CMS signature");
    }
    const qsizetype used = p - reinterpret_cast<const unsigned char*>(der.constData());
    const int size = i2d_CMS_ContentInfo(cms.get(), nullptr);
    std::vector<unsigned char> again(static_cast<std::size_t>(std::max(size, 0)));
    unsigned char* q = again.data();
    if (size != used || i2d_CMS_ContentInfo(cms.get(), &q) != size ||
        QByteArrayView(again.data(), size) != QByteArrayView(der.constData(), used) ||
        der.mid(used).count('\0') != der.size() - used) {
        return damaged_signature("/Contents is not an exact CMS encoding followed by zeros");
    }
    return cms;
}

// Tells a damaged signature (the signature over the signed attributes fails) from changed
// signed bytes (their digest is not the one that was signed); returns the signer's certificate.
Result<X509*> check_signer(CMS_ContentInfo& cms, const QByteArray& signed_bytes) {
    STACK_OF(CMS_SignerInfo)* signers = CMS_get0_SignerInfos(&cms);
    if (signers == nullptr || sk_CMS_SignerInfo_num(signers) != 1) {
        return damaged_signature("the CMS signature does not have exactly one signer");
    }
    CMS_SignerInfo* si = sk_CMS_SignerInfo_value(signers, 0);
    CMS_set1_signers_certs(&cms, nullptr, 0);
    X509* cert = nullptr;
    X509_ALGOR* digest_algorithm = nullptr;
    X509_ALGOR* signature_algorithm = nullptr;
    CMS_SignerInfo_get0_algs(si, nullptr, &cert, &digest_algorithm, &signature_algorithm);
    if (cert == nullptr || digest_algorithm == nullptr || signature_algorithm == nullptr) {
        return damaged_signature("the signer's certificate is not in the signature");
    }
    if (CMS_SignerInfo_verify(si) != 1) {
        return damaged_signature("the signature does not match the signer's certificate");
    }
    if (auto r = check_unsigned_fields(cms, *si, *cert, *digest_algorithm, *signature_algorithm);
        !r) {
        return r.error();
    }
    if (const auto* ess = static_cast<const ASN1_STRING*>(CMS_signed_get0_data_by_OBJ(
            si, OBJ_nid2obj(NID_id_smime_aa_signingCertificateV2), -3, V_ASN1_SEQUENCE));
        ess != nullptr && !QByteArrayView(ASN1_STRING_get0_data(ess), ASN1_STRING_length(ess))
                               .endsWith(signing_certificate_v2(*cert).mid(8))) {
        return damaged_signature("the embedded certificate is not the one that was signed");
    }
    const auto* signed_digest = static_cast<const ASN1_OCTET_STRING*>(CMS_signed_get0_data_by_OBJ(
        si, OBJ_nid2obj(NID_pkcs9_messageDigest), -3, V_ASN1_OCTET_STRING));
    if (signed_digest == nullptr) {
        return damaged_signature("the signature has no message digest");
    }
    auto actual = digest(digest_algorithm, signed_bytes);
    if (!actual) {
        return actual.error();
    }
    const QByteArrayView expected(ASN1_STRING_get0_data(signed_digest),
                                  ASN1_STRING_length(signed_digest));
    if (expected != QByteArrayView(*actual)) {
        return make_error("the signed bytes of the PDF were changed after signing; the file is "
                          "not the certificate that was signed");
    }
    return cert;
}

Result<std::string> verify_cms(CMS_ContentInfo& cms, X509& cert, const QByteArray& signed_bytes) {
    BioPtr content(
        BIO_new_mem_buf(signed_bytes.constData(), static_cast<int>(signed_bytes.size())));
    if (!content || CMS_verify(&cms, nullptr, nullptr, content.get(), nullptr,
                               CMS_NO_SIGNER_CERT_VERIFY | CMS_BINARY) != 1) {
        return openssl_error("the PDF's signature does not verify");
    }
    BioPtr pem(BIO_new(BIO_s_mem()));
    char* pem_data = nullptr;
    if (!pem || PEM_write_bio_X509(pem.get(), &cert) != 1) {
        return openssl_error("could not write the signer's certificate as PEM");
    }
    const long pem_size = BIO_get_mem_data(pem.get(), &pem_data);
    return std::string(pem_data, static_cast<std::size_t>(pem_size));
}

} // namespace triaxcal::report::detail
