# triaxcal_ui: the desktop application's screens as a static library (STYLE.md): the guided
# calibration, plots, review, records, the uncertainty workbench and settings. The executable
# (app/gui) is a main.cpp over it; tests/gui drives it offscreen.

add_library(triaxcal_ui STATIC
    # Shell: context, window, navigation
    include/triaxcal/ui/app_context.hpp
    src/app_context.cpp
    include/triaxcal/ui/main_window.hpp
    src/main_window.cpp
    include/triaxcal/ui/language.hpp
    src/language.cpp
    src/settings_page.cpp
    # The user guides (docs/*-guide.md) in the Help menu's window
    include/triaxcal/ui/guides.hpp
    src/guides.cpp
    src/guide_viewer.cpp
    # Sign-in, first start, users and the audit trail of a record
    src/sign_in_page.cpp
    src/first_start_page.cpp
    src/users_page.cpp
    src/password_dialog.cpp
    src/audit_view.cpp
    # Calibration: the runner thread, the wizard, live plots, home
    src/calibration_runner.cpp
    src/home_page.cpp
    src/calibrate_page.cpp
    src/plan_editor.cpp
    src/mounting_view.cpp
    src/live_plots.cpp
    # Review
    src/results_page.cpp
    src/results_export.cpp
    src/results_positions_tab.cpp
    src/results_gum_mc_tab.cpp
    src/results_comparison_tab.cpp
    # Review: signatures, the certificate (issue 6)
    src/review_page.cpp
    src/review_signatures.cpp
    src/review_certificate.cpp
    src/review_jobs.cpp
    # Planes: library, plots, guided characterisation
    src/planes_page.cpp
    src/plane_plots.cpp
    src/characterisation_wizard.cpp
    src/aim_view.cpp
    # Records: reference sensors, devices and customers
    src/references_page.cpp
    src/devices_page.cpp
    # The uncertainty workbench (issue 7): models, their evaluation, the budget defaults
    src/workbench_page.cpp
    src/workbench_editor.cpp
    src/workbench_inputs.cpp
    src/workbench_distributions.cpp
    src/workbench_results.cpp
    src/workbench_pdf.cpp
    src/workbench_budget.cpp
)
add_library(triaxcal::ui ALIAS triaxcal_ui)
target_include_directories(triaxcal_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(triaxcal_ui PUBLIC triaxcal_session Qt6::Widgets
    PRIVATE Qt6::PrintSupport Qt6::Charts Qt6::Svg Qt6::PdfWidgets Qt6::SerialPort QCustomPlotQt6::QCustomPlotQt6)
triaxcal_warnings(triaxcal_ui)
# The guides are looked for in TRIAXCAL_DOCS_DIR, <bin>/../share/triaxcal/docs (installed), then
# the source tree's docs (a build tree; guides.hpp). The version is the About box's.
target_compile_definitions(triaxcal_ui PRIVATE
    TRIAXCAL_SOURCE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs" TRIAXCAL_VERSION="${PROJECT_VERSION}")

# The application's icon as :/triaxcal/org.triaxcal.TriaxCal.svg (main_window.hpp). On a static
# library qt_add_resources makes an object library that is linked into every executable using
# triaxcal_ui, so the resource registers itself at start without Q_INIT_RESOURCE.
qt_add_resources(triaxcal_ui "ui_icons" PREFIX "/triaxcal" BASE ${PROJECT_SOURCE_DIR}/packaging
    FILES ${PROJECT_SOURCE_DIR}/packaging/org.triaxcal.TriaxCal.svg)

# English is the source; translations/triaxcal_<code>.ts become :/i18n/triaxcal_<code>.qm
# (language.hpp). `cmake --build … --target update_translations` runs lupdate over the sources:
# triaxcal_ui's and the desktop application's main.cpp (its options and start-up messages).
get_target_property(_ui_sources triaxcal_ui SOURCES)
qt_add_translations(triaxcal_ui TS_FILES ${PROJECT_SOURCE_DIR}/translations/triaxcal_it.ts
    SOURCES ${_ui_sources} ${PROJECT_SOURCE_DIR}/app/gui/main.cpp
    LUPDATE_OPTIONS -no-obsolete -locations relative)
