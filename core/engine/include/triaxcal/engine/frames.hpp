// Frames and signed projections (METHOD.md §2).
//
// Table frame T: z' vertical up (excitation axis), x' horizontal in the plane of the tilt,
// y' horizontal along the tilt axis. The MEMS frame M is R(α, ω) = R_y(α)·R_z(ω), whose columns
// are the MEMS axes written in T; a mounting may add a signed axis permutation P (e.g. a board
// mounted upside down), which multiplies R on the right.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/types.hpp>

#include <Eigen/Core>

#include <string>
#include <string_view>

namespace triaxcal::engine {

/// How the MEMS sits on the rig for one position.
struct Mounting {
    double tilt_deg = 0.0;     ///< α, the plane's tilt
    double rotation_deg = 0.0; ///< ω, rotation of the sensor about the plane normal
    /// Signed permutation P: column j is sensor axis j written in the nominal MEMS frame.
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

/// R(α, ω) = R_y(α)·R_z(ω) (angles in radians); columns are the MEMS axes in the table frame.
Eigen::Matrix3d rotation_matrix(double tilt_rad, double rotation_rad);

/// R(α, ω)·P for a mounting.
Eigen::Matrix3d mounting_matrix(const Mounting& mounting);

/// Parses a signed axis permutation such as "x,y,z" (identity) or "x,-y,-z" (upside down):
/// entry j names which nominal axis, with sign, sensor axis j lies along.
Result<Eigen::Matrix3d> parse_axis_permutation(std::string_view spec);

/// Formats a signed permutation back to the "x,-y,-z" form.
std::string format_axis_permutation(const Eigen::Matrix3d& axes);

/// Axis accelerations per unit vertical acceleration with no spurious motion: (R·P)ᵀ·(0,0,1).
/// Their magnitudes are the paper's eq. (1)-(3).
Eigen::Vector3d nominal_axis_accelerations(const Mounting& mounting);

} // namespace triaxcal::engine
