// libFuzzer target: CSV signal files (FORMATS.md §3). Any bytes either give an error that names
// the file, or channels of equal length (at least 2 samples) of finite numbers at a finite,
// positive sample rate.
#include "fuzz_check.hpp"

#include <triaxcal/rig/signal_file.hpp>

#include <cmath>
#include <cstdint>

using namespace triaxcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArrayView bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const auto s = rig::parse_csv_signal(bytes, QStringLiteral("fuzz/signal.csv"));
    if (!s) {
        FUZZ_CHECK(s.error().message.rfind("fuzz/signal.csv: ", 0) == 0,
                   "the error does not start with the file name");
        return 0;
    }
    FUZZ_CHECK(std::isfinite(s->sample_rate_hz) && s->sample_rate_hz > 0.0, "sample rate");
    FUZZ_CHECK(!s->channels.empty(), "no channels");
    FUZZ_CHECK(s->channel_names.size() == s->channels.size(), "a name per channel");
    for (const auto& c : s->channels) {
        FUZZ_CHECK(c.size() == s->channels.front().size() && c.size() >= 2, "channel lengths");
        for (const double v : c) {
            FUZZ_CHECK(std::isfinite(v), "a sample is not finite");
        }
    }
    return 0;
}
