# What `cmake --install` puts where, and the Debian package CPack makes of it
# (`cpack -G DEB` in a build folder; test.sh builds it in build/release/package and
# tests/package installs it into a scratch root and runs it).
#
#   bin/                                  triaxcal, triaxcal-cli, triaxcal-txb-emulator
#   share/applications/, share/icons/, share/metainfo/
#                                         the desktop entry, the SVG icon, AppStream metadata
#   share/man/man1/                       the manual pages (gzipped, as Debian policy asks)
#   share/triaxcal/docs/                  the guides (docs/*.md and their screenshots):
#                                         the application's Help menu shows them
#   share/triaxcal/examples/              model files of the uncertainty workbench
#   share/triaxcal/schemas/               the DCC and D-SI schemas with their XML catalog
#   share/triaxcal/translations/          the .qm files (language.hpp looks here first)
#   share/doc/triaxcal/copyright          the licence, as Debian policy asks
#
# Runtime dependencies: dpkg-shlibdeps reads them off the installed binaries (every shared
# library they link); what a binary loads at run time without linking is added by hand: Qt's
# SQLite driver (a plugin), the DejaVu fonts the certificate is laid out in, Qt's own
# translations (standard dialogs in Italian) and socat (the emulator's pty pairs) recommended.
include(GNUInstallDirs)

set(TRIAXCAL_APP_ID org.triaxcal.TriaxCal)
set(TRIAXCAL_RELEASE_DATE 2026-12-18 CACHE STRING "Date of this version (metainfo, man pages)")
set(_pkg ${PROJECT_SOURCE_DIR}/packaging)
set(_gen ${PROJECT_BINARY_DIR}/packaging)

# Manual pages: the version and date filled in, then gzipped (-n: no time stamp, so the
# package is reproducible).
set(_man_pages triaxcal-cli)
if(TRIAXCAL_BUILD_GUI)
    list(APPEND _man_pages triaxcal)
endif()
list(APPEND _man_pages triaxcal-txb-emulator)
set(_man_outputs)
foreach(page IN LISTS _man_pages)
    configure_file(${_pkg}/man/${page}.1.in ${_gen}/man/${page}.1 @ONLY)
    add_custom_command(OUTPUT ${_gen}/man/${page}.1.gz
        COMMAND gzip -9 -n -c ${_gen}/man/${page}.1 > ${_gen}/man/${page}.1.gz
        DEPENDS ${_gen}/man/${page}.1
        COMMENT "Compressing the manual page ${page}(1)")
    list(APPEND _man_outputs ${_gen}/man/${page}.1.gz)
endforeach()
add_custom_target(man_pages ALL DEPENDS ${_man_outputs})
install(FILES ${_man_outputs} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

if(TRIAXCAL_BUILD_GUI)
    install(FILES ${_pkg}/${TRIAXCAL_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
    install(FILES ${_pkg}/${TRIAXCAL_APP_ID}.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
    configure_file(${_pkg}/${TRIAXCAL_APP_ID}.metainfo.xml.in
        ${_gen}/${TRIAXCAL_APP_ID}.metainfo.xml @ONLY)
    install(FILES ${_gen}/${TRIAXCAL_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
    # The compiled translations qt_add_translations makes in ui/ (and also builds in).
    file(GLOB _ts_files ${PROJECT_SOURCE_DIR}/translations/triaxcal_*.ts)
    foreach(ts IN LISTS _ts_files)
        get_filename_component(_lang ${ts} NAME_WE)
        install(FILES ${PROJECT_BINARY_DIR}/ui/${_lang}.qm
            DESTINATION ${CMAKE_INSTALL_DATADIR}/triaxcal/translations)
    endforeach()
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/triaxcal/docs
    FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.svg")
install(FILES
    ${PROJECT_SOURCE_DIR}/tests/data/gum_h2_impedance.model.json
    ${PROJECT_SOURCE_DIR}/tests/data/jcgm101_9_2_additive_rectangular.model.json
    DESTINATION ${CMAKE_INSTALL_DATADIR}/triaxcal/examples)
# The official DCC 3.1.2 and D-SI 2.1.0 schemas with their catalog (also built into the
# programs), so a laboratory can check a DCC with xmllint without TriaxCal (certificates.md).
install(FILES
    ${PROJECT_SOURCE_DIR}/core/report/schemas/catalog.xml
    ${PROJECT_SOURCE_DIR}/core/report/schemas/dcc_v3.1.2.xsd
    ${PROJECT_SOURCE_DIR}/core/report/schemas/SI_Format_v2.1.0.xsd
    ${PROJECT_SOURCE_DIR}/core/report/schemas/triaxcal_certificate_v1.xsd
    ${PROJECT_SOURCE_DIR}/core/report/schemas/COPYING.LESSER
    DESTINATION ${CMAKE_INSTALL_DATADIR}/triaxcal/schemas)
install(FILES ${_pkg}/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/triaxcal)

# The package.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME triaxcal)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The TriaxCal developers")
set(CPACK_PACKAGE_CONTACT "The TriaxCal developers <triaxcal@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "calibration of 3-axis accelerometers on a vibration exciter")
# CPack writes the summary as the control file's first line and this as the long description.
set(CPACK_PACKAGE_DESCRIPTION
"TriaxCal calibrates 3-axis accelerometers, above all low-cost digital MEMS, on a
single-axis vibration exciter: inclined planes turn one vertical vibration into
excitation of all three axes, a laser vibrometer measures each plane's spurious
motion, and the main and transverse sensitivities are computed with GUM and
Monte Carlo uncertainties (the INRiM method).

The package holds the desktop application (triaxcal), its headless front end
(triaxcal-cli), a TXB/1 MEMS board emulator, the guides and example models.
Without configured instruments everything runs on a simulated rig.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)   # triaxcal_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite, fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, socat")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "poppler-utils, xmlsec1")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_STRIP_FILES ON)
include(CPack)

# Everything the package installs, to build before cpack (test.sh builds this in the Release
# tree rather than every test program).
add_custom_target(package_contents)
add_dependencies(package_contents triaxcal-cli triaxcal-txb-emulator man_pages)
if(TRIAXCAL_BUILD_GUI)
    add_dependencies(package_contents triaxcal)
endif()
