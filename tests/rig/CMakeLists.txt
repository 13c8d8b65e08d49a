triaxcal_add_test(NAME test_signal_file SOURCES test_signal_file.cpp
    LIBS triaxcal_rig PkgConfig::SNDFILE LABELS unit)
triaxcal_add_test(NAME test_instrument_thread SOURCES test_instrument_thread.cpp
    LIBS triaxcal_rig LABELS unit)
triaxcal_add_test(NAME test_rig_config SOURCES test_rig_config.cpp
    LIBS triaxcal_rig LABELS unit)
triaxcal_add_test(NAME test_plane_table SOURCES test_plane_table.cpp
    LIBS triaxcal_rig LABELS unit)
triaxcal_add_test(NAME test_reference_table SOURCES test_reference_table.cpp
    LIBS triaxcal_rig LABELS unit)
triaxcal_add_test(NAME test_mems_raw SOURCES test_mems_raw.cpp
    LIBS triaxcal_rig LABELS unit)
triaxcal_add_test(NAME test_run_directory SOURCES test_run_directory.cpp
    LIBS triaxcal_rig PkgConfig::SNDFILE LABELS unit)
# --- TXB/1 serial MEMS board (FORMATS.md §5)
triaxcal_add_test(NAME test_txb_protocol SOURCES test_txb_protocol.cpp
    LIBS triaxcal_rig LABELS unit)
triaxcal_add_test(NAME test_serial_mems_board SOURCES test_serial_mems_board.cpp
    LIBS triaxcal_rig LABELS unit)
triaxcal_add_test(NAME test_rig SOURCES test_rig.cpp
    LIBS triaxcal_rig LABELS unit)

# simulated rig (METHOD.md §1, docs/simulator.md)
triaxcal_add_test(NAME test_sim_physics SOURCES test_sim_physics.cpp sim_bench.hpp
    LIBS triaxcal_rig triaxcal_session LABELS unit)
triaxcal_add_test(NAME test_serial_emulator SOURCES test_serial_emulator.cpp
    LIBS triaxcal_rig LABELS integration TIMEOUT 300)
target_compile_definitions(test_serial_emulator PRIVATE
    TRIAXCAL_TXB_EMULATOR="$<TARGET_FILE:triaxcal-txb-emulator>"
    TRIAXCAL_CLI="$<TARGET_FILE:triaxcal-cli>")
add_dependencies(test_serial_emulator triaxcal-txb-emulator triaxcal-cli)
triaxcal_add_test(NAME test_simulated_rig SOURCES test_simulated_rig.cpp sim_bench.hpp
    LIBS triaxcal_rig triaxcal_session LABELS unit)
triaxcal_add_test(NAME test_sim_calibration SOURCES test_sim_calibration.cpp sim_bench.hpp
    LIBS triaxcal_rig triaxcal_session LABELS unit)
# The long tests start first (ctest -j orders by COST; a fresh clone has no cost data), so they
# overlap with the short ones instead of ending alone.
set_tests_properties(test_serial_emulator PROPERTIES COST 100)
