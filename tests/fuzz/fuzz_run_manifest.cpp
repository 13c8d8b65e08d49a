// libFuzzer target: run.json of a recorded run directory (FORMATS.md §2). Any bytes either give
// an error that names run.json, or a valid manifest whose written form reads back to the same
// manifest (writing it again gives the same bytes).
#include "fuzz_check.hpp"

#include <triaxcal/rig/run_directory.hpp>

#include <cstdint>

using namespace triaxcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArrayView json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const QString source = QStringLiteral("fuzz/run.json");
    const auto m = rig::parse_run_manifest(json, source);
    if (!m) {
        FUZZ_CHECK(m.error().message.rfind("fuzz/run.json: ", 0) == 0,
                   "the error does not start with the file name");
        return 0;
    }
    FUZZ_CHECK(rig::validate_run_manifest(*m, source).ok(), "parsed but not valid");
    const auto written = rig::format_run_manifest(*m);
    FUZZ_CHECK(written.ok(), "the writer refuses a manifest the reader accepted");
    const auto back = rig::parse_run_manifest(*written, source);
    FUZZ_CHECK(back.ok(), "the writer's output does not read back");
    const auto again = rig::format_run_manifest(*back);
    FUZZ_CHECK(again.ok() && *again == *written, "the manifest does not read back identically");
    FUZZ_CHECK(back->points.size() == m->points.size() && back->planes.size() == m->planes.size(),
               "entries lost in the round trip");
    for (const rig::RunPoint& p : m->points) {
        FUZZ_CHECK(rig::is_safe_relative_path(p.reference.file) &&
                       rig::is_safe_relative_path(p.mems.file),
                   "an unsafe path was accepted");
    }
    return 0;
}
