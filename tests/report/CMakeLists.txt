# core/report: the certificate's content, PDF, DCC and signatures. The files are checked with
# independent tools as well (report_tools, tests/CMakeLists.txt).
foreach(t test_certificate_content test_lab_key test_pdf_signature test_pdf_certificate test_dcc
          test_xml_signature)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
        triaxcal_add_test(NAME ${t} SOURCES ${t}.cpp sample_content.hpp LIBS triaxcal_report
            LABELS unit)
        target_compile_definitions(${t} PRIVATE ${report_tools})
    endif()
endforeach()
