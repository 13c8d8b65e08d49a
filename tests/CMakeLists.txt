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
    # Tests of one folder linking the same libraries share one precompiled header (the first one
    # makes it; Qt Test defines the folder, QT_TESTCASE_BUILDDIR, so folders cannot share).
    list(SORT T_LIBS)
    string(MD5 pch_key "${CMAKE_CURRENT_SOURCE_DIR};${T_LIBS}")
    get_property(pch_owner GLOBAL PROPERTY TRIAXCAL_TEST_PCH_${pch_key})
    if(pch_owner)
        triaxcal_pch(${T_NAME} REUSE_FROM ${pch_owner})
    else()
        set(parts Core Test Eigen)
        if(T_LIBS MATCHES "triaxcal_(store|session|ui)")
            list(APPEND parts Sql)
        endif()
        if(T_LIBS MATCHES "triaxcal_(session|report|ui)")
            list(APPEND parts Gui)
        endif()
        if(T_LIBS MATCHES "triaxcal_ui")
            list(APPEND parts Widgets)
        endif()
        triaxcal_pch(${T_NAME} PARTS ${parts})
        set_property(GLOBAL PROPERTY TRIAXCAL_TEST_PCH_${pch_key} ${T_NAME})
    endif()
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
if(TRIAXCAL_BUILD_BENCH)
    add_subdirectory(bench)
endif()
