// libFuzzer target: MEMS raw files (FORMATS.md §4). The first byte picks the sample format, the
// rest is the file. Whole samples decode and encode back to the same bytes; anything else is an
// error that names the file.
#include "fuzz_check.hpp"

#include <triaxcal/rig/mems_raw.hpp>

#include <cstdint>

using namespace triaxcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) {
        return 0;
    }
    const auto format =
        (data[0] & 1) != 0 ? rig::MemsSampleFormat::int32le : rig::MemsSampleFormat::int16le;
    const QByteArrayView file(reinterpret_cast<const char*>(data + 1),
                              static_cast<qsizetype>(size - 1));
    const auto d = rig::parse_mems_raw(file, format, QStringLiteral("fuzz/mems.bin"));
    const std::size_t bytes_per_sample = 3 * rig::sample_size(format);
    if (!d) {
        FUZZ_CHECK(d.error().message.rfind("fuzz/mems.bin: ", 0) == 0,
                   "the error does not start with the file name");
        FUZZ_CHECK((size - 1) % bytes_per_sample != 0, "whole samples were refused");
        return 0;
    }
    FUZZ_CHECK(d->sample_count() * bytes_per_sample == size - 1, "sample count");
    const auto encoded = rig::encode_mems_raw(d->samples, format);
    FUZZ_CHECK(encoded.ok(), "decoded samples do not encode");
    FUZZ_CHECK(QByteArrayView(*encoded) == file, "decode then encode changed the bytes");
    return 0;
}
