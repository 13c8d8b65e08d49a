# Engine unit tests. Each helper-free test class covers one unit of core/engine.

# geom: frames, correction and sensitivity (METHOD.md §2, §3, §5)
triaxcal_add_test(NAME test_frames SOURCES test_frames.cpp LIBS triaxcal_engine LABELS unit)
triaxcal_add_test(NAME test_correction SOURCES test_correction.cpp LIBS triaxcal_engine LABELS unit)
triaxcal_add_test(NAME test_sensitivity SOURCES test_sensitivity.cpp LIBS triaxcal_engine LABELS unit)

# fits: sine fits, record quality, signal phasors (METHOD.md §4)
triaxcal_add_test(NAME test_sinefit SOURCES test_sinefit.cpp LIBS triaxcal_engine LABELS unit)
triaxcal_add_test(NAME test_quality SOURCES test_quality.cpp LIBS triaxcal_engine LABELS unit)
triaxcal_add_test(NAME test_signals SOURCES test_signals.cpp LIBS triaxcal_engine LABELS unit)

# calib: the calibration of one frequency as a measurement model, GUM and Monte Carlo (METHOD.md §6)
triaxcal_add_test(NAME test_calibration SOURCES test_calibration.cpp LIBS triaxcal_engine
    LABELS unit)

# unc: distributions and generator, GUM framework, Monte Carlo (METHOD.md §6, JCGM 100/101)
triaxcal_add_test(NAME test_distributions SOURCES test_distributions.cpp
    LIBS triaxcal_engine Boost::headers LABELS unit)
triaxcal_add_test(NAME test_gum SOURCES test_gum.cpp LIBS triaxcal_engine LABELS unit)
triaxcal_add_test(NAME test_montecarlo SOURCES test_montecarlo.cpp LIBS triaxcal_engine LABELS unit)

# records → model inputs with quality gates (METHOD.md §4, §7)
triaxcal_add_test(NAME test_measurement SOURCES test_measurement.cpp LIBS triaxcal_engine LABELS unit)
# The long tests start first (ctest -j orders by COST; a fresh clone has no cost data), so they
# overlap with the short ones instead of ending alone.
set_tests_properties(test_calibration PROPERTIES COST 100)
# The uncertainty workbench's model files and formulas (FORMATS.md §7) with the published examples.
triaxcal_add_test(NAME test_uncertainty_model SOURCES test_uncertainty_model.cpp
    LIBS triaxcal_engine nlohmann_json::nlohmann_json LABELS unit)
