// The calibration of one frequency as a measurement model (METHOD.md §6): reference reading →
// a_ref, plane phasors and angles → axis accelerations A_p, MEMS outputs → the 3×3 sensitivity
// matrix S, with every quantity of the chain a named input. The same model function feeds the
// GUM framework (evaluate_gum) and Monte Carlo (run_monte_carlo), and each element of S carries
// its budget.
//
// Inputs, in the order of the input vector (angles and phases in degrees, amplitudes in the
// units of the measurement; inputs with zero uncertainty are constants and left out):
//   S_ref                    reference sensitivity, certificate value, normal, u = U_rel/k
//   daq_gain                 DAQ voltage ratio, 1, rectangular
//   per plane <id>:          alpha_<id> (tilt), X_amp_<id>, X_phase_<id>, Y_amp_<id>,
//                            Y_phase_<id>, Z_amp_<id>, Z_phase_<id> (spurious phasors, the
//                            amplitudes in m/s² at the characterisation's a_ref; Z = z − 1)
//   per position <pos>:      omega_<pos>, aref_fit_<pos> (a_ref as read, m/s²), thd_<pos>,
//                            mount_<pos> (when given), then per axis k ∈ {x, y, z}:
//                            o<k>_fit_<pos> (|o_k|, LSB), o<k>_phase_<pos>, o<k>_quant_<pos>
// Position names are "<plane>_r<rotation>" (e.g. "P35_r45"), or the position's own id; repeats
// of the same name get "_2", "_3", ….
//
//   a_p = aref_fit_p·(1 + thd_p)·(1 + mount_p) / ((S_ref/S_ref,cert)·daq_gain)
//   A_p = a_p·(R(α, ω)·P)ᵀ·(X, Y, 1 + Z)            (or the imeko2020 equations)
//   o_pk = (o_pk,fit + o_pk,quant)·e^{i·o_pk,phase}
//   S   = solve o_p = e^{iθ_p}·S·A_p               (METHOD.md §5)
// thd and mount are relative deviations of the ratio outputs/a_ref, applied to a_p (the same as
// the inverse factor on the position's outputs). Positions on one plane share that plane's
// inputs: the plane was characterised once, so its errors are common to all of them.
#pragma once

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/gum.hpp>
#include <triaxcal/engine/montecarlo.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/sensitivity.hpp>
#include <triaxcal/engine/types.hpp>

#include <Eigen/Core>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace triaxcal::engine {

/// A plane's phasors at the calibration frequency (from interpolate_plane) with their
/// uncertainties. Absent uncertainties take the BudgetDefaults.
struct PlaneAtFrequency {
    std::string id;        ///< e.g. "P35"
    double tilt_deg = 0.0; ///< α
    PlanePhasors phasors;  ///< relative to a_ref; z is the whole vertical motion (≈ 1)
    double a_ref_rms_characterisation = 10.0; ///< m/s², the level the plane was measured at
    std::optional<double> u_amplitude_ms2;    ///< standard u of each spurious amplitude, m/s²
    std::optional<double> u_phase_deg;        ///< standard u of each spurious phase
    std::optional<double> phase_dof;          ///< degrees of freedom of the phases (type A)
};

/// The plane at a calibration frequency, interpolated, with the characterisation's uncertainties.
Result<PlaneAtFrequency> plane_at_frequency(const PlaneCharacterisation& plane,
                                            double frequency_hz);

/// One position (plane, rotation) measured at the calibration frequency.
struct PositionMeasurement {
    std::string plane_id;
    double rotation_deg = 0.0;                          ///< ω
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); ///< signed axis permutation (frames.hpp)
    std::string id;               ///< optional name for the budget; default "<plane>_r<rotation>"
    double a_ref_rms = 10.0;      ///< measured reference acceleration, m/s² RMS
    double u_a_ref_fit_rel = 0.0; ///< relative standard u of a_ref from its sine fit
    double dof_fit = std::numeric_limits<double>::infinity(); ///< of every fit of this position
    double thd_ref_percent = 0.0;
    Vector3c outputs_rms; ///< o_k, RMS LSB, phases in the MEMS clock
    Eigen::Vector3d u_outputs_fit = Eigen::Vector3d::Zero();   ///< standard u of |o_k|, LSB
    Eigen::Vector3d u_phase_fit_rad = Eigen::Vector3d::Zero(); ///< standard u of arg o_k
    /// Standard u of |o_k| from quantisation, LSB: quantisation_u_rms().
    Eigen::Vector3d u_quantisation = Eigen::Vector3d::Zero();
    Eigen::Vector3d thd_outputs_percent = Eigen::Vector3d::Zero();
    std::optional<double> u_mounting_rel; ///< repeatability of the mounting, relative (type A)
    double mounting_dof = std::numeric_limits<double>::infinity();
};

/// Quantisation of a sampled signal after a sine fit over N samples: each sample carries a
/// rectangular error of ±lsb/2 (u = lsb/√12); the least-squares fit averages it to
/// u(A_peak) = (lsb/√12)·√(2/N), i.e. u(A_rms) = lsb/√(12·N) on the RMS amplitude.
double quantisation_u_rms(std::size_t samples, double lsb = 1.0);

/// How harmonic distortion enters the budget (relative rectangular half-width h on the ratio
/// outputs/a_ref, THD as a fraction, the larger of the reference's and the position's outputs').
enum class ThdModel {
    /// h = THD²/2: the sine fits return the fundamentals, which are orthogonal to the harmonics
    /// over the record, so distortion does not bias them; what remains is the difference between
    /// the fundamental and the total RMS (√(1 + THD²) − 1), i.e. how the result would differ had
    /// the reference been calibrated, or the DUT be used, on total RMS.
    rms_difference,
    /// h = THD: also covers a DUT nonlinearity moving the fundamental itself (a cubic term
    /// shifts it by up to three times its third harmonic), a conservative bound.
    fundamental_bound,
};

/// METHOD.md §6 defaults; all editable and stored with each calibration.
struct BudgetDefaults {
    double reference_sensitivity = 1.0;     ///< certificate S_ref (any unit; the model uses ratios)
    double reference_U_rel_percent = 0.3;   ///< certificate expanded uncertainty, %
    double reference_k = 2.0;               ///< certificate coverage factor
    double daq_gain_halfwidth_rel = 0.0005; ///< ±0.05 %, rectangular
    double tilt_halfwidth_deg = 0.1;        ///< rectangular
    double rotation_halfwidth_deg = 0.5;    ///< rectangular
    double spurious_amplitude_halfwidth_ms2 = 0.0025; ///< rectangular, when the plane has no u
    double spurious_phase_u_deg = 2.0;                ///< normal, when the plane has no u
    double spurious_phase_dof = 4.0;                  ///< five repeats
    ThdModel thd_model = ThdModel::rms_difference;
};

struct CalibrationPoint {
    double frequency_hz = 0.0;
    CorrectionModel model = CorrectionModel::rotation;
    std::vector<PlaneAtFrequency> planes;
    std::vector<PositionMeasurement> positions;
    BudgetDefaults budget;
};

/// One named input of the model with its GUM description and its distribution.
struct ModelInput {
    std::string name;
    double value = 0.0;
    double u = 0.0;
    double dof = std::numeric_limits<double>::infinity();
    Distribution distribution;
};

/// Options of the model evaluation.
struct CalibrationModelOptions {
    SolveOptions solve; ///< the nominal solve (degeneracy limit, iterations)
    /// Draw type A inputs with finite dof as scaled and shifted t (JCGM 101 §6.4.9.7: its
    /// standard deviation is √(ν/(ν−2)) times u) instead of normal with sd u (the default,
    /// which propagates the same u as the GUM framework and leaves ν to Welch-Satterthwaite).
    bool type_a_student_t = false;
    /// Per-evaluation solve: it stops when no e^{iθ_p} moves by more than this, S coming from the
    /// last phases. The GUM framework differentiates with steps of 1 % of u and needs the tight
    /// one; a Monte Carlo trial only needs S far below u: 10⁻⁵ takes two iterations on the
    /// typical plan and leaves S within 10⁻⁹ of the converged value (relative, < 10⁻⁶ u).
    double tolerance = 1e-13;
    double mc_tolerance = 1e-5;
    int max_iterations = 200;
    /// The block evaluations (block_function(), mc_block_function()) use AVX2 where the CPU has
    /// it: about twice as fast, and the same results bit for bit (no fused multiply-add).
    /// false: the baseline x86-64 code everywhere (to check that claim).
    bool wide_vectors = true;
};

/// The calibration of one frequency as a model function x → S (row-major Sxx, Sxy, …, Szz).
/// Built once; evaluate() allocates nothing (it works in scratch owned by the model), warm-starts
/// each solve from the nominal phases θ_p and turns precomputed nominal sines and cosines by the
/// small deviations of the angles. evaluate(), function() and mc_function() are not thread-safe
/// (the scratch is shared): one model per thread, and run_monte_carlo with threads = 1 on them.
/// The block functions are, and are what the Monte Carlo runs (several times faster).
class CalibrationModel {
public:
    /// Validates the point (errors name the plane, position or value to fix) and solves it once
    /// at the measured values.
    static Result<CalibrationModel> create(const CalibrationPoint& point,
                                           const CalibrationModelOptions& options = {});

    CalibrationModel(CalibrationModel&&) noexcept;
    CalibrationModel& operator=(CalibrationModel&&) noexcept;
    ~CalibrationModel();

    /// The inputs of evaluate() and function(), in order (the GUM framework's, one budget line
    /// each).
    const std::vector<ModelInput>& inputs() const;
    std::vector<GumInput> gum_inputs() const;
    std::vector<double> nominal_values() const;
    /// The inputs of mc_function(): the same except that an output's fit and quantisation
    /// errors (independent normals on the same amplitude) are drawn as one normal, "<fit>+quant"
    /// with u = √(u_fit² + u_quant²), the same distribution of their sum with fewer draws.
    /// Only use them with mc_function() (a mismatch returns NaN outputs).
    std::vector<McInput> mc_inputs() const;
    /// "Sxx", "Sxy", "Sxz", "Syx", …, "Szz".
    static std::span<const std::string> output_names();

    /// y (9) = S for the inputs x (one per inputs() entry).
    void evaluate(std::span<const double> x, std::span<double> y) const;
    /// evaluate() as a ModelFunction. It refers to this model's state (which stays put when
    /// the model is moved), so the model must outlive it.
    ModelFunction function() const;
    /// The model over mc_inputs(), with the Monte Carlo tolerance.
    ModelFunction mc_function() const;
    /// function() over blocks of trials (montecarlo.hpp), vectorised across trials: for each
    /// trial the S of function() to rounding (10⁻¹² relative). Unlike function() it shares no
    /// scratch, so it may be called from several threads at once; it does not set
    /// last_iterations().
    BlockModelFunction block_function() const;
    /// mc_function() over blocks of trials: what evaluate_calibration's Monte Carlo runs.
    BlockModelFunction mc_block_function() const;
    /// Iterations of the last evaluate()'s solve.
    int last_iterations() const;

    /// The nominal solution (at the measured values), its per-position observations and names.
    const SensitivitySolution& nominal_solution() const;
    const std::vector<PositionObservation>& nominal_observations() const;
    const std::vector<std::string>& position_names() const;

private:
    struct Impl;
    explicit CalibrationModel(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

struct CalibrationOptions {
    CalibrationModelOptions model;
    double coverage_probability = 0.9545;
    GumOptions gum; ///< its coverage_probability is replaced by the one above
    bool run_mc = true;
    std::size_t trials = 100'000;
    bool adaptive = false;      ///< JCGM 101 §7.9
    int significant_digits = 2; ///< adaptive MC and the §8 validation
    std::uint64_t seed = 1;
    const std::atomic<bool>* cancel = nullptr;
};

struct PositionResult {
    std::string name; ///< as in the budget, e.g. "P35_r45"
    std::string plane_id;
    double tilt_deg = 0.0;
    double rotation_deg = 0.0;
    double a_ref_rms = 0.0;               ///< as measured, m/s²
    Vector3c A_relative;                  ///< A_p / a_ref (per unit a_ref, phase vs a_ref)
    Eigen::Vector3d apparent_sensitivity; ///< |o_k| / |A_k|, LSB/(m/s²)
    double theta_rad = 0.0;               ///< MEMS clock phase vs the reference
};

struct CalibrationResult {
    double frequency_hz = 0.0;
    CorrectionModel model = CorrectionModel::rotation;
    double coverage_probability = 0.9545;
    Eigen::Matrix3d S;              ///< at the measured values, LSB/(m/s²)
    Eigen::Matrix3d u_S;            ///< GUM standard uncertainties
    Eigen::Matrix3d U_S;            ///< k·u
    Eigen::Matrix3d k_S;            ///< Student t at ν_eff
    Eigen::Matrix3d nu_eff;         ///< Welch-Satterthwaite
    std::vector<GumOutput> gum;     ///< 9, row-major, each with its budget
    Eigen::MatrixXd correlation;    ///< 9×9 of the elements (GUM)
    std::vector<ModelInput> inputs; ///< the model's inputs

    bool mc_run = false;
    std::vector<McOutput> mc; ///< 9, row-major (when run)
    Eigen::Matrix3d mc_u_S = Eigen::Matrix3d::Zero();
    std::size_t mc_trials = 0;
    bool mc_converged = true;
    std::array<GumValidation, 9> validation{}; ///< JCGM 101 §8 per element
    bool gum_validated = false;                ///< every element validated

    TransverseFigures transverse;
    std::vector<PositionResult> positions;
    double condition_number = 0.0;
    double residual_rms = 0.0;
};

/// Builds the model of the point, evaluates it with the GUM framework and, unless switched off,
/// by Monte Carlo with the GUM validated against it.
Result<CalibrationResult> evaluate_calibration(const CalibrationPoint& point,
                                               const CalibrationOptions& options = {});

} // namespace triaxcal::engine
