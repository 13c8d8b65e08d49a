// Common numeric types of the engine.
//
// Phasor convention used throughout the engine: a signal y(t) = √2·Re(P·e^{i2πft}) has the
// RMS phasor P. A phasor's argument is therefore a *cosine* phase; the sine phase that the
// CLI reports (FORMATS.md §1, `fit`) is arg P + 90°. Relative phases (MEMS vs reference, x'
// vs reference) are the same in both conventions.
#pragma once

#include <Eigen/Core>

#include <complex>
#include <numbers>

namespace triaxcal {

using Complex = std::complex<double>;
using Vector3c = Eigen::Matrix<Complex, 3, 1>;
using Matrix3c = Eigen::Matrix<Complex, 3, 3>;

constexpr double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

/// Standard acceleration of gravity (CGPM 1901), m/s², for LSB/g ↔ LSB/(m/s²).
constexpr double standard_gravity = 9.80665;

} // namespace triaxcal
