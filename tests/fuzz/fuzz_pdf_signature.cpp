// libFuzzer target: the PDF certificate's signature check (pdf_signature.hpp), which reads files
// that come from anywhere. Any bytes give either an error with a message or a check whose fields
// say what a verified signature says: the whole file covered, the signer's certificate as PEM
// with a readable subject. Nothing crashes, leaks or hangs (the seeds are signed PDFs, compact
// and as sign_pdf writes them, and damaged ones: corpus/pdf_signature).
#include "fuzz_check.hpp"

#include <triaxcal/report/lab_key.hpp>
#include <triaxcal/report/pdf_signature.hpp>

#include <QByteArray>

#include <cstdint>
#include <openssl/err.h>

using namespace triaxcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // OpenSSL's error queue is per thread and outlives a call: each input starts from an empty
    // one, so that a run does not depend on the inputs before it.
    ERR_clear_error();
    const QByteArray pdf(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const auto check = report::verify_pdf_signature(pdf);
    if (!check) {
        FUZZ_CHECK(!check.error().message.empty(), "an error without a message");
        return 0;
    }
    FUZZ_CHECK(check->covers_whole_file, "a verified signature that does not cover the file");
    FUZZ_CHECK(check->certificate_pem.rfind("-----BEGIN CERTIFICATE-----", 0) == 0,
               "the signer's certificate is not PEM");
    const auto summary = report::summarize_certificate(check->certificate_pem);
    FUZZ_CHECK(summary.ok() && summary->subject == check->signer_subject,
               "the signer's subject is not that of the certificate returned");
    return 0;
}
