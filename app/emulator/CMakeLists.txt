# triaxcal-txb-emulator: a TXB/1 MEMS board (FORMATS.md §5) on a serial port or a pty, in real
# time, with the simulated rig's MEMS as its signal; for the serial integration tests and for
# trying the serial path without hardware.
add_executable(triaxcal-txb-emulator
    main.cpp
    emulator_signal.cpp
)
target_link_libraries(triaxcal-txb-emulator PRIVATE triaxcal_rig Qt6::Core)
triaxcal_warnings(triaxcal-txb-emulator)
install(TARGETS triaxcal-txb-emulator RUNTIME DESTINATION bin)
