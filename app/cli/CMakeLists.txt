# triaxcal-cli: every capability of TriaxCal, headless (FORMATS.md §1). Links everything but ui.
add_executable(triaxcal-cli
    main.cpp
    cli.cpp
    command_fit.cpp
    command_correct.cpp
    command_mems.cpp
    command_demo.cpp
    command_analyze.cpp
    command_db.cpp
    command_verify.cpp
    command_certificate.cpp
    command_uncertainty.cpp
)
target_link_libraries(triaxcal-cli PRIVATE triaxcal_session triaxcal_store triaxcal_rig triaxcal_engine Qt6::Core Qt6::Gui)
target_compile_definitions(triaxcal-cli PRIVATE TRIAXCAL_VERSION="${PROJECT_VERSION}")
triaxcal_warnings(triaxcal-cli)
install(TARGETS triaxcal-cli RUNTIME DESTINATION bin)
