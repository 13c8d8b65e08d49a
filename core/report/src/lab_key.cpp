// The laboratory's signing identity with OpenSSL 3: an ECDSA P-256 key, a self-signed X.509 v3
// certificate for it, the check that a key and a certificate belong together, and a summary of
// a certificate for messages. Every OpenSSL object is owned by a unique_ptr with its free
// function, so an early error return leaks nothing.
#include <triaxcal/report/lab_key.hpp>

#include <array>
#include <ctime>
#include <memory>
#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <string>
#include <utility>

namespace triaxcal::report {

namespace {

template <auto Free> struct Deleter {
    template <class T> void operator()(T* p) const { Free(p); }
};
using PkeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY_free>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509_free>>;
using BioPtr = std::unique_ptr<BIO, Deleter<BIO_free_all>>;
using BignumPtr = std::unique_ptr<BIGNUM, Deleter<BN_free>>;
using ExtensionPtr = std::unique_ptr<X509_EXTENSION, Deleter<X509_EXTENSION_free>>;

// OpenSSL's reason for the last failure, for the end of a message; the queue is emptied so a
// later, unrelated failure does not report this one.
std::string openssl_reason() {
    const unsigned long code = ERR_get_error();
    ERR_clear_error();
    if (code == 0) {
        return "no further detail from OpenSSL";
    }
    std::array<char, 256> text{};
    ERR_error_string_n(code, text.data(), text.size());
    return text.data();
}

Error openssl_error(const std::string& what) {
    return make_error(what + " (" + openssl_reason() + ")");
}

// A passphrase callback that refuses: without it OpenSSL would prompt on the terminal for an
// encrypted key, which a GUI program must never do.
int no_passphrase(char* /*buf*/, int /*size*/, int /*rwflag*/, void* /*u*/) {
    return -1;
}

BioPtr memory_bio(const std::string& text) {
    return BioPtr(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
}

Result<std::string> bio_text(BIO& bio) {
    char* data = nullptr;
    const long size = BIO_get_mem_data(&bio, &data);
    if (size < 0 || (size > 0 && data == nullptr)) {
        return openssl_error("could not read OpenSSL's memory buffer");
    }
    return std::string(data, static_cast<std::size_t>(size));
}

Result<PkeyPtr> read_private_key(const std::string& pem) {
    BioPtr bio = memory_bio(pem);
    if (!bio) {
        return openssl_error("could not allocate memory for the private key");
    }
    PkeyPtr key(PEM_read_bio_PrivateKey(bio.get(), nullptr, no_passphrase, nullptr));
    if (!key) {
        return openssl_error("the laboratory's private key is not a readable, unencrypted PEM "
                             "private key (expected \"-----BEGIN PRIVATE KEY-----\"); install "
                             "the key file that belongs to the laboratory's certificate");
    }
    return key;
}

Result<X509Ptr> read_certificate(const std::string& pem) {
    BioPtr bio = memory_bio(pem);
    if (!bio) {
        return openssl_error("could not allocate memory for the certificate");
    }
    X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, no_passphrase, nullptr));
    if (!cert) {
        return openssl_error("the laboratory's certificate is not a readable PEM X.509 "
                             "certificate (expected \"-----BEGIN CERTIFICATE-----\"); install "
                             "the laboratory's certificate file");
    }
    return cert;
}

// One line, most specific first ("CN=…, O=…") as RFC 2253 orders it, with UTF-8 left as it
// is rather than escaped, since the line is shown to people.
Result<std::string> name_line(const X509_NAME* name) {
    BioPtr bio(BIO_new(BIO_s_mem()));
    if (!bio) {
        return openssl_error("could not allocate memory for a certificate name");
    }
    constexpr unsigned long flags = (ASN1_STRFLGS_RFC2253 & ~ASN1_STRFLGS_ESC_MSB) |
                                    XN_FLAG_SEP_CPLUS_SPC | XN_FLAG_DN_REV | XN_FLAG_FN_SN |
                                    XN_FLAG_DUMP_UNKNOWN_FIELDS;
    if (X509_NAME_print_ex(bio.get(), name, 0, flags) < 0) {
        return openssl_error("could not print a certificate name");
    }
    return bio_text(*bio);
}

std::string to_hex(const unsigned char* data, std::size_t size) {
    static constexpr char digits[] = "0123456789abcdef";
    std::string hex;
    hex.reserve(size * 2);
    for (std::size_t i = 0; i < size; ++i) {
        hex.push_back(digits[data[i] >> 4]);
        hex.push_back(digits[data[i] & 0x0f]);
    }
    return hex;
}

Result<bool> add_extension(X509& cert, X509V3_CTX& ctx, int nid, const char* value) {
    ExtensionPtr ext(X509V3_EXT_nconf_nid(nullptr, &ctx, nid, value));
    if (!ext || X509_add_ext(&cert, ext.get(), -1) != 1) {
        return openssl_error(std::string("could not add the certificate extension ") +
                             OBJ_nid2sn(nid) + " = " + value);
    }
    return true;
}

Result<bool> add_name_entry(X509_NAME& name, const char* field, const std::string& value) {
    if (X509_NAME_add_entry_by_txt(&name, field, MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>(value.data()),
                                   static_cast<int>(value.size()), -1, 0) != 1) {
        return openssl_error(std::string("could not put \"") + value +
                             "\" into the certificate's " + field +
                             " field; it must be at most 64 characters");
    }
    return true;
}

// RFC 5280 §4.1.2.2: a positive serial of at most 20 octets; 128 random bits make it unique
// without a register of issued serials.
Result<bool> set_random_serial(X509& cert) {
    BignumPtr serial(BN_new());
    if (!serial) {
        return openssl_error("could not allocate the certificate's serial number");
    }
    do {
        if (BN_rand(serial.get(), 128, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) != 1) {
            return openssl_error("could not draw a random serial number for the certificate");
        }
    } while (BN_is_zero(serial.get()));
    if (BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(&cert)) == nullptr) {
        return openssl_error("could not set the certificate's serial number");
    }
    return true;
}

Result<PkeyPtr> new_p256_key() {
    PkeyPtr key(EVP_PKEY_Q_keygen(nullptr, nullptr, "EC", "P-256"));
    if (!key) {
        return openssl_error("could not create an ECDSA P-256 key");
    }
    return key;
}

} // namespace

Result<LabKey> create_self_signed_lab_key(const LabKeyRequest& request) {
    if (request.common_name.empty() || request.organisation.empty()) {
        return make_error("the laboratory certificate needs a common name and an organisation; "
                          "enter the laboratory's name in the settings");
    }
    // 100 years: beyond that the date is surely a typing error.
    if (request.valid_days < 1 || request.valid_days > 36500) {
        return make_error("the laboratory certificate's validity of " +
                          std::to_string(request.valid_days) +
                          " days is out of range; choose between 1 and 36500 days");
    }
    auto key = new_p256_key();
    if (!key) {
        return key.error();
    }
    X509Ptr cert(X509_new());
    if (!cert) {
        return openssl_error("could not allocate the certificate");
    }
    if (X509_set_version(cert.get(), X509_VERSION_3) != 1) {
        return openssl_error("could not make the certificate X.509 version 3");
    }
    if (auto r = set_random_serial(*cert); !r) {
        return r.error();
    }
    if (X509_gmtime_adj(X509_getm_notBefore(cert.get()), 0) == nullptr ||
        X509_time_adj_ex(X509_getm_notAfter(cert.get()), request.valid_days, 0, nullptr) ==
            nullptr) {
        return openssl_error("could not set the certificate's validity period");
    }
    X509_NAME* name = X509_get_subject_name(cert.get());
    // Added least specific first: the one-line form (reversed, RFC 2253) then reads CN, O.
    if (auto r = add_name_entry(*name, "O", request.organisation); !r) {
        return r.error();
    }
    if (auto r = add_name_entry(*name, "CN", request.common_name); !r) {
        return r.error();
    }
    if (X509_set_issuer_name(cert.get(), name) != 1 ||
        X509_set_pubkey(cert.get(), key->get()) != 1) {
        return openssl_error("could not set the certificate's issuer or public key");
    }
    X509V3_CTX ctx;
    X509V3_set_ctx(&ctx, cert.get(), cert.get(), nullptr, nullptr, 0);
    for (const auto& [nid, value] :
         {std::pair{NID_basic_constraints, "critical,CA:FALSE"},
          std::pair{NID_key_usage, "critical,digitalSignature,nonRepudiation"},
          std::pair{NID_subject_key_identifier, "hash"}}) {
        if (auto r = add_extension(*cert, ctx, nid, value); !r) {
            return r.error();
        }
    }
    if (X509_sign(cert.get(), key->get(), EVP_sha256()) <= 0) {
        return openssl_error("could not sign the laboratory certificate");
    }

    BioPtr key_bio(BIO_new(BIO_s_mem()));
    BioPtr cert_bio(BIO_new(BIO_s_mem()));
    if (!key_bio || !cert_bio ||
        PEM_write_bio_PrivateKey(key_bio.get(), key->get(), nullptr, nullptr, 0, nullptr,
                                 nullptr) != 1 ||
        PEM_write_bio_X509(cert_bio.get(), cert.get()) != 1) {
        return openssl_error("could not write the laboratory key or certificate as PEM");
    }
    auto key_pem = bio_text(*key_bio);
    auto cert_pem = bio_text(*cert_bio);
    if (!key_pem) {
        return key_pem.error();
    }
    if (!cert_pem) {
        return cert_pem.error();
    }
    return LabKey{std::move(*key_pem), std::move(*cert_pem)};
}

Result<bool> check_lab_key(const LabKey& key) {
    auto pkey = read_private_key(key.private_key_pem);
    if (!pkey) {
        return pkey.error();
    }
    auto cert = read_certificate(key.certificate_pem);
    if (!cert) {
        return cert.error();
    }
    if (X509_check_private_key(cert->get(), pkey->get()) != 1) {
        ERR_clear_error();
        return make_error("the laboratory's private key does not belong to its certificate; "
                          "install the key and the certificate that were issued together");
    }
    return true;
}

Result<CertificateSummary> summarize_certificate(const std::string& certificate_pem) {
    auto cert = read_certificate(certificate_pem);
    if (!cert) {
        return cert.error();
    }
    auto subject = name_line(X509_get_subject_name(cert->get()));
    auto issuer = name_line(X509_get_issuer_name(cert->get()));
    if (!subject) {
        return subject.error();
    }
    if (!issuer) {
        return issuer.error();
    }
    std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
    unsigned int md_size = 0;
    if (X509_digest(cert->get(), EVP_sha256(), md.data(), &md_size) != 1) {
        return openssl_error("could not compute the certificate's SHA-256 fingerprint");
    }
    std::tm tm{};
    if (ASN1_TIME_to_tm(X509_get0_notAfter(cert->get()), &tm) != 1) {
        return openssl_error("the certificate's end of validity (notAfter) is not a valid time");
    }
    std::array<char, 32> not_after{};
    std::strftime(not_after.data(), not_after.size(), "%Y-%m-%dT%H:%M:%SZ", &tm);
    return CertificateSummary{std::move(*subject), std::move(*issuer), to_hex(md.data(), md_size),
                              not_after.data()};
}

std::string sha256_hex(QByteArrayView data) {
    std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
    unsigned int md_size = 0;
    // SHA-256 of memory cannot fail short of allocation failure; an empty string then says so.
    if (EVP_Digest(data.data(), static_cast<std::size_t>(data.size()), md.data(), &md_size,
                   EVP_sha256(), nullptr) != 1) {
        ERR_clear_error();
        return {};
    }
    return to_hex(md.data(), md_size);
}

} // namespace triaxcal::report
