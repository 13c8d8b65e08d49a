# The desktop application driven offscreen (QT_QPA_PLATFORM=offscreen) by clicks and keys.
triaxcal_add_test(NAME test_gui_sign_in SOURCES test_gui_sign_in.cpp
    LIBS triaxcal_ui Qt6::Widgets LABELS gui)
target_include_directories(test_gui_sign_in PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
triaxcal_add_test(NAME test_gui_calibration SOURCES test_gui_calibration.cpp
    LIBS triaxcal_ui Qt6::Widgets LABELS "gui;slow" TIMEOUT 1500)
target_include_directories(test_gui_calibration PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
target_compile_definitions(test_gui_calibration PRIVATE TRIAXCAL_CLI="$<TARGET_FILE:triaxcal-cli>")
add_dependencies(test_gui_calibration triaxcal-cli)

# Screenshots under Xvfb (xcb): written to screenshots/ in this build folder;
# scripts/update-screenshots.sh copies them to docs/screenshots.
add_executable(test_gui_screenshots test_gui_screenshots.cpp)
target_link_libraries(test_gui_screenshots PRIVATE Qt6::Test triaxcal_ui Qt6::Widgets
    QCustomPlotQt6::QCustomPlotQt6)
target_include_directories(test_gui_screenshots PRIVATE ${PROJECT_SOURCE_DIR}/ui/src
    ${PROJECT_SOURCE_DIR}/tests/support)
triaxcal_warnings(test_gui_screenshots)
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME test_gui_screenshots
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:test_gui_screenshots>)
set_tests_properties(test_gui_screenshots PROPERTIES LABELS "gui;slow" TIMEOUT 900
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;TRIAXCAL_SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots;ASAN_OPTIONS=detect_leaks=1:abort_on_error=1")
# ASAN_OPTIONS without test.sh's strict_string_checks: libxkbcommon-x11 (the xcb platform's
# keyboard setup) calls strndup() on a length-bounded buffer that is not NUL-terminated, which
# is correct C but is reported under strict_string_checks. Only this test uses xcb.
triaxcal_add_test(NAME test_gui_records SOURCES test_gui_records.cpp
    LIBS triaxcal_ui Qt6::Widgets LABELS gui)
target_include_directories(test_gui_records PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
# The results review against the evaluation: two fast demo calibrations of one device.
triaxcal_add_test(NAME test_gui_results SOURCES test_gui_results.cpp
    LIBS triaxcal_ui Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6 LABELS "gui;slow" TIMEOUT 900)
target_include_directories(test_gui_results PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
triaxcal_add_test(NAME test_gui_wizard SOURCES test_gui_wizard.cpp
    LIBS triaxcal_ui Qt6::Widgets LABELS "gui;slow" TIMEOUT 1200)
target_include_directories(test_gui_wizard PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
# The planes screen: characterisation by clicks, library, overlaid plots, withdrawal, export.
triaxcal_add_test(NAME test_gui_planes SOURCES test_gui_planes.cpp
    LIBS triaxcal_ui Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6 LABELS gui TIMEOUT 1500)
target_include_directories(test_gui_planes PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
# The review and certificate screen (issue 6): draft in the PDF view, the three signatures,
# issue, saving the PDF and DCC and checking them, over tests/session's certificate laboratory.
triaxcal_add_test(NAME test_gui_review SOURCES test_gui_review.cpp
    LIBS triaxcal_ui Qt6::Widgets Qt6::PdfWidgets LABELS gui TIMEOUT 900)
target_include_directories(test_gui_review PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
# The uncertainty workbench (issue 7): the model editor, runs with progress and Cancel, the
# JCGM 101 §9.2.3 example, model files, the PDF report (read back with pdftotext); and its
# calibration budget defaults tab.
triaxcal_add_test(NAME test_gui_workbench SOURCES test_gui_workbench.cpp
    LIBS triaxcal_ui Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6 LABELS gui TIMEOUT 1200)
target_include_directories(test_gui_workbench PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
target_compile_definitions(test_gui_workbench PRIVATE TRIAXCAL_PDFTOTEXT="${PDFTOTEXT}")
triaxcal_add_test(NAME test_gui_workbench_budget SOURCES test_gui_workbench_budget.cpp
    LIBS triaxcal_ui Qt6::Widgets LABELS gui)
target_include_directories(test_gui_workbench_budget PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
# The first run (issue 8): Home's Getting started checklist, the Help menu's guides (written by
# the test into a folder named by TRIAXCAL_DOCS_DIR), F1 by role, the About box, the window icon.
triaxcal_add_test(NAME test_gui_first_run SOURCES test_gui_first_run.cpp
    LIBS triaxcal_ui Qt6::Widgets LABELS gui)
target_include_directories(test_gui_first_run PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
# The long tests start first (ctest -j orders by COST; a fresh clone has no cost data), so they
# overlap with the short ones instead of ending alone.
set_tests_properties(test_gui_screenshots test_gui_calibration PROPERTIES COST 100)
