triaxcal_add_test(NAME test_signal_file SOURCES test_signal_file.cpp
    LIBS triaxcal_rig PkgConfig::SNDFILE LABELS unit)
