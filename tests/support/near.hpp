// Tolerance checks for Qt Test that print the values, the difference and the tolerance on
// failure (in the spirit of manif's isEigenMatrixNear).
#pragma once

#include <QTest>

#include <Eigen/Core>

#include <cmath>
#include <complex>
#include <sstream>
#include <string>

namespace triaxcal::test {

inline std::string describe_near(double actual, double expected, double tolerance, bool relative) {
    std::ostringstream os;
    os.precision(17);
    os << "actual " << actual << ", expected " << expected << ", difference "
       << (actual - expected) << (relative ? ", relative tolerance " : ", absolute tolerance ")
       << tolerance;
    return os.str();
}

inline bool near_abs(double actual, double expected, double tolerance) {
    return std::isfinite(actual) && std::abs(actual - expected) <= tolerance;
}

inline bool near_rel(double actual, double expected, double tolerance) {
    return std::isfinite(actual) &&
           std::abs(actual - expected) <= tolerance * std::max(std::abs(expected), 1e-300);
}

template <class A, class B> std::string describe_matrix(const A& actual, const B& expected, double tol) {
    std::ostringstream os;
    os.precision(15);
    os << "\nactual:\n" << actual << "\nexpected:\n" << expected << "\nmax |difference| "
       << (actual - expected).cwiseAbs().maxCoeff() << ", tolerance " << tol;
    return os.str();
}

} // namespace triaxcal::test

/// |actual − expected| ≤ tol
#define TC_COMPARE_ABS(actual, expected, tol)                                                      \
    do {                                                                                           \
        const double tc_a_ = (actual), tc_e_ = (expected), tc_t_ = (tol);                          \
        QVERIFY2(::triaxcal::test::near_abs(tc_a_, tc_e_, tc_t_),                                  \
                 ::triaxcal::test::describe_near(tc_a_, tc_e_, tc_t_, false).c_str());             \
    } while (false)

/// |actual − expected| ≤ tol·|expected|
#define TC_COMPARE_REL(actual, expected, tol)                                                      \
    do {                                                                                           \
        const double tc_a_ = (actual), tc_e_ = (expected), tc_t_ = (tol);                          \
        QVERIFY2(::triaxcal::test::near_rel(tc_a_, tc_e_, tc_t_),                                  \
                 ::triaxcal::test::describe_near(tc_a_, tc_e_, tc_t_, true).c_str());              \
    } while (false)

/// max |actual − expected| ≤ tol elementwise (Eigen matrices or vectors)
#define TC_COMPARE_MATRIX(actual, expected, tol)                                                   \
    do {                                                                                           \
        const auto& tc_a_ = (actual);                                                              \
        const auto& tc_e_ = (expected);                                                            \
        const double tc_t_ = (tol);                                                                \
        QVERIFY2(((tc_a_ - tc_e_).cwiseAbs().maxCoeff() <= tc_t_),                                 \
                 ::triaxcal::test::describe_matrix(tc_a_, tc_e_, tc_t_).c_str());                  \
    } while (false)
