# triaxcal_session: the calibration sequencer (METHOD.md §7): plans, the amplitude loop, point
# records and their evaluation, checkpoints in the store and resume; evaluating a stored session
# or a recorded run directory into a result (FORMATS.md §6).
add_library(triaxcal_session STATIC
    src/plan.cpp
    src/plan_templates.cpp
    src/acquisition.cpp
    src/point_record.cpp
    src/sequencer.cpp
    src/characterisation.cpp
    src/calibration_setup.cpp
    src/demo.cpp
    src/demo_certificate.cpp
    src/evaluation.cpp
    src/result_json.cpp
    src/run_import.cpp
    src/run_export.cpp
    src/auth.cpp
    src/review.cpp
    src/lab_identity.cpp
    src/certificate_body.cpp
    src/certificate_issue.cpp
    src/budget_defaults.cpp
)
add_library(triaxcal::session ALIAS triaxcal_session)
target_include_directories(triaxcal_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(triaxcal_session PUBLIC triaxcal_store triaxcal_rig triaxcal_report triaxcal_engine Qt6::Core)
target_compile_definitions(triaxcal_session PRIVATE TRIAXCAL_VERSION="${PROJECT_VERSION}")
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
target_link_libraries(triaxcal_session PRIVATE PkgConfig::SODIUM)
triaxcal_warnings(triaxcal_session)
