// Schema version 1 (docs/database.md explains each table). Released: never edit, add a step.
//
// Conventions: STRICT tables (a REAL column holds a number, never text); times are UTC ISO 8601
// with milliseconds ("…T…Z"), dates "YYYY-MM-DD"; *_json columns hold JSON checked by
// json_valid; SHA-256 hashes are 64 lowercase hex digits and refer to raw_records. Triggers make
// the records that must never change immutable; their names are listed in
// protective_triggers() so that check() notices one that was dropped.
#include "schema.hpp"

namespace triaxcal::store::detail {

namespace {

constexpr std::string_view v1[] = {
    // ------------------------------------------------------------------ laboratory and people
    R"sql(CREATE TABLE laboratory (
    id INTEGER PRIMARY KEY CHECK (id = 1),
    name TEXT NOT NULL CHECK (name <> ''),
    address TEXT NOT NULL DEFAULT '',
    accreditation TEXT NOT NULL DEFAULT '',
    contact TEXT NOT NULL DEFAULT '',
    updated_at TEXT NOT NULL
) STRICT)sql",

    R"sql(CREATE TABLE users (
    id INTEGER PRIMARY KEY,
    username TEXT NOT NULL UNIQUE COLLATE NOCASE CHECK (username <> ''),
    full_name TEXT NOT NULL DEFAULT '',
    role TEXT NOT NULL CHECK (role IN ('operator', 'metrologist', 'administrator')),
    active INTEGER NOT NULL DEFAULT 1 CHECK (active IN (0, 1)),
    password_hash TEXT,
    password_changed_at TEXT,
    failed_attempts INTEGER NOT NULL DEFAULT 0 CHECK (failed_attempts >= 0),
    locked_until TEXT,
    last_login_at TEXT,
    created_at TEXT NOT NULL
) STRICT)sql",
    R"sql(CREATE TRIGGER users_refuse_delete BEFORE DELETE ON users
BEGIN SELECT RAISE(ABORT, 'users are never deleted (the audit trail and signatures name them): deactivate the user instead'); END)sql",

    R"sql(CREATE TABLE customers (
    id INTEGER PRIMARY KEY,
    name TEXT NOT NULL CHECK (name <> ''),
    address TEXT NOT NULL DEFAULT '',
    contact TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL
) STRICT)sql",

    R"sql(CREATE TABLE devices (
    id INTEGER PRIMARY KEY,
    customer_id INTEGER REFERENCES customers(id),
    manufacturer TEXT NOT NULL,
    model TEXT NOT NULL CHECK (model <> ''),
    serial TEXT NOT NULL CHECK (serial <> ''),
    lsb_per_g REAL NOT NULL CHECK (lsb_per_g > 0),
    range_g REAL NOT NULL CHECK (range_g > 0),
    odr_hz REAL NOT NULL CHECK (odr_hz > 0),
    notes TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL,
    UNIQUE (manufacturer, model, serial)
) STRICT)sql",

    // ------------------------------------------------------------------ raw records
    R"sql(CREATE TABLE raw_records (
    sha256 TEXT PRIMARY KEY CHECK (length(sha256) = 64 AND sha256 NOT GLOB '*[^0-9a-f]*'),
    size_bytes INTEGER NOT NULL CHECK (size_bytes >= 0),
    format TEXT NOT NULL CHECK (format <> ''),
    meta_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(meta_json)),
    created_at TEXT NOT NULL
) STRICT, WITHOUT ROWID)sql",
    R"sql(CREATE TRIGGER raw_records_refuse_update BEFORE UPDATE ON raw_records
BEGIN SELECT RAISE(ABORT, 'raw records are written once and never changed'); END)sql",
    R"sql(CREATE TRIGGER raw_records_refuse_delete BEFORE DELETE ON raw_records
BEGIN SELECT RAISE(ABORT, 'raw records are written once and never deleted'); END)sql",

    // ------------------------------------------------------------------ reference sensors
    R"sql(CREATE TABLE reference_sensors (
    id INTEGER PRIMARY KEY,
    manufacturer TEXT NOT NULL DEFAULT '',
    model TEXT NOT NULL CHECK (model <> ''),
    serial TEXT NOT NULL CHECK (serial <> ''),
    active INTEGER NOT NULL DEFAULT 1 CHECK (active IN (0, 1)),
    created_at TEXT NOT NULL,
    UNIQUE (model, serial)
) STRICT)sql",

    R"sql(CREATE TABLE reference_calibrations (
    id INTEGER PRIMARY KEY,
    sensor_id INTEGER NOT NULL REFERENCES reference_sensors(id),
    certificate_number TEXT NOT NULL DEFAULT '',
    calibrated_by TEXT NOT NULL DEFAULT '',
    calibrated_on TEXT NOT NULL CHECK (date(calibrated_on) IS calibrated_on),
    due_on TEXT NOT NULL CHECK (date(due_on) IS due_on AND due_on >= calibrated_on),
    status TEXT NOT NULL DEFAULT 'valid' CHECK (status IN ('valid', 'withdrawn')),
    withdrawn_reason TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL
) STRICT)sql",
    R"sql(CREATE INDEX reference_calibrations_by_sensor
    ON reference_calibrations(sensor_id, calibrated_on))sql",
    R"sql(CREATE TRIGGER reference_calibrations_only_withdraw BEFORE UPDATE ON reference_calibrations
WHEN NOT (OLD.status = 'valid' AND NEW.status = 'withdrawn' AND NEW.withdrawn_reason <> ''
          AND NEW.id IS OLD.id AND NEW.sensor_id IS OLD.sensor_id
          AND NEW.certificate_number IS OLD.certificate_number
          AND NEW.calibrated_by IS OLD.calibrated_by AND NEW.calibrated_on IS OLD.calibrated_on
          AND NEW.due_on IS OLD.due_on AND NEW.created_at IS OLD.created_at)
BEGIN SELECT RAISE(ABORT, 'a reference calibration is never changed: withdraw it (with a reason) and enter the corrected one'); END)sql",
    R"sql(CREATE TRIGGER reference_calibrations_refuse_delete BEFORE DELETE ON reference_calibrations
BEGIN SELECT RAISE(ABORT, 'a reference calibration is never deleted: withdraw it instead'); END)sql",

    R"sql(CREATE TABLE reference_calibration_points (
    calibration_id INTEGER NOT NULL REFERENCES reference_calibrations(id),
    frequency_hz REAL NOT NULL CHECK (frequency_hz > 0),
    sensitivity_v_per_ms2 REAL NOT NULL CHECK (sensitivity_v_per_ms2 > 0),
    phase_deg REAL NOT NULL,
    U_rel_percent REAL NOT NULL CHECK (U_rel_percent >= 0),
    k REAL NOT NULL CHECK (k > 0),
    PRIMARY KEY (calibration_id, frequency_hz)
) STRICT, WITHOUT ROWID)sql",
    R"sql(CREATE TRIGGER reference_calibration_points_refuse_update
BEFORE UPDATE ON reference_calibration_points
BEGIN SELECT RAISE(ABORT, 'the table of a reference calibration is never changed'); END)sql",
    R"sql(CREATE TRIGGER reference_calibration_points_refuse_delete
BEFORE DELETE ON reference_calibration_points
BEGIN SELECT RAISE(ABORT, 'the table of a reference calibration is never deleted'); END)sql",

    // ------------------------------------------------------------------ planes
    R"sql(CREATE TABLE planes (
    id INTEGER PRIMARY KEY,
    code TEXT NOT NULL UNIQUE CHECK (code <> ''),
    tilt_deg REAL NOT NULL CHECK (tilt_deg >= 0 AND tilt_deg <= 90),
    description TEXT NOT NULL DEFAULT '',
    active INTEGER NOT NULL DEFAULT 1 CHECK (active IN (0, 1)),
    created_at TEXT NOT NULL
) STRICT)sql",

    R"sql(CREATE TABLE plane_characterisations (
    id INTEGER PRIMARY KEY,
    plane_id INTEGER NOT NULL REFERENCES planes(id),
    measured_at TEXT NOT NULL CHECK (measured_at <> ''),
    a_ref_rms REAL NOT NULL CHECK (a_ref_rms > 0),
    operator_id INTEGER REFERENCES users(id),
    notes TEXT NOT NULL DEFAULT '',
    status TEXT NOT NULL DEFAULT 'valid' CHECK (status IN ('valid', 'withdrawn')),
    withdrawn_reason TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL
) STRICT)sql",
    R"sql(CREATE INDEX plane_characterisations_by_plane
    ON plane_characterisations(plane_id, measured_at))sql",
    R"sql(CREATE TRIGGER plane_characterisations_only_withdraw BEFORE UPDATE ON plane_characterisations
WHEN NOT (OLD.status = 'valid' AND NEW.status = 'withdrawn' AND NEW.withdrawn_reason <> ''
          AND NEW.id IS OLD.id AND NEW.plane_id IS OLD.plane_id
          AND NEW.measured_at IS OLD.measured_at AND NEW.a_ref_rms IS OLD.a_ref_rms
          AND NEW.operator_id IS OLD.operator_id AND NEW.notes IS OLD.notes
          AND NEW.created_at IS OLD.created_at)
BEGIN SELECT RAISE(ABORT, 'a plane characterisation is never changed: withdraw it (with a reason) and measure the plane again'); END)sql",
    R"sql(CREATE TRIGGER plane_characterisations_refuse_delete BEFORE DELETE ON plane_characterisations
BEGIN SELECT RAISE(ABORT, 'a plane characterisation is never deleted: withdraw it instead'); END)sql",

    // Phasors relative to a_ref as complex numbers (exact round trip of engine::PlanePhasors).
    R"sql(CREATE TABLE plane_characterisation_points (
    characterisation_id INTEGER NOT NULL REFERENCES plane_characterisations(id),
    frequency_hz REAL NOT NULL CHECK (frequency_hz > 0),
    x_re REAL NOT NULL, x_im REAL NOT NULL,
    y_re REAL NOT NULL, y_im REAL NOT NULL,
    z_re REAL NOT NULL, z_im REAL NOT NULL,
    u_amplitude_ms2 REAL NOT NULL CHECK (u_amplitude_ms2 >= 0),
    u_phase_deg REAL NOT NULL CHECK (u_phase_deg >= 0),
    x_raw_sha256 TEXT REFERENCES raw_records(sha256),
    y_raw_sha256 TEXT REFERENCES raw_records(sha256),
    z_raw_sha256 TEXT REFERENCES raw_records(sha256),
    PRIMARY KEY (characterisation_id, frequency_hz)
) STRICT, WITHOUT ROWID)sql",
    R"sql(CREATE TRIGGER plane_characterisation_points_refuse_update
BEFORE UPDATE ON plane_characterisation_points
BEGIN SELECT RAISE(ABORT, 'a plane characterisation is never changed'); END)sql",
    R"sql(CREATE TRIGGER plane_characterisation_points_refuse_delete
BEFORE DELETE ON plane_characterisation_points
BEGIN SELECT RAISE(ABORT, 'a plane characterisation is never deleted'); END)sql",

    // ------------------------------------------------------------------ calibration sessions
    R"sql(CREATE TABLE sessions (
    id INTEGER PRIMARY KEY,
    uuid TEXT NOT NULL UNIQUE CHECK (uuid <> ''),
    device_id INTEGER NOT NULL REFERENCES devices(id),
    customer_id INTEGER REFERENCES customers(id),
    reference_calibration_id INTEGER REFERENCES reference_calibrations(id),
    operator_id INTEGER NOT NULL REFERENCES users(id),
    state TEXT NOT NULL
        CHECK (state IN ('planned', 'running', 'paused', 'completed', 'aborted', 'failed')),
    state_reason TEXT NOT NULL DEFAULT '',
    model TEXT NOT NULL CHECK (model IN ('rotation', 'imeko2020')),
    seed INTEGER NOT NULL,
    max_attempts INTEGER NOT NULL DEFAULT 3 CHECK (max_attempts >= 1),
    plan_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(plan_json)),
    rig_config_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(rig_config_json)),
    budget_defaults_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(budget_defaults_json)),
    created_at TEXT NOT NULL,
    started_at TEXT,
    finished_at TEXT
) STRICT)sql",
    R"sql(CREATE INDEX sessions_by_state ON sessions(state, created_at))sql",
    R"sql(CREATE TRIGGER sessions_refuse_delete BEFORE DELETE ON sessions
BEGIN SELECT RAISE(ABORT, 'a calibration session is never deleted: abort it instead'); END)sql",

    // The planned frequencies, in sweep order; points and results refer to them.
    R"sql(CREATE TABLE session_frequencies (
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    order_index INTEGER NOT NULL CHECK (order_index >= 0),
    frequency_hz REAL NOT NULL CHECK (frequency_hz > 0),
    PRIMARY KEY (session_id, order_index),
    UNIQUE (session_id, frequency_hz)
) STRICT, WITHOUT ROWID)sql",
    R"sql(CREATE TRIGGER session_frequencies_refuse_update BEFORE UPDATE ON session_frequencies
BEGIN SELECT RAISE(ABORT, 'the planned frequencies of a session are never changed'); END)sql",
    R"sql(CREATE TRIGGER session_frequencies_refuse_delete BEFORE DELETE ON session_frequencies
BEGIN SELECT RAISE(ABORT, 'the planned frequencies of a session are never deleted'); END)sql",

    R"sql(CREATE TABLE positions (
    id INTEGER PRIMARY KEY,
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    order_index INTEGER NOT NULL CHECK (order_index >= 0),
    plane_id INTEGER NOT NULL REFERENCES planes(id),
    characterisation_id INTEGER REFERENCES plane_characterisations(id),
    rotation_deg REAL NOT NULL,
    axes TEXT NOT NULL DEFAULT 'x,y,z',
    UNIQUE (session_id, order_index),
    UNIQUE (id, session_id)
) STRICT)sql",
    R"sql(CREATE TRIGGER positions_only_set_characterisation BEFORE UPDATE ON positions
WHEN NOT (OLD.characterisation_id IS NULL AND NEW.characterisation_id IS NOT NULL
          AND NEW.id IS OLD.id AND NEW.session_id IS OLD.session_id
          AND NEW.order_index IS OLD.order_index AND NEW.plane_id IS OLD.plane_id
          AND NEW.rotation_deg IS OLD.rotation_deg AND NEW.axes IS OLD.axes)
BEGIN SELECT RAISE(ABORT, 'a planned position is never changed (only its plane characterisation is set, once)'); END)sql",
    R"sql(CREATE TRIGGER positions_refuse_delete BEFORE DELETE ON positions
BEGIN SELECT RAISE(ABORT, 'a planned position is never deleted'); END)sql",

    // One row per measurement attempt. (session, position, frequency, attempt) is unique and at
    // most one attempt per (session, position, frequency) is accepted: a point cannot be
    // measured twice, whatever the sequencer does after a crash.
    R"sql(CREATE TABLE points (
    id INTEGER PRIMARY KEY,
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    position_id INTEGER NOT NULL,
    frequency_hz REAL NOT NULL,
    attempt INTEGER NOT NULL CHECK (attempt >= 1),
    status TEXT NOT NULL CHECK (status IN ('accepted', 'rejected')),
    reject_reason TEXT NOT NULL DEFAULT '' CHECK (status = 'accepted' OR reject_reason <> ''),
    a_ref_rms REAL,
    odr_hz_measured REAL,
    thd_ref_percent REAL,
    measurement_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(measurement_json)),
    quality_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(quality_json)),
    extra_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(extra_json)),
    reference_sha256 TEXT REFERENCES raw_records(sha256),
    mems_sha256 TEXT REFERENCES raw_records(sha256),
    committed_at TEXT NOT NULL,
    UNIQUE (session_id, position_id, frequency_hz, attempt),
    FOREIGN KEY (position_id, session_id) REFERENCES positions(id, session_id),
    FOREIGN KEY (session_id, frequency_hz) REFERENCES session_frequencies(session_id, frequency_hz),
    CHECK (status = 'rejected' OR (reference_sha256 IS NOT NULL AND mems_sha256 IS NOT NULL
                                   AND a_ref_rms IS NOT NULL))
) STRICT)sql",
    R"sql(CREATE UNIQUE INDEX points_one_accepted
    ON points(session_id, position_id, frequency_hz) WHERE status = 'accepted')sql",
    R"sql(CREATE TRIGGER points_only_reject BEFORE UPDATE ON points
WHEN NOT (OLD.status = 'accepted' AND NEW.status = 'rejected' AND NEW.reject_reason <> ''
          AND NEW.id IS OLD.id AND NEW.session_id IS OLD.session_id
          AND NEW.position_id IS OLD.position_id AND NEW.frequency_hz IS OLD.frequency_hz
          AND NEW.attempt IS OLD.attempt AND NEW.a_ref_rms IS OLD.a_ref_rms
          AND NEW.odr_hz_measured IS OLD.odr_hz_measured
          AND NEW.thd_ref_percent IS OLD.thd_ref_percent
          AND NEW.measurement_json IS OLD.measurement_json
          AND NEW.quality_json IS OLD.quality_json AND NEW.extra_json IS OLD.extra_json
          AND NEW.reference_sha256 IS OLD.reference_sha256
          AND NEW.mems_sha256 IS OLD.mems_sha256 AND NEW.committed_at IS OLD.committed_at)
BEGIN SELECT RAISE(ABORT, 'a measured point is never changed (an accepted point may only be rejected, with a reason)'); END)sql",
    R"sql(CREATE TRIGGER points_refuse_delete BEFORE DELETE ON points
BEGIN SELECT RAISE(ABORT, 'a measured point is never deleted'); END)sql",

    // ------------------------------------------------------------------ results
    // One row per (session, revision, frequency). A new evaluation replaces the latest revision
    // while no certificate refers to it, and starts a new revision once one does.
    R"sql(CREATE TABLE results (
    id INTEGER PRIMARY KEY,
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    revision INTEGER NOT NULL CHECK (revision >= 1),
    frequency_hz REAL NOT NULL,
    S_json TEXT NOT NULL CHECK (json_valid(S_json)),
    u_S_json TEXT NOT NULL CHECK (json_valid(u_S_json)),
    expanded_U_S_json TEXT NOT NULL CHECK (json_valid(expanded_U_S_json)),
    k REAL NOT NULL CHECK (k > 0),
    coverage_probability REAL NOT NULL CHECK (coverage_probability > 0 AND coverage_probability < 1),
    mc_u_S_json TEXT CHECK (mc_u_S_json IS NULL OR json_valid(mc_u_S_json)),
    mc_trials INTEGER NOT NULL DEFAULT 0 CHECK (mc_trials >= 0),
    gum_validated INTEGER NOT NULL DEFAULT 0 CHECK (gum_validated IN (0, 1)),
    positions_used INTEGER NOT NULL CHECK (positions_used >= 0),
    condition_number REAL NOT NULL,
    budget_json TEXT NOT NULL DEFAULT '[]' CHECK (json_valid(budget_json)),
    detail_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(detail_json)),
    computed_at TEXT NOT NULL,
    UNIQUE (session_id, revision, frequency_hz),
    FOREIGN KEY (session_id, frequency_hz) REFERENCES session_frequencies(session_id, frequency_hz)
) STRICT)sql",
    // ------------------------------------------------------------------ certificates, signatures
    R"sql(CREATE TABLE certificates (
    id INTEGER PRIMARY KEY,
    number TEXT NOT NULL UNIQUE CHECK (number <> ''),
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    result_revision INTEGER NOT NULL CHECK (result_revision >= 1),
    status TEXT NOT NULL CHECK (status IN ('draft', 'issued', 'superseded')),
    supersedes_id INTEGER UNIQUE REFERENCES certificates(id),
    reissue_reason TEXT NOT NULL DEFAULT '',
    pdf_sha256 TEXT CHECK (pdf_sha256 IS NULL OR length(pdf_sha256) = 64),
    xml_sha256 TEXT CHECK (xml_sha256 IS NULL OR length(xml_sha256) = 64),
    issued_at TEXT,
    issued_by INTEGER REFERENCES users(id),
    created_at TEXT NOT NULL,
    CHECK (status = 'draft' OR (issued_at IS NOT NULL AND issued_by IS NOT NULL)),
    CHECK (supersedes_id IS NULL OR reissue_reason <> '')
) STRICT)sql",
    R"sql(CREATE INDEX certificates_by_session ON certificates(session_id))sql",
    R"sql(CREATE TRIGGER certificates_born_draft BEFORE INSERT ON certificates
WHEN NEW.status <> 'draft'
BEGIN SELECT RAISE(ABORT, 'a certificate is created as a draft and then issued'); END)sql",
    R"sql(CREATE TRIGGER certificates_issued_immutable BEFORE UPDATE ON certificates
WHEN OLD.status <> 'draft' AND NOT (
          OLD.status = 'issued' AND NEW.status = 'superseded'
          AND NEW.id IS OLD.id AND NEW.number IS OLD.number AND NEW.session_id IS OLD.session_id
          AND NEW.result_revision IS OLD.result_revision
          AND NEW.supersedes_id IS OLD.supersedes_id AND NEW.reissue_reason IS OLD.reissue_reason
          AND NEW.pdf_sha256 IS OLD.pdf_sha256 AND NEW.xml_sha256 IS OLD.xml_sha256
          AND NEW.issued_at IS OLD.issued_at AND NEW.issued_by IS OLD.issued_by
          AND NEW.created_at IS OLD.created_at)
BEGIN SELECT RAISE(ABORT, 'an issued certificate is never changed: a correction is a new certificate that supersedes it'); END)sql",
    R"sql(CREATE TRIGGER certificates_superseded_by_successor BEFORE UPDATE ON certificates
WHEN NEW.status = 'superseded' AND OLD.status <> 'superseded' AND NOT EXISTS (
          SELECT 1 FROM certificates c WHERE c.supersedes_id = OLD.id AND c.status = 'issued')
BEGIN SELECT RAISE(ABORT, 'a certificate is superseded only by issuing the certificate that supersedes it'); END)sql",
    R"sql(CREATE TRIGGER certificates_supersede_issued_only BEFORE UPDATE ON certificates
WHEN NEW.status = 'issued' AND OLD.status = 'draft' AND NEW.supersedes_id IS NOT NULL
     AND (SELECT status FROM certificates WHERE id = NEW.supersedes_id) IS NOT 'issued'
BEGIN SELECT RAISE(ABORT, 'a certificate can only supersede an issued certificate'); END)sql",
    R"sql(CREATE TRIGGER certificates_refuse_delete_issued BEFORE DELETE ON certificates
WHEN OLD.status <> 'draft'
BEGIN SELECT RAISE(ABORT, 'an issued certificate is never deleted'); END)sql",

    // Results are frozen once a certificate that is not a draft refers to their revision.
    R"sql(CREATE TRIGGER results_frozen_by_certificate_update BEFORE UPDATE ON results
WHEN EXISTS (SELECT 1 FROM certificates c WHERE c.session_id = OLD.session_id
             AND c.result_revision = OLD.revision AND c.status <> 'draft')
BEGIN SELECT RAISE(ABORT, 'these results are on an issued certificate and cannot change: evaluate again to make a new revision'); END)sql",
    R"sql(CREATE TRIGGER results_frozen_by_certificate_delete BEFORE DELETE ON results
WHEN EXISTS (SELECT 1 FROM certificates c WHERE c.session_id = OLD.session_id
             AND c.result_revision = OLD.revision AND c.status <> 'draft')
BEGIN SELECT RAISE(ABORT, 'these results are on an issued certificate and cannot be deleted'); END)sql",

    // Electronic signatures: printed name, role, date/time and meaning, bound to what was
    // signed by content_sha256; append-only.
    R"sql(CREATE TABLE signatures (
    id INTEGER PRIMARY KEY,
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    signer_id INTEGER NOT NULL REFERENCES users(id),
    signer_name TEXT NOT NULL CHECK (signer_name <> ''),
    signer_role TEXT NOT NULL CHECK (signer_role IN ('operator', 'metrologist', 'administrator')),
    meaning TEXT NOT NULL CHECK (meaning IN ('performed', 'reviewed', 'approved')),
    signed_at TEXT NOT NULL,
    content_sha256 TEXT NOT NULL DEFAULT '',
    comment TEXT NOT NULL DEFAULT ''
) STRICT)sql",
    R"sql(CREATE INDEX signatures_by_session ON signatures(session_id, signed_at))sql",
    R"sql(CREATE TRIGGER signatures_refuse_update BEFORE UPDATE ON signatures
BEGIN SELECT RAISE(ABORT, 'an electronic signature is never changed'); END)sql",
    R"sql(CREATE TRIGGER signatures_refuse_delete BEFORE DELETE ON signatures
BEGIN SELECT RAISE(ABORT, 'an electronic signature is never deleted'); END)sql",

    // ------------------------------------------------------------------ settings
    // Laboratory-wide settings as JSON by key (e.g. "budget_defaults"); changes are audited.
    R"sql(CREATE TABLE settings (
    key TEXT PRIMARY KEY CHECK (key <> ''),
    value_json TEXT NOT NULL CHECK (json_valid(value_json)),
    updated_at TEXT NOT NULL
) STRICT)sql",

    // ------------------------------------------------------------------ audit trail
    R"sql(CREATE TABLE audit (
    id INTEGER PRIMARY KEY,
    at TEXT NOT NULL CHECK (at GLOB '[0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]T*Z'),
    user_id INTEGER,
    user_name TEXT NOT NULL CHECK (user_name <> ''),
    action TEXT NOT NULL CHECK (action <> ''),
    table_name TEXT NOT NULL,
    row_id INTEGER,
    old_value TEXT CHECK (old_value IS NULL OR json_valid(old_value)),
    new_value TEXT CHECK (new_value IS NULL OR json_valid(new_value)),
    reason TEXT NOT NULL CHECK (reason <> ''),
    prev_hash TEXT NOT NULL CHECK (length(prev_hash) = 64),
    hash TEXT NOT NULL UNIQUE CHECK (length(hash) = 64)
) STRICT)sql",
    R"sql(CREATE INDEX audit_by_row ON audit(table_name, row_id))sql",
    R"sql(CREATE TRIGGER audit_refuse_update BEFORE UPDATE ON audit
BEGIN SELECT RAISE(ABORT, 'the audit trail is append-only: its rows are never changed'); END)sql",
    R"sql(CREATE TRIGGER audit_refuse_delete BEFORE DELETE ON audit
BEGIN SELECT RAISE(ABORT, 'the audit trail is append-only: its rows are never deleted'); END)sql",
};

constexpr std::string_view v1_triggers[] = {
    "users_refuse_delete",
    "raw_records_refuse_update",
    "raw_records_refuse_delete",
    "reference_calibrations_only_withdraw",
    "reference_calibrations_refuse_delete",
    "reference_calibration_points_refuse_update",
    "reference_calibration_points_refuse_delete",
    "plane_characterisations_only_withdraw",
    "plane_characterisations_refuse_delete",
    "plane_characterisation_points_refuse_update",
    "plane_characterisation_points_refuse_delete",
    "sessions_refuse_delete",
    "session_frequencies_refuse_update",
    "session_frequencies_refuse_delete",
    "positions_only_set_characterisation",
    "positions_refuse_delete",
    "points_only_reject",
    "points_refuse_delete",
    "results_frozen_by_certificate_update",
    "results_frozen_by_certificate_delete",
    "certificates_born_draft",
    "certificates_issued_immutable",
    "certificates_superseded_by_successor",
    "certificates_supersede_issued_only",
    "certificates_refuse_delete_issued",
    "signatures_refuse_update",
    "signatures_refuse_delete",
    "audit_refuse_update",
    "audit_refuse_delete",
};

} // namespace

std::span<const std::string_view> schema_v1_statements() {
    return v1;
}
std::span<const std::string_view> schema_v1_triggers() {
    return v1_triggers;
}

} // namespace triaxcal::store::detail
