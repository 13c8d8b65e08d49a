# The test suite. Every test is a Qt Test program registered with CTest and labelled
# unit, integration, gui or slow (ctest -L / -LE select by label).

# triaxcal_add_test(NAME <name> SOURCES <files...> LIBS <targets...> LABELS <labels...>)
function(triaxcal_add_test)
    cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
    add_executable(${T_NAME} ${T_SOURCES})
    target_link_libraries(${T_NAME} PRIVATE Qt6::Test ${T_LIBS})
    target_include_directories(${T_NAME} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
    target_compile_definitions(${T_NAME} PRIVATE
        TRIAXCAL_TEST_DATA="${CMAKE_CURRENT_FUNCTION_LIST_DIR}/data")
    triaxcal_warnings(${T_NAME})
    add_test(NAME ${T_NAME} COMMAND ${T_NAME})
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 600)
    endif()
    set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

# Independent tools the certificate's files are checked with: pdfsig, pdftotext (poppler),
# xmllint (libxml2) and xmlsec1, and the official DCC schemas with their catalog.
find_program(PDFSIG pdfsig REQUIRED)
find_program(PDFTOTEXT pdftotext REQUIRED)
find_program(XMLLINT xmllint REQUIRED)
find_program(XMLSEC1 xmlsec1 REQUIRED)
set(report_tools
    TRIAXCAL_PDFSIG="${PDFSIG}" TRIAXCAL_PDFTOTEXT="${PDFTOTEXT}"
    TRIAXCAL_XMLLINT="${XMLLINT}" TRIAXCAL_XMLSEC1="${XMLSEC1}"
    TRIAXCAL_SCHEMAS="${PROJECT_SOURCE_DIR}/core/report/schemas")

add_subdirectory(engine)
add_subdirectory(rig)
add_subdirectory(store)
add_subdirectory(report)
add_subdirectory(session)
add_subdirectory(cli)
if(TRIAXCAL_BUILD_GUI)
    add_subdirectory(gui)
endif()
# The package of sanitized programs is not what a laboratory installs: the package tests are
# the Release tree's (ctest --preset package).
if(NOT SANITIZE)
    add_subdirectory(package)
endif()
if(TRIAXCAL_BUILD_BENCH)
    add_subdirectory(bench)
endif()

