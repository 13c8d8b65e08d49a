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
<ds:DigestMethod Algorithm="http://www.w3.org/2001/04/xmlenc#sha