#include <triaxcal/rig/signal_file.hpp>

#include <QFile>
#include <QFileInfo>

#include <sndfile.h>

#include <cmath>
#include <memory>

namespace triaxcal::rig {
namespace {

struct SndfileCloser {
    void operator()(SNDFILE* file) const { sf_close(file); }
};
using SndfilePtr = std::unique_ptr<SNDFILE, SndfileCloser>;

Error file_error(const QString& path, const QString& what) {
    return make_error(QStringLiteral("%1: %2").arg(path, what).toStdString());
}

bool is_float_subtype(int format) {
    const int subtype = format & SF_FORMAT_SUBMASK;
    return subtype == SF_FORMAT_FLOAT || subtype == SF_FORMAT_DOUBLE;
}

// Splits one CSV line on commas, trimming spaces; quoted fields are not needed by the format.
QStringList split_fields(const QString& line) {
    QStringList fields = line.split(QLatin1Char(','));
    for (QString& f : fields) {
        f = f.trimmed();
    }
    return fields;
}

} // namespace

Result<SignalData> read_signal_file(const QString& path, const SignalReadOptions& options) {
    if (QFileInfo(path).suffix().compare(QLatin1String("csv"), Qt::CaseInsensitive) == 0) {
        return read_csv_file(path);
    }
    return read_wav_file(path, options);
}

Result<SignalData> read_wav_file(const QString& path, const SignalReadOptions& options) {
    if (!QFileInfo::exists(path)) {
        return file_error(path, QStringLiteral("no such file"));
    }
    SF_INFO info{};
    const QByteArray native = QFile::encodeName(path);
    SndfilePtr file(sf_open(native.constData(), SFM_READ, &info));
    if (!file) {
        return file_error(path, QStringLiteral("not a readable sound file (%1); expected a WAV "
                                               "file or a .csv signal file")
                                    .arg(QString::fromUtf8(sf_strerror(nullptr))));
    }
    if (info.channels < 1 || info.frames < 1) {
        return file_error(path, QStringLiteral("holds no samples"));
    }
    if (info.samplerate <= 0) {
        return file_error(path, QStringLiteral("has no valid sample rate in its header"));
    }
    const bool is_float = is_float_subtype(info.format);
    if (options.volts_full_scale && !(*options.volts_full_scale > 0.0)) {
        return file_error(path, QStringLiteral("volts_full_scale must be positive"));
    }
    const auto frames = static_cast<std::size_t>(info.frames);
    const auto channels = static_cast<std::size_t>(info.channels);
    std::vector<double> interleaved(frames * channels);
    // Integer PCM comes back normalised to ±1 full scale; float data comes back unscaled.
    sf_command(file.get(), SFC_SET_NORM_DOUBLE, nullptr, SF_TRUE);
    const sf_count_t got = sf_readf_double(file.get(), interleaved.data(), info.frames);
    if (got != info.frames) {
        return file_error(path, QStringLiteral("ends after %1 of the %2 frames its header "
                                               "announces")
                                    .arg(got)
                                    .arg(info.frames));
    }
    SignalData data;
    data.source = path;
    data.sample_rate_hz = info.samplerate;
    data.in_volts = is_float || options.volts_full_scale.has_value();
    const double scale = (!is_float && options.volts_full_scale) ? *options.volts_full_scale : 1.0;
    data.channels.assign(channels, std::vector<double>(frames));
    for (std::size_t n = 0; n < frames; ++n) {
        for (std::size_t c = 0; c < channels; ++c) {
            const double v = interleaved[n * channels + c];
            if (!std::isfinite(v)) {
                return file_error(path, QStringLiteral("sample %1 of channel %2 is not a finite "
                                                       "number")
                                            .arg(n)
                                            .arg(c));
            }
            data.channels[c][n] = v * scale;
        }
    }
    for (std::size_t c = 0; c < channels; ++c) {
        data.channel_names.push_back(QStringLiteral("channel %1").arg(c));
    }
    return data;
}

Result<SignalData> read_csv_file(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return file_error(path, QStringLiteral("cannot open: %1").arg(file.errorString()));
    }
    const QByteArray bytes = file.readAll();
    return parse_csv_signal(bytes, path);
}

Result<SignalData> parse_csv_signal(QByteArrayView bytes, const QString& path) {
    // Lines end in "\n" or "\r\n", as QTextStream::readLine reads them.
    QString text = QString::fromUtf8(bytes);
    if (text.startsWith(QChar(0xFEFF))) {
        text.remove(0, 1); // a UTF-8 byte-order mark, as spreadsheets write
    }
    const QStringList lines = text.split(QLatin1Char('\n'));
    QStringList header;
    std::vector<double> time;
    std::vector<std::vector<double>> channels;
    int line_number = 0;
    for (QString line : lines) {
        if (line.endsWith(QLatin1Char('\r'))) {
            line.chop(1);
        }
        ++line_number;
        const QString trimmed = line.trimmed();
        if (trimmed.isEmpty() || trimmed.startsWith(QLatin1Char('#'))) {
            continue;
        }
        const QStringList fields = split_fields(trimmed);
        if (header.isEmpty()) {
            bool numeric = false;
            fields.front().toDouble(&numeric);
            if (numeric) {
                return file_error(path, QStringLiteral("line %1: expected a header line "
                                                       "(time column name, then one name per "
                                                       "channel), found numbers")
                                            .arg(line_number));
            }
            if (fields.size() < 2) {
                return file_error(path, QStringLiteral("line %1: the header names %2 column; "
                                                       "expected a time column and at least one "
                                                       "channel")
                                            .arg(line_number)
                                            .arg(fields.size()));
            }
            header = fields;
            channels.resize(static_cast<std::size_t>(fields.size() - 1));
            continue;
        }
        if (fields.size() != header.size()) {
            return file_error(path, QStringLiteral("line %1 has %2 fields; the header has %3")
                                        .arg(line_number)
                                        .arg(fields.size())
                                        .arg(header.size()));
        }
        for (qsizetype c = 0; c < fields.size(); ++c) {
            bool ok = false;
            const double v = fields[c].toDouble(&ok);
            if (!ok || !std::isfinite(v)) {
                return file_error(path, QStringLiteral("line %1, column %2 (%3): '%4' is not a "
                                                       "number")
                                            .arg(line_number)
                                            .arg(c + 1)
                                            .arg(header[c], fields[c]));
            }
            if (c == 0) {
                if (!time.empty() && !(v > time.back())) {
                    return file_error(path, QStringLiteral("line %1, column 1 (%2): time %3 s "
                                                           "does not increase")
                                                .arg(line_number)
                                                .arg(header[0])
                                                .arg(v));
                }
                time.push_back(v);
            } else {
                channels[static_cast<std::size_t>(c - 1)].push_back(v);
            }
        }
    }
    if (header.isEmpty()) {
        return file_error(path, QStringLiteral("is empty; expected a header line and samples"));
    }
    if (time.size() < 2) {
        return file_error(path, QStringLiteral("holds %1 sample; at least 2 are needed for a "
                                               "sample rate")
                                    .arg(time.size()));
    }
    // Sample interval by least squares over the whole time column, so rounding in the printed
    // times does not bias it; every time must then sit within a fraction of a sample of its slot.
    const auto n = static_cast<double>(time.size());
    double sum_i = 0, sum_t = 0, sum_ii = 0, sum_it = 0;
    for (std::size_t i = 0; i < time.size(); ++i) {
        const auto di = static_cast<double>(i);
        sum_i += di;
        sum_t += time[i];
        sum_ii += di * di;
        sum_it += di * time[i];
    }
    const double dt = (n * sum_it - sum_i * sum_t) / (n * sum_ii - sum_i * sum_i);
    const double t0 = (sum_t - dt * sum_i) / n;
    // Times so large that the sums overflow, or steps too fine for a double, give no rate.
    if (!std::isfinite(dt) || !(dt > 0.0) || !std::isfinite(t0) || !std::isfinite(1.0 / dt)) {
        return file_error(path, QStringLiteral("the time column (%1 s to %2 s) gives no usable "
                                               "sample interval; expected times in seconds")
                                    .arg(time.front())
                                    .arg(time.back()));
    }
    for (std::size_t i = 0; i < time.size(); ++i) {
        const double slot = t0 + dt * static_cast<double>(i);
        if (std::abs(time[i] - slot) > 0.25 * dt) {
            return file_error(path, QStringLiteral("sample %1: time %2 s is off the uniform "
                                                   "grid of %3 s steps (a missing or repeated "
                                                   "sample?); signals must be uniformly sampled")
                                        .arg(i + 1)
                                        .arg(time[i])
                                        .arg(dt));
        }
    }
    SignalData data;
    data.source = path;
    data.sample_rate_hz = 1.0 / dt;
    data.channels = std::move(channels);
    for (qsizetype c = 1; c < header.size(); ++c) {
        data.channel_names.push_back(header[c]);
    }
    return data;
}

Result<bool> write_wav_file(const QString& path, double sample_rate_hz,
                            const std::vector<std::vector<double>>& channels) {
    if (channels.empty() || channels.front().empty()) {
        return file_error(path, QStringLiteral("nothing to write"));
    }
    const std::size_t frames = channels.front().size();
    for (const auto& c : channels) {
        if (c.size() != frames) {
            return file_error(path, QStringLiteral("channels differ in length"));
        }
    }
    SF_INFO info{};
    info.samplerate = static_cast<int>(std::lround(sample_rate_hz));
    info.channels = static_cast<int>(channels.size());
    info.format = SF_FORMAT_WAV | SF_FORMAT_DOUBLE; // 64-bit IEEE float: no precision lost
    const QByteArray native = QFile::encodeName(path);
    SndfilePtr file(sf_open(native.constData(), SFM_WRITE, &info));
    if (!file) {
        return file_error(path, QStringLiteral("cannot create: %1")
                                    .arg(QString::fromUtf8(sf_strerror(nullptr))));
    }
    std::vector<double> interleaved(frames * channels.size());
    for (std::size_t n = 0; n < frames; ++n) {
        for (std::size_t c = 0; c < channels.size(); ++c) {
            interleaved[n * channels.size() + c] = channels[c][n];
        }
    }
    const auto written =
        sf_writef_double(file.get(), interleaved.data(), static_cast<sf_count_t>(frames));
    if (written != static_cast<sf_count_t>(frames)) {
        return file_error(path, QStringLiteral("short write"));
    }
    return true;
}

} // namespace triaxcal::rig
