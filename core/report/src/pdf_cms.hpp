// The cryptographic half of the PDF signature (pdf_signature.cpp), with OpenSSL 3: the detached
// CMS signature (RFC 5652) that goes into /Contents, and its checks when verifying, which hold
// every byte of /Contents to what one signer over id-data allows so that none can change
// unnoticed. The PDF side (which bytes are signed, where /Contents is) is not this file's
// business.
//
// Private to triaxcal_report: not installed, not part of the API.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/report/lab_key.hpp>

#include <QByteArray>

#include <memory>
#include <openssl/cms.h>
#include <openssl/x509.h>
#include <string>

namespace triaxcal::report::detail {

struct CmsFree {
    void operator()(CMS_ContentInfo* p) const { CMS_ContentInfo_free(p); }
};
using CmsPtr = std::unique_ptr<CMS_ContentInfo, CmsFree>;

/// The DER of a detached CMS signature over `data` by `key`, with the signer's certificate and
/// its SigningCertificateV2 attribute (PAdES).
Result<QByteArray> cms_sign(const QByteArray& data, const LabKey& key);

/// The CMS in the raw hex digits of /Contents (whitespace allowed), refused unless the DER
/// re-encodes to itself and only zeros follow it.
Result<CmsPtr> decode_contents(const QByteArray& hex_digits);

/// Checks the one signer of `cms` against `signed_bytes`, telling a damaged signature from
/// changed signed bytes; returns the signer's certificate, owned by `cms`.
Result<X509*> check_signer(CMS_ContentInfo& cms, const QByteArray& signed_bytes);

/// The full CMS verification as any reader does it (trust in the certificate excepted), then the
/// signer's certificate `cert` as PEM.
Result<std::string> verify_cms(CMS_ContentInfo& cms, X509& cert, const QByteArray& signed_bytes);

} // namespace triaxcal::report::detail
