<?xml version="1.0" encoding="UTF-8"?>
<dcc:digitalCalibrationCertificate xmlns:dcc="https://ptb.de/dcc" xmlns:triaxcal="https://triaxcal.example/certificate" schemaVersion="3.1.2">
  <dcc:administrativeData>
    <dcc:coreData>
      <dcc:uniqueIdentifier>TXC-2026-0001</dcc:uniqueIdentifier>
    </dcc:coreData>
  </dcc:administrativeData>
  <dcc:comment>
    <triaxcal:certificate number="TXC-2026-0001" contentSha256="80c91dcfcfa2b39a306f730673ef0300340d3dc9c7c80b89d3e5a573c1ff6ba9"/>
    <triaxcal:signature><ds:Signature xmlns:ds="http://www.w3.org/2000/09/xmldsig#">
<ds:SignedInfo>
<ds:CanonicalizationMethod Algorithm="http://www.w3.org/2001/10/xml-exc-c14n#"/>
<ds:SignatureMethod Algorithm="http://www.w3.org/2001/04/xmldsig-more#ecdsa-sha256"/>
<ds:Reference URI="">
<ds:Transforms>
<ds:Transform Algorithm="http://www.w3.org/2000/09/xmldsig#enveloped-signature"/>
<ds:Transform Algorithm="http://www.w3.org/2001/10/xml-exc-c14n#"/>
</ds:Transforms>
<ds:DigestMethod Algorithm="http://www.w3.org/2001/04/xmlenc#sha256"/>
<ds:DigestValue>IT5a33aPE3xVrp3aOmKNyMcE+hg9kjBMG5oIIGXUeZI=</ds:DigestValue>
</ds:Reference>
</ds:SignedInfo>
<ds:SignatureValue>gKISoC2PYawo62MyBgabWng6WaUPyXpFWPP2cCyyTLKL5mgjuRAO5/fMjOEL7lq+
HKRau1AsA/g/ZKP6ie6IrQ==</ds:SignatureValue>
<ds:KeyInfo>
<ds:X509Data>
<ds:X509Certificate>MIIBrTCCAVKgAwIBAgIRAJ7Hy376wO1bY+jM2bvUxTIwCgYIKoZIzj0EAwIwNzEY
MBYGA1UECgwPU2VlZCBsYWJvcmF0b3J5MRswGQYDVQQDDBJUcmlheENhbCBmdXp6
IHNlZWQwHhcNMjYxMjE4MTIxMTA2WhcNMzYxMjE1MTIxMTA2WjA3MRgwFgYDVQQK
DA9TZWVkIGxhYm9yYXRvcnkxGzAZBgNVBAMMElRyaWF4Q2FsIGZ1enogc2VlZDBZ
MBMGByqGSM49AgEGCCqGSM49AwEHA0IABBFkLgv5u4fLhLfV2Aj97iu5sGzsiLNA
Bsi3Dab3AJ3Xk+cNPUbQ9YSlimpfdH1tdXYqql5aAeQWW6ZQsEuyYGOjPzA9MAwG
A1UdEwEB/wQCMAAwDgYDVR0PAQH/BAQDAgbAMB0GA1UdDgQWBBRhRwNXNp7xrDtR
tWJlBBWuEnusETAKBggqhkjOPQQDAgNJADBGAiEAuQSyWgWWokugNQftCXdxpEsv
yrHS/gHha+bK+3shMYoCIQDdKFMe6oS7MPsv5vOYAo3agDVh+Xzc4DBtd4rG/Z/a
gg==
</ds:X509Certificate>
</ds:X509Data>
</ds:KeyInfo>
</ds:Signature></triaxcal:signature>
  </dcc:comment>
</dcc:digitalCalibrationCertificate>
