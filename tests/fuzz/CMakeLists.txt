# libFuzzer targets: one per parser of bytes that come from outside (STYLE.md "fuzz targets for
# every parser"). Built only with -DTRIAXCAL_FUZZ=ON under Clang (the fuzz preset); every
# library is then instrumented with -fsanitize=fuzzer-no-link plus SANITIZE, and these targets
# link libFuzzer's main with -fsanitize=fuzzer.
#
# Each target has a seed corpus in corpus/<name>/ (valid files and interesting broken ones,
# plus every crash the fuzzers found, minimised). Two CTest tests per target, label `fuzz`:
#   <target>_replay  runs every file of the seed corpus once (-runs=0): a regression test;
#   <target>_fuzz    fuzzes for TRIAXCAL_FUZZ_SECONDS from the seed corpus, new inputs going to
#                    the build tree (work/<name>), never into the repository.
# Either fails on any crash, sanitizer report, leak or violated property (fuzz_check.hpp);
# libFuzzer writes the input to artifacts/<target>-crash-... and the log names it.
#
# Longer runs by hand, e.g.:
#   build/fuzz/tests/fuzz/fuzz_plane_table -max_total_time=600 -max_len=4096 \
#       build/fuzz/tests/fuzz/work/plane_table tests/fuzz/corpus/plane_table
# then minimise a crash with -minimize_crash=1 and add it to corpus/<name>/.

set(TRIAXCAL_FUZZ_SECONDS 15 CACHE STRING "Seconds each <target>_fuzz test fuzzes")

# The parsers under test, compiled here instead of linking triaxcal_rig and triaxcal_engine:
# they are pure functions over bytes that need little else, and building only them (rather
# than the whole engine and rig under Clang + sanitizers, minutes on 2 cores) keeps the fuzz
# stage of test.sh short. A parser that starts to need another source file shows up here as a
# link error, never as a silently unfuzzed path.
set(_rig ${PROJECT_SOURCE_DIR}/core/rig)
set(_engine ${PROJECT_SOURCE_DIR}/core/engine)
file(GLOB _format_sources CONFIGURE_DEPENDS ${_rig}/src/formats/*.cpp)
add_library(triaxcal_fuzz_parsers STATIC
    ${_format_sources}
    ${_rig}/src/mems_raw.cpp
    ${_rig}/src/signal_file.cpp
    ${_engine}/src/frames.cpp      # interpolate_plane, to check the engine takes what the reader
    ${_engine}/src/correction.cpp  # accepts
)
if(EXISTS ${_rig}/src/serial/txb_protocol.cpp)
    target_sources(triaxcal_fuzz_parsers PRIVATE ${_rig}/src/serial/txb_protocol.cpp)
endif()
target_include_directories(triaxcal_fuzz_parsers PUBLIC ${_rig}/include ${_engine}/include)
target_link_libraries(triaxcal_fuzz_parsers
    PUBLIC Qt6::Core Eigen3::Eigen
    PRIVATE PkgConfig::SNDFILE)
triaxcal_warnings(triaxcal_fuzz_parsers)

# The signature checks of core/report that read files from outside (a signed PDF, a signed DCC),
# compiled here for the same reason: the verifiers and what they call, not the PDF and DCC
# writers, Qt Gui or libqrencode. read_dcc_identity sits in dcc_schema.cpp beside the schema
# validation, whose Q_INIT_RESOURCE needs the embedded schemas linked, hence schemas.qrc with
# AUTORCC (the schemas are not compiled unless validate_dcc is called, which no target does).
find_package(OpenSSL 3 REQUIRED)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
pkg_check_modules(XMLSEC REQUIRED IMPORTED_TARGET xmlsec1-openssl)
set(_report ${PROJECT_SOURCE_DIR}/core/report)
add_library(triaxcal_fuzz_signatures STATIC
    ${_report}/src/pdf_signature.cpp
    ${_report}/src/pdf_objects.cpp
    ${_report}/src/pdf_cms.cpp
    ${_report}/src/lab_key.cpp      # check_lab_key, summarize_certificate
    ${_report}/src/xml_signature.cpp
    ${_report}/src/dcc_schema.cpp
    ${_report}/schemas/schemas.qrc
)
target_include_directories(triaxcal_fuzz_signatures PUBLIC ${_report}/include ${_engine}/include)
target_link_libraries(triaxcal_fuzz_signatures
    PUBLIC Qt6::Core OpenSSL::Crypto
    PRIVATE PkgConfig::LIBXML2 PkgConfig::XMLSEC)
triaxcal_warnings(triaxcal_fuzz_signatures)
set_target_properties(triaxcal_fuzz_signatures PROPERTIES AUTOMOC OFF AUTORCC ON)

# The uncertainty workbench's model reader and formulas (FORMATS.md §7): the engine's sources
# they need, with muParser and nlohmann::json.
add_library(triaxcal_fuzz_models STATIC
    ${_engine}/src/uncertainty_model.cpp
    ${_engine}/src/model_json.cpp
    ${_engine}/src/distributions.cpp
    ${_engine}/src/gum.cpp
    ${_engine}/src/montecarlo.cpp
)
target_include_directories(triaxcal_fuzz_models PUBLIC ${_engine}/include)
target_link_libraries(triaxcal_fuzz_models
    PUBLIC Eigen3::Eigen
    PRIVATE Boost::headers muparser::muparser nlohmann_json::nlohmann_json)
target_compile_options(triaxcal_fuzz_models PRIVATE -fopenmp-simd)
triaxcal_warnings(triaxcal_fuzz_models)
set_target_properties(triaxcal_fuzz_models PROPERTIES AUTOMOC OFF)

add_custom_target(fuzzers)
set(_fuzz_artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
file(MAKE_DIRECTORY ${_fuzz_artifacts})

# triaxcal_add_fuzzer(NAME <target> SOURCE <file> CORPUS <dir> [MAX_LEN <bytes>] [DICT <file>]
#                     [LIBS <targets>])
# links triaxcal_fuzz_parsers (and LIBS) with libFuzzer's main; DICT is a libFuzzer dictionary
# of the format's tokens for the fuzz run.
function(triaxcal_add_fuzzer)
    cmake_parse_arguments(F "" "NAME;SOURCE;CORPUS;MAX_LEN;DICT" "LIBS" ${ARGN})
    if(NOT F_NAME OR NOT F_SOURCE OR NOT F_CORPUS)
        message(FATAL_ERROR "triaxcal_add_fuzzer needs NAME, SOURCE and CORPUS")
    endif()
    if(NOT F_MAX_LEN)
        set(F_MAX_LEN 4096)
    endif()
    add_executable(${F_NAME} ${F_SOURCE})
    target_link_libraries(${F_NAME} PRIVATE triaxcal_fuzz_parsers ${F_LIBS})
    target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer)
    triaxcal_warnings(${F_NAME})
    add_dependencies(fuzzers ${F_NAME})

    get_filename_component(_corpus ${F_CORPUS} ABSOLUTE)
    get_filename_component(_corpus_name ${_corpus} NAME)
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/work/${_corpus_name})
    file(MAKE_DIRECTORY ${_work})
    set(_common -max_len=${F_MAX_LEN} -timeout=20 -rss_limit_mb=2048
                -artifact_prefix=${_fuzz_artifacts}/${F_NAME}-)
    add_test(NAME ${F_NAME}_replay COMMAND ${F_NAME} -runs=0 ${_common} ${_corpus})
    set(_dict "")
    if(F_DICT)
        get_filename_component(_dict_file ${F_DICT} ABSOLUTE)
        set(_dict -dict=${_dict_file})
    endif()
    add_test(NAME ${F_NAME}_fuzz
             COMMAND ${F_NAME} -max_total_time=${TRIAXCAL_FUZZ_SECONDS} -print_final_stats=1
                     ${_common} ${_dict} ${_work} ${_corpus})
    math(EXPR _timeout "${TRIAXCAL_FUZZ_SECONDS} + 120")
    set(_env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp"
             "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
    set_tests_properties(${F_NAME}_replay PROPERTIES LABELS fuzz TIMEOUT 120 ENVIRONMENT "${_env}")
    set_tests_properties(${F_NAME}_fuzz PROPERTIES LABELS fuzz TIMEOUT ${_timeout}
                         DEPENDS ${F_NAME}_replay ENVIRONMENT "${_env}")
endfunction()

set(_corpora ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
triaxcal_add_fuzzer(NAME fuzz_plane_table SOURCE fuzz_plane_table.cpp
    CORPUS ${_corpora}/plane_table MAX_LEN 4096 DICT tables.dict)
triaxcal_add_fuzzer(NAME fuzz_reference_table SOURCE fuzz_reference_table.cpp
    CORPUS ${_corpora}/reference_table MAX_LEN 4096 DICT tables.dict)
triaxcal_add_fuzzer(NAME fuzz_run_manifest SOURCE fuzz_run_manifest.cpp
    CORPUS ${_corpora}/run_manifest MAX_LEN 8192 DICT run_manifest.dict)
triaxcal_add_fuzzer(NAME fuzz_mems_raw SOURCE fuzz_mems_raw.cpp
    CORPUS ${_corpora}/mems_raw MAX_LEN 1024)
triaxcal_add_fuzzer(NAME fuzz_signal_csv SOURCE fuzz_signal_csv.cpp
    CORPUS ${_corpora}/signal_csv MAX_LEN 4096)
# Signed PDFs are at least the 16 KiB /Contents placeholder as sign_pdf writes them; the compact
# seeds (the placeholder shrunk, re-signed) leave the fuzzer room to mutate what is parsed.
triaxcal_add_fuzzer(NAME fuzz_pdf_signature SOURCE fuzz_pdf_signature.cpp
    CORPUS ${_corpora}/pdf_signature MAX_LEN 65536 LIBS triaxcal_fuzz_signatures)
triaxcal_add_fuzzer(NAME fuzz_dcc_identity SOURCE fuzz_dcc_identity.cpp
    CORPUS ${_corpora}/dcc_identity MAX_LEN 65536 LIBS triaxcal_fuzz_signatures)
triaxcal_add_fuzzer(NAME fuzz_uncertainty_model SOURCE fuzz_uncertainty_model.cpp
    CORPUS ${_corpora}/uncertainty_model MAX_LEN 4096 DICT uncertainty_model.dict
    LIBS triaxcal_fuzz_models)
# The TXB/1 frame parser (FORMATS.md §5), once its target exists.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_txb_frames.cpp)
    triaxcal_add_fuzzer(NAME fuzz_txb_frames SOURCE fuzz_txb_frames.cpp
        CORPUS ${_corpora}/txb_frames MAX_LEN 2048)
endif()
