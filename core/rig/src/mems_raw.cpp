// MEMS raw files (FORMATS.md §4).
#include <triaxcal/rig/mems_raw.hpp>

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <limits>
#include <string>

namespace triaxcal::rig {

std::optional<MemsSampleFormat> parse_mems_sample_format(std::string_view name) {
    if (name == "int16le") {
        return MemsSampleFormat::int16le;
    }
    if (name == "int32le") {
        return MemsSampleFormat::int32le;
    }
    return std::nullopt;
}

const char* to_string(MemsSampleFormat format) {
    return format == MemsSampleFormat::int16le ? "int16le" : "int32le";
}

std::size_t sample_size(MemsSampleFormat format) {
    return format == MemsSampleFormat::int16le ? 2 : 4;
}

Result<MemsRawData> parse_mems_raw(QByteArrayView bytes, MemsSampleFormat format,
                                   const QString& source) {
    const std::size_t size = sample_size(format);
    const auto total = static_cast<std::size_t>(bytes.size());
    if (total % (3 * size) != 0) {
        return make_error(source.toStdString() + ": " + std::to_string(total) +
                          " bytes is not a whole number of " + to_string(format) +
                          " x, y, z samples (" + std::to_string(3 * size) +
                          " bytes each); the file is truncated or the format in the manifest "
                          "is wrong");
    }
    MemsRawData data;
    data.samples.resize(total / size);
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
    for (std::size_t i = 0; i < data.samples.size(); ++i, p += size) {
        if (format == MemsSampleFormat::int16le) {
            const auto u = static_cast<std::uint16_t>(p[0] | (p[1] << 8));
            data.samples[i] = static_cast<std::int16_t>(u);
        } else {
            const std::uint32_t u = std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) |
                                    (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
            data.samples[i] = static_cast<std::int32_t>(u);
        }
    }
    return data;
}

Result<MemsRawData> read_mems_raw(const QString& path, MemsSampleFormat format) {
    const QFileInfo info(path);
    if (!info.exists()) {
        return make_error(path.toStdString() + ": no such file (expected a MEMS raw file, " +
                          to_string(format) + ")");
    }
    if (info.isDir()) {
        return make_error(path.toStdString() + ": is a directory; expected a MEMS raw file");
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return make_error(path.toStdString() + ": cannot open the MEMS raw file (" +
                          file.errorString().toStdString() + ")");
    }
    const QByteArray bytes = file.readAll();
    return parse_mems_raw(bytes, format, path);
}

Result<QByteArray> encode_mems_raw(const std::vector<std::int32_t>& samples,
                                   MemsSampleFormat format) {
    if (samples.size() % 3 != 0) {
        return make_error(std::to_string(samples.size()) +
                          " values are not whole x, y, z samples (a multiple of 3)");
    }
    QByteArray bytes;
    bytes.reserve(static_cast<qsizetype>(samples.size() * sample_size(format)));
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const std::int32_t v = samples[i];
        if (format == MemsSampleFormat::int16le) {
            if (v < std::numeric_limits<std::int16_t>::min() ||
                v > std::numeric_limits<std::int16_t>::max()) {
                static constexpr const char* axes[] = {"x", "y", "z"};
                return make_error("value " + std::to_string(v) + " of sample " +
                                  std::to_string(i / 3) + " (" + axes[i % 3] +
                                  ") does not fit int16le (-32768 to 32767); write it as int32le");
            }
            const auto u = static_cast<std::uint16_t>(v);
            bytes.append(static_cast<char>(u & 0xFF));
            bytes.append(static_cast<char>(u >> 8));
        } else {
            const auto u = static_cast<std::uint32_t>(v);
            for (int b = 0; b < 4; ++b) {
                bytes.append(static_cast<char>((u >> (8 * b)) & 0xFF));
            }
        }
    }
    return bytes;
}

Result<bool> write_mems_raw(const QString& path, const std::vector<std::int32_t>& samples,
                            MemsSampleFormat format) {
    const auto bytes = encode_mems_raw(samples, format);
    if (!bytes) {
        return make_error(path.toStdString() + ": " + bytes.error().message);
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(*bytes) != bytes->size() || !file.commit()) {
        return make_error(path.toStdString() + ": cannot write the MEMS raw file (" +
                          file.errorString().toStdString() + ")");
    }
    return true;
}

} // namespace triaxcal::rig
