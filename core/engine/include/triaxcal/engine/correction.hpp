// Spurious-motion correction (METHOD.md §3) and interpolation of plane characterisations.
#pragma once

#include <triaxcal/engine/frames.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/types.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::engine {

/// Which equations turn plane phasors into axis accelerations.
enum class CorrectionModel {
    rotation,  ///< signed projection R(α, ω)ᵀ·A' (default, METHOD.md §3)
    imeko2020, ///< the paper's eq. (8)-(10) as printed, for reproducing published numbers
};

std::string_view to_string(CorrectionModel model);
Result<CorrectionModel> parse_correction_model(std::string_view text);

/// Plane phasors at one frequency, relative to a_ref, phase relative to the reference signal:
/// x and y are the spurious horizontal motions X, Y; z is the whole measured vertical motion
/// (≈ 1), so the spurious vertical phasor is Z = z − 1.
struct PlanePhasors {
    Complex x{0.0, 0.0};
    Complex y{0.0, 0.0};
    Complex z{1.0, 0.0};
};

/// Corrected axis accelerations per unit a_ref (complex, phase relative to a_ref) for a mounting.
/// rotation: components of (R·P)ᵀ·(X, Y, 1 + Z). imeko2020: eq. (8)-(10) literally (the complex
/// numbers whose moduli the paper's square roots compute), then the permutation P is applied.
Vector3c corrected_axis_accelerations(const Mounting& mounting, const PlanePhasors& plane,
                                      CorrectionModel model = CorrectionModel::rotation);

/// One characterised frequency of a plane (FORMATS.md §8).
struct PlanePoint {
    double frequency_hz = 0.0;
    PlanePhasors phasors;
    double u_amplitude_ms2 = 0.0025 / 1.7320508075688772; ///< standard u of each amplitude, m/s²
    double u_phase_deg = 2.0;                             ///< standard u of each phase
};

/// A plane's dated characterisation: phasors per frequency, measured at a_ref_rms.
struct PlaneCharacterisation {
    std::string id;        ///< e.g. "P35"
    double tilt_deg = 0.0; ///< α of the plane
    double a_ref_rms = 10.0;
    std::vector<PlanePoint> points; ///< any order; interpolation sorts a copy
};

/// Plane phasors at frequency f: exact at a characterised frequency, otherwise linear in
/// magnitude and in unwrapped phase between the two neighbours. Refuses (error naming the plane
/// and its range) to extrapolate outside the characterised range.
Result<PlanePoint> interpolate_plane(const PlaneCharacterisation& plane, double frequency_hz);

} // namespace triaxcal::engine
