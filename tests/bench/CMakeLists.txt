# Google Benchmark programs: they report throughput and never assert a time (STYLE.md).
# Build them in a Release build directory for meaningful numbers.
find_package(benchmark REQUIRED)

# Sine fits (METHOD.md §4): 3-parameter (with and without the residual pass) and 4-parameter.
add_executable(triaxcal_bench_fit bench_fit.cpp)
target_link_libraries(triaxcal_bench_fit PRIVATE benchmark::benchmark triaxcal_engine)
triaxcal_warnings(triaxcal_bench_fit)

# Sensitivity solve (METHOD.md §5), 8 positions, cold and warm-started (Monte Carlo use).
add_executable(triaxcal_bench_sensitivity bench_sensitivity.cpp)
target_link_libraries(triaxcal_bench_sensitivity PRIVATE benchmark::benchmark triaxcal_engine)
triaxcal_warnings(triaxcal_bench_sensitivity)

# The calibration model of one frequency (METHOD.md §6): model evaluation, GUM, Monte Carlo
# trials per second on one core.
add_executable(triaxcal_bench_calibration bench_calibration.cpp)
target_link_libraries(triaxcal_bench_calibration PRIVATE benchmark::benchmark triaxcal_engine)
target_include_directories(triaxcal_bench_calibration PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
triaxcal_warnings(triaxcal_bench_calibration)

# Uncertainty engine (METHOD.md §6): Monte Carlo trials/s, summaries, RNG, GUM H.2, and the
# workbench's formulas (FORMATS.md §7): trials/s of a five-input nonlinear model.
if(NOT TARGET benchmark::benchmark)
    find_package(benchmark REQUIRED)
endif()
add_executable(triaxcal_bench_uncertainty bench_uncertainty.cpp)
target_link_libraries(triaxcal_bench_uncertainty PRIVATE benchmark::benchmark triaxcal_engine)
triaxcal_warnings(triaxcal_bench_uncertainty)

# `analyze` per point (FORMATS.md §1): import, record analysis and quality gates, storage with
# raw files and evaluation of a 24-record run directory, with 1, 10 and 100 runs already in the
# database.
add_executable(triaxcal_bench_analyze bench_analyze.cpp)
target_link_libraries(triaxcal_bench_analyze PRIVATE benchmark::benchmark triaxcal_session)
target_include_directories(triaxcal_bench_analyze PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../session)
triaxcal_warnings(triaxcal_bench_analyze)

# GUI responsiveness during a live sweep: the longest event-loop stall and the plot frame time.
if(TRIAXCAL_BUILD_GUI)
    add_executable(triaxcal_bench_gui_responsiveness bench_gui_responsiveness.cpp)
    target_link_libraries(triaxcal_bench_gui_responsiveness PRIVATE benchmark::benchmark triaxcal_ui
        Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6)
    target_include_directories(triaxcal_bench_gui_responsiveness PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
    triaxcal_warnings(triaxcal_bench_gui_responsiveness)
    set(_gui_bench triaxcal_bench_gui_responsiveness)
endif()

# What test.sh builds in Release: the benchmark programs alone (the tests run in the asan build).
add_custom_target(benchmarks DEPENDS triaxcal_bench_fit triaxcal_bench_sensitivity
    triaxcal_bench_calibration triaxcal_bench_uncertainty triaxcal_bench_analyze ${_gui_bench})
