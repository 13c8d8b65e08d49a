# triaxcal_session: the calibration sequencer (METHOD.md §7): plans, the amplitude loop, point
# records and their evaluation, checkpoints in the store and resume.
add_library(triaxcal_session STATIC
    src/plan.cpp
    src/acquisition.cpp
)
add_library(triaxcal::session ALIAS triaxcal_session)
target_include_directories(triaxcal_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(triaxcal_session PUBLIC triaxcal_rig triaxcal_engine Qt6::Core)
triaxcal_warnings(triaxcal_session)
