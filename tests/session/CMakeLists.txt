triaxcal_add_test(NAME test_plan SOURCES test_plan.cpp LIBS triaxcal_session LABELS unit)
triaxcal_add_test(NAME test_acquisition SOURCES test_acquisition.cpp LIBS triaxcal_session LABELS unit)
triaxcal_add_test(NAME test_auth SOURCES test_auth.cpp LIBS triaxcal_session LABELS unit)
triaxcal_add_test(NAME test_sequencer SOURCES test_sequencer.cpp LIBS triaxcal_session LABELS integration TIMEOUT 900)
# Evaluation side (issue 4): run directory import, session evaluation, the result file.
triaxcal_add_test(NAME test_run_import SOURCES test_run_import.cpp synthetic_run.hpp
    LIBS triaxcal_session LABELS unit)
triaxcal_add_test(NAME test_evaluation SOURCES test_evaluation.cpp sim_run.hpp synthetic_run.hpp
    LIBS triaxcal_session LABELS unit)
triaxcal_add_test(NAME test_result_json SOURCES test_result_json.cpp synthetic_run.hpp
    LIBS triaxcal_session LABELS unit)
# Review, signatures and certificates (issue 6).
triaxcal_add_test(NAME test_review SOURCES test_review.cpp certificate_lab.hpp synthetic_run.hpp
    LIBS triaxcal_session LABELS integration)
triaxcal_add_test(NAME test_certificate_issue SOURCES test_certificate_issue.cpp
    certificate_lab.hpp synthetic_run.hpp LIBS triaxcal_session LABELS integration)
target_compile_definitions(test_certificate_issue PRIVATE ${report_tools})
# The laboratory's budget defaults: who changes them, audited, copied by later sessions (§6).
triaxcal_add_test(NAME test_budget_defaults SOURCES test_budget_defaults.cpp
    LIBS triaxcal_session LABELS unit)
# The long tests start first (ctest -j orders by COST; a fresh clone has no cost data), so they
# overlap with the short ones instead of ending alone.
set_tests_properties(test_sequencer test_evaluation test_auth test_certificate_issue PROPERTIES COST 100)
