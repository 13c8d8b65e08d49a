triaxcal_add_test(NAME test_plan SOURCES test_plan.cpp LIBS triaxcal_session LABELS unit)
triaxcal_add_test(NAME test_acquisition SOURCES test_acquisition.cpp LIBS triaxcal_session LABELS unit)
