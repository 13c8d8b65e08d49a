// Reading recorded signals (FORMATS.md §3): WAV through libsndfile, and CSV with a time column.
//
// WAV: IEEE float samples are volts; integer PCM is scaled by volts_full_scale (given next to
// the file in a run manifest) or, when none is given, left normalised to ±1 full scale and the
// result says so. CSV: a header line, then one row per sample: time in s, one column per channel;
// the sample rate comes from the time column, which must be uniformly spaced.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QByteArrayView>
#include <QString>

#include <optional>
#include <vector>

namespace triaxcal::rig {

struct SignalData {
    double sample_rate_hz = 0.0;
    std::vector<std::vector<double>> channels; ///< channels[c][n]
    std::vector<QString> channel_names;        ///< CSV header names; "channel N" for WAV
    bool in_volts = true; ///< false: integer PCM without volts_full_scale, values are ±1 FS
    QString source;       ///< the file it came from
};

struct SignalReadOptions {
    std::optional<double> volts_full_scale; ///< for integer PCM WAV files
};

/// Reads a WAV (by libsndfile, any format it knows) or a CSV file (by the .csv extension).
/// Errors name the file and, for CSV, the line and column, and say what was expected.
Result<SignalData> read_signal_file(const QString& path, const SignalReadOptions& options = {});

Result<SignalData> read_wav_file(const QString& path, const SignalReadOptions& options = {});
Result<SignalData> read_csv_file(const QString& path);

/// The CSV reader over the file's bytes (what read_csv_file does after reading them); `source`
/// names the file in messages. A pure function, so it can be fuzzed.
Result<SignalData> parse_csv_signal(QByteArrayView bytes, const QString& source);

/// Writes channels as a 64-bit IEEE-float WAV (volts), e.g. for exported runs and tests.
Result<bool> write_wav_file(const QString& path, double sample_rate_hz,
                            const std::vector<std::vector<double>>& channels);

} // namespace triaxcal::rig
