triaxcal_add_test(NAME test_cli SOURCES test_cli.cpp LIBS triaxcal_rig LABELS integration)
target_compile_definitions(test_cli PRIVATE TRIAXCAL_CLI="$<TARGET_FILE:triaxcal-cli>")
add_dependencies(test_cli triaxcal-cli)
