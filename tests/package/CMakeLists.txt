# The Debian package (issue 8), labelled `package`: made with CPack, unpacked into a scratch
# root with dpkg -x, checked and run (test_package.sh), and every command of the docs run
# against the unpacked programs (tests/docs). The sanitizer preset leaves them out (it would
# package sanitized programs); test.sh runs them in the Release tree (ctest --preset package),
# after building the target package_contents.
find_program(DPKG_DEB dpkg-deb REQUIRED)
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate REQUIRED)
find_program(APPSTREAMCLI appstreamcli REQUIRED)
find_program(GROFF groff REQUIRED)
execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE _arch
    OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(_package_dir ${PROJECT_BINARY_DIR}/package)
set(_deb ${_package_dir}/triaxcal_${PROJECT_VERSION}_${_arch}.deb)

add_test(NAME package_deb
    COMMAND ${CMAKE_CPACK_COMMAND} -G DEB --config ${PROJECT_BINARY_DIR}/CPackConfig.cmake
            -B ${_package_dir})
set_tests_properties(package_deb PROPERTIES FIXTURES_SETUP triaxcal_deb LABELS package
    TIMEOUT 600)

add_test(NAME package_contents
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${_package_dir} ${PROJECT_VERSION}
            ${CMAKE_CURRENT_SOURCE_DIR}/expected-files.txt ${PROJECT_SOURCE_DIR})
set_tests_properties(package_contents PROPERTIES FIXTURES_REQUIRED triaxcal_deb LABELS package
    TIMEOUT 600)

# The unpacked package the docs' commands run against.
add_test(NAME package_unpack
    COMMAND bash -c "rm -rf '${_package_dir}/root' && dpkg -x '${_deb}' '${_package_dir}/root'")
set_tests_properties(package_unpack PROPERTIES FIXTURES_REQUIRED triaxcal_deb
    FIXTURES_SETUP triaxcal_root LABELS package)

file(GLOB _docs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(doc IN LISTS _docs ITEMS ${PROJECT_SOURCE_DIR}/README.md)
    get_filename_component(_stem ${doc} NAME_WE)
    add_test(NAME docs_${_stem}
        COMMAND bash ${PROJECT_SOURCE_DIR}/tests/docs/test_doc_commands.sh ${_package_dir}/root
                ${PROJECT_SOURCE_DIR} ${doc})
    set_tests_properties(docs_${_stem} PROPERTIES FIXTURES_REQUIRED triaxcal_root
        LABELS "package;docs" TIMEOUT 900)
endforeach()
