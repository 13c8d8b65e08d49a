// libFuzzer target: what verifying a DCC reads from a file that comes from anywhere, the
// identity it states (read_dcc_identity, dcc.hpp) and its enveloped XML signature
// (verify_dcc_signature, xml_signature.hpp), both on every input. Any bytes give an error with a
// message or a result; a verified signature returns its certificate as PEM with that
// certificate's subject. Nothing crashes, leaks or hangs (seeds: a signed DCC from the
// demonstration run, a short signed one, damaged ones: corpus/dcc_identity).
//
// Built with dcc_schema.cpp and the embedded schemas (schemas.qrc) because read_dcc_identity
// lives beside the schema validation; the schemas are linked, never compiled here.
#include "fuzz_check.hpp"

#include <triaxcal/report/dcc.hpp>
#include <triaxcal/report/lab_key.hpp>
#include <triaxcal/report/xml_signature.hpp>

#include <cstdint>
#include <openssl/err.h>
#include <string_view>

using namespace triaxcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // OpenSSL's error queue is per thread and outlives a call: each input starts from an empty
    // one, so that a run does not depend on the inputs before it.
    ERR_clear_error();
    const std::string_view xml(reinterpret_cast<const char*>(data), size);
    const auto identity = report::read_dcc_identity(xml);
    FUZZ_CHECK(identity.ok() || !identity.error().message.empty(), "an error without a message");
    const auto check = report::verify_dcc_signature(xml);
    if (!check) {
        FUZZ_CHECK(!check.error().message.empty(), "an error without a message");
        return 0;
    }
    FUZZ_CHECK(check->certificate_pem.rfind("-----BEGIN CERTIFICATE-----", 0) == 0,
               "the signer's certificate is not PEM");
    const auto summary = report::summarize_certificate(check->certificate_pem);
    FUZZ_CHECK(summary.ok() && summary->subject == check->signer_subject,
               "the signer's subject is not that of the certificate returned");
    return 0;
}
