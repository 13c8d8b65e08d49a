# Tests of core/store (docs/database.md).
triaxcal_add_test(NAME test_store_database SOURCES test_database.cpp store_fixture.hpp
    LIBS triaxcal_store LABELS unit)
triaxcal_add_test(NAME test_store_audit SOURCES test_audit.cpp store_fixture.hpp
    LIBS triaxcal_store LABELS unit)
triaxcal_add_test(NAME test_store_raw SOURCES test_raw_store.cpp store_fixture.hpp
    LIBS triaxcal_store LABELS unit)
triaxcal_add_test(NAME test_store_repositories SOURCES test_repositories.cpp store_fixture.hpp
    LIBS triaxcal_store LABELS unit)
triaxcal_add_test(NAME test_store_sessions SOURCES test_sessions.cpp store_fixture.hpp
    LIBS triaxcal_store LABELS unit)
triaxcal_add_test(NAME test_store_remeasure SOURCES test_remeasure.cpp store_fixture.hpp
    LIBS triaxcal_store LABELS unit)
triaxcal_add_test(NAME test_store_conditions SOURCES test_conditions.cpp store_fixture.hpp
    LIBS triaxcal_store LABELS unit)
triaxcal_add_test(NAME test_store_check_backup SOURCES test_check_backup.cpp store_fixture.hpp
    LIBS triaxcal_store LABELS unit)

# Crash safety (integration): the test SIGKILLs store_crash_writer at random moments.
add_executable(store_crash_writer crash_writer.cpp store_fixture.hpp)
target_link_libraries(store_crash_writer PRIVATE triaxcal_store)
triaxcal_warnings(store_crash_writer)
triaxcal_add_test(NAME test_store_crash SOURCES test_crash.cpp store_fixture.hpp
    LIBS triaxcal_store LABELS integration TIMEOUT 900)
target_compile_definitions(test_store_crash PRIVATE
    TRIAXCAL_CRASH_WRITER="$<TARGET_FILE:store_crash_writer>")
add_dependencies(test_store_crash store_crash_writer)
