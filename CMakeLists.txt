cmake_minimum_required(VERSION 3.25)
project(TriaxCal
    VERSION 0.1.0
    DESCRIPTION "Simultaneous 3-axis vibration calibration of MEMS accelerometers"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TRIAXCAL_WERROR "Treat compiler warnings as errors" ON)
option(TRIAXCAL_BUILD_TESTS "Build the test suite" ON)
option(TRIAXCAL_BUILD_BENCH "Build the Google Benchmark programs in tests/bench" ON)
option(TRIAXCAL_BUILD_GUI "Build the desktop application (ui/, app/gui) and its tests" ON)
option(TRIAXCAL_FUZZ "Build the libFuzzer targets of tests/fuzz (Clang only; see the fuzz preset)" OFF)
set(SANITIZE "" CACHE STRING "Semicolon-separated sanitizers for every target, e.g. address;undefined")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TriaxcalWarnings)

if(SANITIZE)
    list(JOIN SANITIZE "," _sanitizers)
    add_compile_options(-fsanitize=${_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=${_sanitizers})
endif()
# Fuzzing: every library is instrumented for libFuzzer's coverage feedback; only the fuzz
# targets link libFuzzer itself (-fsanitize=fuzzer, in tests/fuzz). The sanitizers come from
# SANITIZE as for any other build.
if(TRIAXCAL_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "TRIAXCAL_FUZZ needs Clang (libFuzzer); use the fuzz preset")
    endif()
    # The instrumentation keeps the engine's `#pragma omp simd` loops from vectorising, which
    # Clang reports as -Wpass-failed; that says nothing about the code, only about this build.
    add_compile_options(-fsanitize=fuzzer-no-link -Wno-pass-failed)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(muparser 2.3 REQUIRED)       # the workbench's formulas (libmuparser-dev)
find_package(nlohmann_json 3.10 REQUIRED) # the workbench's model files (nlohmann-json3-dev)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui SerialPort Sql)

add_subdirectory(core/engine)
add_subdirectory(core/rig)
add_subdirectory(core/store)
add_subdirectory(core/report)
add_subdirectory(core/session)
if(TRIAXCAL_BUILD_GUI)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets PrintSupport Charts Svg PdfWidgets LinguistTools)
    find_package(QCustomPlotQt6 REQUIRED)
    add_subdirectory(ui)
endif()
add_subdirectory(app)
include(TriaxcalPackaging)

if(TRIAXCAL_BUILD_TESTS)
    enable_testing()
    find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
    add_subdirectory(tests)
endif()
if(TRIAXCAL_FUZZ)
    enable_testing()
    add_subdirectory(tests/fuzz)
endif()
