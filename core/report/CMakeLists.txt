# triaxcal_report: the calibration certificate (STYLE.md): its content and completeness check,
# the PDF (Qt Gui's QPdfWriter, QR code by libqrencode) with its CMS signature (OpenSSL), the
# DCC XML (libxml2) validated against the official DCC 3.1.2 / D-SI 2.1.0 schemas (compiled in
# as resources) with its enveloped XML signature (xmlsec), and the laboratory's signing key.
# It knows nothing of the database: the session layer fills the content (dependencies point
# one way: session → report → engine).
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
pkg_check_modules(XMLSEC REQUIRED IMPORTED_TARGET xmlsec1-openssl)
pkg_check_modules(QRENCODE REQUIRED IMPORTED_TARGET libqrencode)
find_package(OpenSSL 3 REQUIRED)

add_library(triaxcal_report STATIC
    src/certificate_content.cpp
    src/lab_key.cpp
    src/pdf_certificate.cpp
    src/pdf_format.cpp
    src/pdf_layout.cpp
    src/pdf_plots.cpp
    src/pdf_results.cpp
    src/pdf_sections.cpp
    src/pdf_signature.cpp
    src/pdf_objects.cpp
    src/pdf_cms.cpp
    src/dcc.cpp
    src/dcc_schema.cpp
    src/xml_signature.cpp
    schemas/schemas.qrc
)
add_library(triaxcal::report ALIAS triaxcal_report)
target_include_directories(triaxcal_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(triaxcal_report PUBLIC triaxcal_engine Qt6::Core Qt6::Gui)
target_link_libraries(triaxcal_report PRIVATE PkgConfig::LIBXML2 PkgConfig::XMLSEC
    PkgConfig::QRENCODE OpenSSL::Crypto)
triaxcal_warnings(triaxcal_report)
set_target_properties(triaxcal_report PROPERTIES AUTOMOC OFF AUTORCC ON)
