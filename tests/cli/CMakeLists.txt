triaxcal_add_test(NAME test_cli SOURCES test_cli.cpp LIBS triaxcal_rig LABELS integration)
target_compile_definitions(test_cli PRIVATE TRIAXCAL_CLI="$<TARGET_FILE:triaxcal-cli>")
add_dependencies(test_cli triaxcal-cli)
triaxcal_add_test(NAME test_cli_db SOURCES test_cli_db.cpp LIBS triaxcal_store triaxcal_rig LABELS integration)
target_compile_definitions(test_cli_db PRIVATE TRIAXCAL_CLI="$<TARGET_FILE:triaxcal-cli>")
add_dependencies(test_cli_db triaxcal-cli)
triaxcal_add_test(NAME test_cli_demo SOURCES test_cli_demo.cpp LIBS triaxcal_session LABELS "integration;slow" TIMEOUT 1800)
target_compile_definitions(test_cli_demo PRIVATE TRIAXCAL_CLI="$<TARGET_FILE:triaxcal-cli>"
    ${report_tools})
add_dependencies(test_cli_demo triaxcal-cli)
# Two full 1/3-octave demos and twenty killed ones in one test function each: more than Qt Test's
# default 5 minutes per function on 2 cores under the sanitizers.
set_tests_properties(test_cli_demo PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=1500000")
# The long tests start first (ctest -j orders by COST; a fresh clone has no cost data), so they
# overlap with the short ones instead of ending alone.
set_tests_properties(test_cli_demo PROPERTIES COST 1000)
triaxcal_add_test(NAME test_cli_uncertainty SOURCES test_cli_uncertainty.cpp LIBS Eigen3::Eigen LABELS integration)
target_compile_definitions(test_cli_uncertainty PRIVATE TRIAXCAL_CLI="$<TARGET_FILE:triaxcal-cli>")
add_dependencies(test_cli_uncertainty triaxcal-cli)
