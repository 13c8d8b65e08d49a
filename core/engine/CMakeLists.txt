# triaxcal_engine: the metrology engine. Pure C++20 with Eigen and FFTW (muParser and
# nlohmann::json for the uncertainty workbench's models), no Qt at all, so it can be tested,
# benchmarked and reused alone (METHOD.md §2-§6, FORMATS.md §7).
add_library(triaxcal_engine STATIC
    src/frames.cpp
    src/correction.cpp
    src/sinefit.cpp
    src/quality.cpp
    src/signals.cpp
    src/sensitivity.cpp
    src/distributions.cpp
    src/gum.cpp
    src/montecarlo.cpp
    src/calibration.cpp
    src/measurement.cpp
    src/uncertainty_model.cpp
    src/model_json.cpp
)
add_library(triaxcal::engine ALIAS triaxcal_engine)
target_include_directories(triaxcal_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(triaxcal_engine
    PUBLIC Eigen3::Eigen
    PRIVATE PkgConfig::FFTW3 Boost::headers muparser::muparser nlohmann_json::nlohmann_json)
# Reductions in the sine fits are vectorised with `#pragma omp simd` (no OpenMP runtime).
target_compile_options(triaxcal_engine PRIVATE -fopenmp-simd)
set_target_properties(triaxcal_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
triaxcal_warnings(triaxcal_engine)
