// Exporting a stored session as a recorded run directory (FORMATS.md §2), so that `analyze` of
// the directory reproduces the session's result (`demo --export-run`), and so that a session can
// be handed to someone without the database.
//
// What is written (rig::write_run_directory):
//  - run.json: the device as dut (its scale, range and ODR as recorded with the points), the
//    reference sensor, the DAQ rate of the records, one plane per plane code with the
//    characterisation the session's positions used, and every attempt in measuring order
//    (position, sweep, attempt), accepted and rejected alike: §2 has no verdict, and analyze
//    judges every record again with its own limits. Attempts of one point follow each other, so
//    the importer numbers them as they were;
//  - reference.csv and planes/<code>.csv from the stored tables. The reference table is exact;
//    plane phasors are stored as complex numbers and written as amplitude and phase with 15
//    significant digits (rig/plane_table.hpp), which reproduce a table read from a file
//    exactly but a live characterisation only to ~1e-15 relative;
//  - per attempt, the reference signal as a 64-bit float WAV (volts, bit for bit) and the MEMS
//    record as its raw bytes (int16le or int32le).
// Refused, with the reason: a session without a reference calibration or points, a position
// with accepted points but no characterisation, an axis permutation other than x, y, z (§2 has
// no field for it), two characterisations of one plane, records whose DAQ rate, ODR, scale or
// range differ between points. Attempts whose records §2 cannot describe faithfully (missing
// samples, an early end, a DAQ overload flag: all reasons they were rejected) or that have no
// records are left out and listed in `skipped`.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <QString>

#include <cstdint>
#include <string>
#include <vector>

namespace triaxcal::session {

struct ExportResult {
    int points_written = 0;
    std::vector<std::string> skipped; ///< one line per attempt left out, with the reason
};

Result<ExportResult> export_run(store::Database& db, std::int64_t session_id, const QString& dir);

} // namespace triaxcal::session
