# triaxcal_rig: the instruments of a calibration bench and the files they produce
# (STYLE.md "Instruments"): interfaces, the simulated rig, the TXB/1 serial MEMS board, the
# readers and writers of FORMATS.md §2-§5 and §8. Qt Core + SerialPort, libsndfile; no GUI.
add_library(triaxcal_rig STATIC
    src/instruments.cpp
    src/signal_file.cpp
    src/mems_raw.cpp
)
add_library(triaxcal::rig ALIAS triaxcal_rig)

# --- file formats (FORMATS.md §2, §4, §8)
target_sources(triaxcal_rig PRIVATE
    src/formats/file_io.cpp
    src/formats/table_text.cpp
    src/formats/plane_table.cpp
    src/formats/reference_table.cpp
    src/formats/run_manifest.cpp
    src/formats/run_directory.cpp
)

# --- TXB/1 serial MEMS board (FORMATS.md §5)
target_sources(triaxcal_rig PRIVATE
    src/serial/txb_protocol.cpp
    src/serial/serial_transport.cpp
    src/serial/serial_mems_board.cpp
    src/sim/txb_board_emulator.cpp
)

# --- simulated rig (METHOD.md §1)
target_sources(triaxcal_rig PRIVATE
    src/sim/physics.cpp
    src/sim/sim_config.cpp
    src/sim/sim_config_json.cpp
    src/sim/world.cpp
    src/sim/signal_gen.cpp
    src/sim/sim_instruments.cpp
    src/sim/sim_mems.cpp
    src/sim/simulated_rig.cpp
)

# --- instrument threads and the factory
target_sources(triaxcal_rig PRIVATE
    include/triaxcal/rig/instrument_thread.hpp
    src/instrument_thread.cpp
    src/rig_config.cpp
    src/manual_instruments.cpp
    src/rig.cpp
)

target_include_directories(triaxcal_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(triaxcal_rig
    PUBLIC triaxcal_engine Qt6::Core Qt6::SerialPort
    PRIVATE PkgConfig::SNDFILE)
triaxcal_warnings(triaxcal_rig)
