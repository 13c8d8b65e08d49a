// A time-domain vector simulation of the rig, the independent reference for the projection
// model (METHOD.md §2-§3; STYLE.md "a time-domain vector simulation for the projection model").
//
// It shares no code with the engine: the sensor's axes are built from the physical description
// (tilt the plane about y' by α, then turn the sensor about the plane's normal by ω, Rodrigues'
// formula written out here), the table motion is sampled as three sine waves, each sample is
// projected on the sensor axes, and each axis is fitted by its own least-squares sine fit.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <vector>

namespace triaxcal::test::sim {

using cplx = std::complex<double>;

/// Sensor axis j lies along sign·e_index of the sensor's nominal frame on the plane.
struct SignedAxis {
    int index = 0;
    double sign = 1.0;
};

struct Placement {
    double tilt_rad = 0.0;     ///< plane tilt α about the table's y' axis
    double rotation_rad = 0.0; ///< sensor turned by ω about the plane's normal
    std::array<SignedAxis, 3> axes{SignedAxis{0, 1.0}, SignedAxis{1, 1.0}, SignedAxis{2, 1.0}};
};

/// Rotation by `angle` about the unit vector `k` (Rodrigues): v cosθ + (k×v) sinθ + k(k·v)(1−cosθ).
inline Eigen::Vector3d rodrigues(const Eigen::Vector3d& k, double angle, const Eigen::Vector3d& v) {
    return v * std::cos(angle) + k.cross(v) * std::sin(angle) +
           k * (k.dot(v) * (1.0 - std::cos(angle)));
}

/// The sensor's three axes written in the table frame (x' tilt direction, y' tilt axis, z' up).
inline std::array<Eigen::Vector3d, 3> sensor_axes(const Placement& p) {
    const Eigen::Vector3d tilt_axis(0.0, 1.0, 0.0);
    const std::array<Eigen::Vector3d, 3> table{Eigen::Vector3d(1.0, 0.0, 0.0),
                                               Eigen::Vector3d(0.0, 1.0, 0.0),
                                               Eigen::Vector3d(0.0, 0.0, 1.0)};
    // Tilting the plane carries the table axes with it; its normal is the tilted z'.
    std::array<Eigen::Vector3d, 3> on_plane;
    for (std::size_t i = 0; i < 3; ++i) {
        on_plane[i] = rodrigues(tilt_axis, p.tilt_rad, table[i]);
    }
    const Eigen::Vector3d normal = on_plane[2];
    std::array<Eigen::Vector3d, 3> nominal;
    for (std::size_t i = 0; i < 3; ++i) {
        nominal[i] = rodrigues(normal, p.rotation_rad, on_plane[i]);
    }
    std::array<Eigen::Vector3d, 3> out;
    for (std::size_t j = 0; j < 3; ++j) {
        out[j] = p.axes[j].sign * nominal[static_cast<std::size_t>(p.axes[j].index)];
    }
    return out;
}

/// Samples of the three sensor axes for the table motion a'(t) = √2·Re(A'·e^{i2πft}),
/// t = n/fs, n = 0..count−1.
inline std::array<std::vector<double>, 3> simulate(const Placement& p,
                                                   const std::array<cplx, 3>& table_phasor,
                                                   double f, double fs, std::size_t count) {
    const std::array<Eigen::Vector3d, 3> axes = sensor_axes(p);
    std::array<std::vector<double>, 3> out;
    for (auto& v : out) {
        v.resize(count);
    }
    for (std::size_t n = 0; n < count; ++n) {
        const double phase = 2.0 * std::numbers::pi * f * static_cast<double>(n) / fs;
        const cplx carrier(std::cos(phase), std::sin(phase));
        Eigen::Vector3d a;
        for (int i = 0; i < 3; ++i) {
            a(i) = std::sqrt(2.0) * (table_phasor[static_cast<std::size_t>(i)] * carrier).real();
        }
        for (std::size_t j = 0; j < 3; ++j) {
            out[j][n] = axes[j].dot(a);
        }
    }
    return out;
}

/// Least-squares fit y ≈ a cos(2πft) + b sin(2πft) + c; returns the RMS phasor P with
/// y = √2·Re(P·e^{i2πft}) + c, i.e. P = (a − ib)/√2.
inline cplx fit_rms_phasor(const std::vector<double>& y, double f, double fs) {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t n = 0; n < y.size(); ++n) {
        const double phase = 2.0 * std::numbers::pi * f * static_cast<double>(n) / fs;
        const Eigen::Vector3d basis(std::cos(phase), std::sin(phase), 1.0);
        normal.noalias() += basis * basis.transpose();
        rhs += basis * y[n];
    }
    const Eigen::Vector3d abc = normal.partialPivLu().solve(rhs);
    return cplx(abc(0), -abc(1)) / std::sqrt(2.0);
}

} // namespace triaxcal::test::sim
