# triaxcal_rig: instruments and the files they produce. For now, the signal-file readers
# (FORMATS.md §3) used by triaxcal-cli; the instrument interfaces follow (issue 3).
add_library(triaxcal_rig STATIC
    src/signal_file.cpp
)
add_library(triaxcal::rig ALIAS triaxcal_rig)
target_include_directories(triaxcal_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(triaxcal_rig
    PUBLIC triaxcal_engine Qt6::Core
    PRIVATE PkgConfig::SNDFILE)
triaxcal_warnings(triaxcal_rig)
