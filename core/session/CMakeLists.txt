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
    src/evaluation.cpp
    src/result_json.cpp
    src/run_import.cpp
    src/run_export.cpp
    src/auth.cpp
)
add_library(triaxcal::session ALIAS triaxcal_session)
target_include_directories(triaxcal_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(triaxcal_session PUBLIC triaxcal_store triaxcal_rig triaxcal_engine Qt6::Core)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
target_link_libraries(triaxcal_session PRIVATE PkgConfig::SODIUM)
triaxcal_warnings(triaxcal_session)
