// libFuzzer target: uncertainty model files (FORMATS.md §7) and their formulas. Any bytes either
// give problems (and an error that starts with the file's name), or a model that is written and
// read back unchanged, whose formulas compile and evaluate at the inputs' expectations one trial
// at a time and in a block alike.
#include "fuzz_check.hpp"

#include <triaxcal/engine/uncertainty_model.hpp>

#include <cmath>
#include <cstdint>
#include <string_view>

using namespace triaxcal::engine;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const ParsedModel parsed = read_model_json(text);
    if (!parsed.model) {
        FUZZ_CHECK(!parsed.problems.empty(), "no model and no problem");
        const auto e = parse_model_json(text, "fuzz.model.json");
        FUZZ_CHECK(!e.ok() && e.error().message.rfind("fuzz.model.json", 0) == 0,
                   "the error does not start with the file name");
        return 0;
    }
    const UncertaintyModel& m = *parsed.model;
    FUZZ_CHECK(check_model(m).empty(), "read, but check_model finds problems");
    const std::string written = model_to_json(m);
    const ParsedModel back = read_model_json(written);
    FUZZ_CHECK(back.model.has_value(), "the written model does not read back");
    FUZZ_CHECK(model_to_json(*back.model) == written, "the model does not read back identically");
    for (const ModelOutput& o : m.outputs)
        (void)names_used(o.expression);
    const auto compiled = CompiledModel::compile(m);
    FUZZ_CHECK(compiled.ok(), "a checked model does not compile");
    const std::size_t n = m.inputs.size();
    const std::size_t k = m.outputs.size();
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
        x[i] = m.inputs[i].distribution.mean();
    std::vector<double> one(k);
    compiled->evaluate(x, one);
    constexpr std::size_t trials = 3;
    std::vector<double> xs(n * trials);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t t = 0; t < trials; ++t)
            xs[i * trials + t] = x[i];
    std::vector<double> ys(k * trials);
    compiled->evaluate_block(trials, xs, ys);
    for (std::size_t j = 0; j < k; ++j)
        for (std::size_t t = 0; t < trials; ++t)
            FUZZ_CHECK(ys[j * trials + t] == one[j] ||
                           (std::isnan(ys[j * trials + t]) && std::isnan(one[j])),
                       "a block evaluates differently from single trials");
    return 0;
}
