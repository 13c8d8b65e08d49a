// MEMS raw files (FORMATS.md §4): headerless, little-endian, interleaved x, y, z per sample, as
// int16le or int32le. The sample count is the file size / (3 × sample size); a remainder is an
// error. ODR and lsb_per_g are not in the file; they come from the run manifest.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace triaxcal::rig {

enum class MemsSampleFormat { int16le, int32le };

/// "int16le" / "int32le"; anything else is nullopt.
std::optional<MemsSampleFormat> parse_mems_sample_format(std::string_view name);
const char* to_string(MemsSampleFormat format);
std::size_t sample_size(MemsSampleFormat format); ///< bytes per axis value

struct MemsRawData {
    std::vector<std::int32_t> samples; ///< interleaved x, y, z, in LSB
    std::size_t sample_count() const { return samples.size() / 3; }
};

/// Decodes raw bytes; `source` names the file in error messages.
Result<MemsRawData> parse_mems_raw(QByteArrayView bytes, MemsSampleFormat format,
                                   const QString& source);
Result<MemsRawData> read_mems_raw(const QString& path, MemsSampleFormat format);

/// The file bytes of interleaved samples (a multiple of 3 values). int16le refuses values
/// outside the int16 range rather than wrapping them; the error names the sample and axis.
Result<QByteArray> encode_mems_raw(const std::vector<std::int32_t>& samples,
                                   MemsSampleFormat format);

/// encode_mems_raw written atomically (QSaveFile); errors name `path`.
Result<bool> write_mems_raw(const QString& path, const std::vector<std::int32_t>& samples,
                            MemsSampleFormat format);

} // namespace triaxcal::rig
