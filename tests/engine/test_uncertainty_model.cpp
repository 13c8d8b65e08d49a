// Tests of the uncertainty workbench's models (FORMATS.md §7, METHOD.md §6): the published
// examples of ../shared/examples/EXAMPLES.md read from their files (GUM H.2; JCGM 101 §9.2.2
// and §9.2.3), every distribution through a model file against its analytic moments and
// support, the higher-order terms and Welch-Satterthwaite through formulas, the output JSON,
// and bad models, each refused with an error that names the problem.
#include "near.hpp"

#include <triaxcal/engine/uncertainty_model.hpp>

#include <QFile>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

using namespace triaxcal;
using namespace triaxcal::engine;

namespace {

// JSON written with ' for " (readable in C++ strings): j("{'Y': 'X1'}") is {"Y": "X1"}.
std::string j(std::string text) {
    std::replace(text.begin(), text.end(), '\'', '"');
    return text;
}

QString q(const std::string& text) {
    return QString::fromStdString(j(text));
}

constexpr double inf = std::numeric_limits<double>::infinity();

std::string read_data(const char* name) {
    QFile f(QStringLiteral(TRIAXCAL_TEST_DATA "/") + QString::fromLatin1(name));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read test data %s", name);
    return f.readAll().toStdString();
}

UncertaintyModel example(const char* name) {
    auto m = parse_model_json(read_data(name), name);
    if (!m)
        qFatal("%s", m.error().message.c_str());
    return *m;
}

const ModelOutputResult& output(const ModelResult& r, const UncertaintyModel& m,
                                std::string_view name) {
    for (std::size_t j = 0; j < m.outputs.size(); ++j)
        if (m.outputs[j].name == name)
            return r.outputs[j];
    qFatal("no output %s", std::string(name).c_str());
}

// A model text of one output "Y" over the given inputs JSON.
std::string model_text(const std::string& outputs, const std::string& inputs,
                       const std::string& extra = "") {
    return j("{'format': 'triaxcal-model/1', 'outputs': ") + outputs + j(", 'inputs': ") + inputs +
           extra + "}";
}

// The problems of a model text, each described.
std::string problems_of(const std::string& text) {
    const ParsedModel p = read_model_json(text);
    std::string s;
    for (const ModelProblem& q : p.problems)
        s += describe(q) + "\n";
    return s;
}

} // namespace

class TestUncertaintyModel : public QObject {
    Q_OBJECT

private slots:
    // JCGM 100 H.2 from its file: R, X, Z with correlated V, I, φ. Published: R = 127.732 Ω,
    // u = 0.070 Ω; X = 219.847 Ω, u = 0.296 Ω; Z = 254.260 Ω, u = 0.237 Ω; r(R,X) = −0.591,
    // r(R,Z) = −0.491, r(X,Z) = 0.993; Monte Carlo agrees to two significant digits in u.
    void gum_h2_impedance_example() {
        const UncertaintyModel m = example("gum_h2_impedance.model.json");
        QCOMPARE(m.outputs.size(), 3u);
        QCOMPARE(m.outputs[0].name, std::string("R")); // the file's order
        QCOMPARE(m.inputs[2].name, std::string("phi"));
        auto r = evaluate_model(m);
        QVERIFY2(r, r ? "" : r.error().message.c_str());
        QCOMPARE(r->trials, std::size_t{1000000});
        const struct {
            const char* name;
            double y, u;
        } published[] = {{"R", 127.732, 0.070}, {"X", 219.847, 0.296}, {"Z", 254.260, 0.237}};
        for (const auto& p : published) {
            const ModelOutputResult& o = output(*r, m, p.name);
            TC_COMPARE_ABS(o.gum.estimate, p.y, 0.0005);
            TC_COMPARE_ABS(o.gum.u, p.u, 0.0005);
            // Two significant digits of u.
            TC_COMPARE_ABS(o.mc.u, p.u, 0.5 * std::pow(10.0, std::floor(std::log10(p.u)) - 1));
            TC_COMPARE_REL(o.mc.mean, p.y, 1e-4);
        }
        TC_COMPARE_ABS(r->gum_correlation(0, 1), -0.591, 0.0005);
        TC_COMPARE_ABS(r->gum_correlation(0, 2), -0.491, 0.0005);
        TC_COMPARE_ABS(r->gum_correlation(1, 2), 0.993, 0.0005);
        TC_COMPARE_ABS(r->mc_correlation(0, 1), -0.591, 0.01);
        TC_COMPARE_ABS(r->mc_correlation(1, 2), 0.993, 0.005);
        // The budget of R: one line per input, c = ∂R/∂V = cos φ / I.
        const auto& budget = output(*r, m, "R").gum.budget;
        QCOMPARE(budget.size(), 3u);
        QCOMPARE(budget[0].input, std::string("V"));
        TC_COMPARE_REL(budget[0].c, std::cos(1.04446) / 19.661e-3, 1e-6);
        TC_COMPARE_REL(budget[0].u, 3.2e-3, 1e-12);
        TC_COMPARE_REL(budget[0].contribution, budget[0].c * budget[0].u, 1e-12);
    }

    // JCGM 101 §9.2.3: four rectangular inputs of unit standard deviation. GUM: 0.00, u = 2.00,
    // 95 % interval ±3.92; Monte Carlo: u = 2.00, ±3.88. The §8 comparison: the end points
    // differ by 0.04, within δ = 0.05 for u = 2.0 at n_dig = 2 (validated), beyond δ = 0.005
    // for u = 2.00 at n_dig = 3 (not validated).
    void jcgm101_9_2_3_rectangular_example() {
        UncertaintyModel m = example("jcgm101_9_2_additive_rectangular.model.json");
        auto r = evaluate_model(m);
        QVERIFY2(r, r ? "" : r.error().message.c_str());
        const ModelOutputResult& y = r->outputs[0];
        TC_COMPARE_ABS(y.gum.estimate, 0.0, 1e-12);
        TC_COMPARE_ABS(y.gum.u, 2.00, 1e-9);
        TC_COMPARE_ABS(y.gum.interval_high, 3.92, 0.005);
        TC_COMPARE_ABS(y.gum.interval_low, -3.92, 0.005);
        TC_COMPARE_ABS(y.mc.mean, 0.00, 0.005);
        TC_COMPARE_ABS(y.mc.u, 2.00, 0.005);
        TC_COMPARE_ABS(y.mc.interval_symmetric_high, 3.88, 0.01);
        TC_COMPARE_ABS(y.mc.interval_symmetric_low, -3.88, 0.01);
        QVERIFY(y.validation.validated);
        TC_COMPARE_ABS(y.validation.delta, 0.05, 1e-12);
        TC_COMPARE_ABS(y.validation.d_high, 0.04, 0.01);
        m.mc.significant_digits = 3;
        auto r3 = evaluate_model(m);
        QVERIFY2(r3, r3 ? "" : r3.error().message.c_str());
        QVERIFY(!r3->outputs[0].validation.validated);
        TC_COMPARE_ABS(r3->outputs[0].validation.delta, 0.005, 1e-12);
    }

    // JCGM 101 §9.2.2: the same with every input normal (mean 0, sd 1): both 0.00, u = 2.00,
    // ±3.92, and the GUM result validated.
    void jcgm101_9_2_2_normal_example() {
        UncertaintyModel m = example("jcgm101_9_2_additive_rectangular.model.json");
        for (ModelInputSpec& in : m.inputs)
            in.distribution = *Distribution::normal(0.0, 1.0);
        auto r = evaluate_model(m);
        QVERIFY2(r, r ? "" : r.error().message.c_str());
        const ModelOutputResult& y = r->outputs[0];
        TC_COMPARE_ABS(y.gum.u, 2.00, 1e-9);
        TC_COMPARE_ABS(y.gum.interval_high, 3.92, 0.005);
        TC_COMPARE_ABS(y.mc.u, 2.00, 0.005);
        TC_COMPARE_ABS(y.mc.interval_symmetric_high, 3.92, 0.01);
        // The shortest interval of a symmetric output has the same length; where it lies is
        // poorly determined (the length barely changes when it slides), so only its length.
        TC_COMPARE_ABS(y.mc.interval_shortest_high - y.mc.interval_shortest_low, 7.84, 0.02);
        QVERIFY(y.validation.validated);
    }

    // Each distribution of JCGM 101 §6.4 written as in a model file, Y = X over 10⁶ trials:
    // the Monte Carlo mean and u against the analytic expectation and standard deviation, every
    // value inside the support, and the GUM framework given the same u.
    void every_distribution_through_a_file_data() {
        QTest::addColumn<QString>("input");
        QTest::addColumn<double>("mean");
        QTest::addColumn<double>("sd");
        QTest::addColumn<double>("low");
        QTest::addColumn<double>("high");
        QTest::newRow("normal") << q("{'dist': 'normal', 'mean': 5, 'sd': 0.3}") << 5.0 << 0.3
                                << -inf << inf;
        QTest::newRow("rectangular") << q("{'dist': 'rectangular', 'low': -1, 'high': 3}") << 1.0
                                     << 4.0 / std::sqrt(12.0) << -1.0 << 3.0;
        // (b − a)²(1 + β²)/24
        QTest::newRow("trapezoidal")
            << q("{'dist': 'trapezoidal', 'low': 0, 'high': 2, 'beta': 0.5}") << 1.0
            << std::sqrt(4.0 * 1.25 / 24.0) << 0.0 << 2.0;
        // half-width 2 ± 0.5: w²/3 + d²/9 (JCGM 101 §6.4.3.3)
        QTest::newRow("curvilinear_trapezoid")
            << q("{'dist': 'curvilinear_trapezoid', 'mean': 1, 'halfwidth': 2, 'd': 0.5}") << 1.0
            << std::sqrt(4.0 / 3.0 + 0.25 / 9.0) << -1.5 << 3.5;
        QTest::newRow("triangular") << q("{'dist': 'triangular', 'low': -2, 'high': 4}") << 1.0
                                    << std::sqrt(36.0 / 24.0) << -2.0 << 4.0;
        QTest::newRow("arcsine") << q("{'dist': 'arcsine', 'mean': 3, 'halfwidth': 2}") << 3.0
                                 << 2.0 / std::sqrt(2.0) << 1.0 << 5.0;
        QTest::newRow("t") << q("{'dist': 't', 'mean': 1, 'scale': 2, 'dof': 10}") << 1.0
                           << 2.0 * std::sqrt(10.0 / 8.0) << -inf << inf;
        QTest::newRow("exponential")
            << q("{'dist': 'exponential', 'mean': 2.5}") << 2.5 << 2.5 << 0.0 << inf;
        QTest::newRow("gamma") << q("{'dist': 'gamma', 'shape': 3.5, 'scale': 0.5}") << 1.75
                               << std::sqrt(3.5) * 0.5 << 0.0 << inf;
        QTest::newRow("constant") << q("{'dist': 'constant', 'value': 7}") << 7.0 << 0.0 << 7.0
                                  << 7.0;
    }
    void every_distribution_through_a_file() {
        QFETCH(QString, input);
        QFETCH(double, mean);
        QFETCH(double, sd);
        QFETCH(double, low);
        QFETCH(double, high);
        auto m =
            parse_model_json(model_text(j("{'Y': 'X'}"), "{\"X\": " + input.toStdString() + "}",
                                        j(", 'mc': {'trials': 1000000, 'seed': 7}")),
                             "test");
        QVERIFY2(m, m ? "" : m.error().message.c_str());
        auto r = evaluate_model(*m, {.keep_values = true});
        QVERIFY2(r, r ? "" : r.error().message.c_str());
        const ModelOutputResult& y = r->outputs[0];
        QCOMPARE(y.mc.values.size(), std::size_t{1000000});
        // Standard errors of the mean and of u over 10⁶ draws are about sd/1000 and, for these
        // tails, below 2·sd/1000; 5 standard errors.
        TC_COMPARE_ABS(y.mc.mean, mean, 5e-3 * sd + 1e-12);
        TC_COMPARE_ABS(y.mc.u, sd, 1e-2 * sd + 1e-12);
        QVERIFY2(y.mc.values.front() >= low && y.mc.values.back() <= high,
                 qPrintable(QStringLiteral("drawn [%1, %2] outside [%3, %4]")
                                .arg(y.mc.values.front())
                                .arg(y.mc.values.back())
                                .arg(low)
                                .arg(high)));
        TC_COMPARE_REL(y.gum.estimate, mean, 1e-12);
        TC_COMPARE_ABS(y.gum.u, sd, 1e-9 * sd);
    }

    // JCGM 100 §5.1.2 note: Y = X1·X2 with both expectations 0 has no first-order
    // uncertainty; the higher-order terms give u = u1·u2, which Monte Carlo confirms.
    void higher_order_terms_through_formulas() {
        const std::string text = model_text(j("{'Y': 'X1 * X2'}"),
                                            j("{'X1': {'dist': 'normal', 'mean': 0, 'sd': 0.5}, "
                                              "'X2': {'dist': 'normal', 'mean': 0, 'sd': 0.2}}"),
                                            j(", 'mc': {'trials': 200000, 'seed': 3}"));
        auto first = parse_model_json(text, "first");
        QVERIFY(first);
        auto r1 = evaluate_model(*first);
        QVERIFY(r1);
        TC_COMPARE_ABS(r1->outputs[0].gum.u, 0.0, 1e-12);
        QVERIFY(!r1->outputs[0].validation.validated); // the GUM interval is a point
        auto second = parse_model_json(
            text.substr(0, text.size() - 1) + j(", 'gum': {'higher_order': true}}"), "second");
        QVERIFY2(second, second ? "" : second.error().message.c_str());
        QVERIFY(second->higher_order);
        auto r2 = evaluate_model(*second);
        QVERIFY(r2);
        TC_COMPARE_REL(r2->outputs[0].gum.u, 0.1, 1e-6);
        TC_COMPARE_REL(r2->outputs[0].mc.u, 0.1, 0.01);
    }

    // Welch-Satterthwaite with degrees of freedom per input: Y = X1 + X2, u1 = u2 = 1, ν1 = 4,
    // ν2 = ∞: ν_eff = u⁴/(u1⁴/ν1) = 16, k = t₁₆(0.975) = 2.1199; a t input brings its own ν.
    void degrees_of_freedom_per_input() {
        auto m =
            parse_model_json(model_text(j("{'Y': 'X1 + X2', 'W': 'X1 + T'}"),
                                        j("{'X1': {'dist': 'normal', 'mean': 0, 'sd': 1, 'dof': "
                                          "4}, 'X2': {'dist': 'normal', 'mean': 0, 'sd': 1}, 'T': "
                                          "{'dist': 't', 'mean': 0, 'scale': 1, 'dof': 6}}"),
                                        j(", 'mc': {'trials': 20000, 'seed': 1}")),
                             "dof");
        QVERIFY2(m, m ? "" : m.error().message.c_str());
        auto r = evaluate_model(*m);
        QVERIFY(r);
        TC_COMPARE_REL(r->outputs[0].gum.nu_eff, 16.0, 1e-9);
        TC_COMPARE_ABS(r->outputs[0].gum.k, 2.1199, 5e-5);
        // W: u_T² = 6/4 = 1.5 with ν = 6: ν_eff = 2.5²/(1/4 + 1.5²/6) = 10.
        TC_COMPARE_REL(r->outputs[1].gum.nu_eff, 10.0, 1e-9);
        TC_COMPARE_ABS(r->outputs[1].gum.k, 2.2281, 5e-5);
    }

    // The output JSON of FORMATS.md §7, key by key, for two correlated outputs.
    void output_json_is_that_of_formats_7() {
        const UncertaintyModel m = example("gum_h2_impedance.model.json");
        auto r = evaluate_model(m, {.trials = 20000});
        QVERIFY(r);
        const auto j = nlohmann::ordered_json::parse(model_result_to_json(m, *r));
        QCOMPARE(j.size(), 3u);
        QCOMPARE(j.begin().key(), std::string("R"));
        const auto& x = j.at("X");
        for (const char* k : {"estimate", "u", "nu_eff", "k", "interval"})
            QVERIFY2(x.at("gum").contains(k), k);
        for (const char* k : {"mean", "u", "interval_symmetric", "interval_shortest", "trials"})
            QVERIFY2(x.at("mc").contains(k), k);
        QVERIFY(x.at("gum_validated").is_boolean());
        QVERIFY(x.at("gum").at("nu_eff").is_null()); // ∞: no degrees of freedom given
        TC_COMPARE_ABS(x.at("gum").at("estimate").get<double>(), 219.847, 0.0005);
        TC_COMPARE_ABS(x.at("gum").at("correlations").at("Z").get<double>(), 0.993, 0.0005);
        QCOMPARE(x.at("mc").at("trials").get<std::size_t>(), std::size_t{20000});
        const auto& line = x.at("budget").at(2);
        QCOMPARE(line.at("input").get<std::string>(), std::string("phi"));
        for (const char* k : {"value", "u", "c", "contribution"})
            QVERIFY2(line.at(k).is_number(), k);
        const double lo = x.at("gum").at("interval").at(0).get<double>();
        const double hi = x.at("gum").at("interval").at(1).get<double>();
        TC_COMPARE_REL(hi - lo,
                       2.0 * x.at("gum").at("k").get<double>() * x.at("gum").at("u").get<double>(),
                       1e-12);
    }

    // A model written and read back is the same model.
    void model_file_round_trip() {
        UncertaintyModel m = example("gum_h2_impedance.model.json");
        m.title = "H.2";
        m.inputs.push_back({"T", *Distribution::student_t(0, 1, 5), 5.0});
        m.inputs.push_back({"E", *Distribution::exponential(2), 9.0});
        m.outputs.push_back({"W", "V + T * E"});
        m.mc.adaptive = true;
        m.mc.significant_digits = 1;
        const std::string text = model_to_json(m);
        auto back = parse_model_json(text, "written");
        QVERIFY2(back, back ? "" : back.error().message.c_str());
        QCOMPARE(model_to_json(*back), text);
        QCOMPARE(back->inputs[4].dof, 9.0);
        QVERIFY(back->mc.adaptive);
    }

    // Block evaluation (muParser's bulk mode) gives the per-trial values, and the Monte Carlo
    // result does not depend on the thread count.
    void block_and_threads_agree() {
        const UncertaintyModel m = example("gum_h2_impedance.model.json");
        auto c = CompiledModel::compile(m);
        QVERIFY(c);
        const std::size_t trials = 5000;
        std::vector<double> x(3 * trials);
        for (std::size_t t = 0; t < trials; ++t) {
            x[t] = 5.0 + 0.001 * static_cast<double>(t);
            x[trials + t] = 0.02 + 1e-6 * static_cast<double>(t);
            x[2 * trials + t] = 1.0 + 1e-4 * static_cast<double>(t);
        }
        std::vector<double> y(3 * trials);
        c->evaluate_block(trials, x, y);
        for (const std::size_t t :
             {std::size_t{0}, std::size_t{4095}, std::size_t{4096}, trials - 1}) {
            double one[3];
            const double xt[3] = {x[t], x[trials + t], x[2 * trials + t]};
            c->evaluate(xt, one);
            QCOMPARE(y[t], one[0]);
            QCOMPARE(y[2 * trials + t], one[2]);
            TC_COMPARE_REL(one[0], xt[0] * std::cos(xt[2]) / xt[1], 1e-14);
        }
        auto a = evaluate_model(m, {.trials = 40000, .threads = 1});
        auto b = evaluate_model(m, {.trials = 40000, .threads = 2});
        QVERIFY(a && b);
        QCOMPARE(a->outputs[1].mc.u, b->outputs[1].mc.u);
        QCOMPARE(a->outputs[1].mc.interval_shortest_low, b->outputs[1].mc.interval_shortest_low);
    }

    void progress_and_cancel() {
        const UncertaintyModel m = example("jcgm101_9_2_additive_rectangular.model.json");
        std::atomic<std::size_t> done{0};
        auto r = evaluate_model(m, {.trials = 100000, .trials_done = &done});
        QVERIFY(r);
        QCOMPARE(done.load(), std::size_t{100000});
        const std::atomic<bool> cancel{true};
        auto c = evaluate_model(m, {.cancel = &cancel});
        QVERIFY(!c);
        QCOMPARE(c.error().message, std::string("cancelled"));
    }

    void names_used_in_order() {
        QCOMPARE(names_used("b * sin(a) + b^2 / c1 + pi"),
                 (std::vector<std::string>{"b", "a", "c1"}));
        QVERIFY(names_used("a +").empty());
    }

    // Bad models: each refused, the problem named (field, position, what to do).
    void bad_models_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected"); // in the description
        const auto normal = std::string(j("{'X1': {'dist': 'normal', 'mean': 1, 'sd': 0.1}, 'X2': "
                                          "{'dist': 'normal', 'mean': 2, 'sd': 0.2}}"));
        const auto row = [](const char* name, const std::string& text, const char* expected) {
            QTest::newRow(name) << QString::fromStdString(text) << QString::fromUtf8(expected);
        };
        row("unknown input", model_text(j("{'Y': 'X1 + X3'}"), normal),
            "outputs.Y, position 6: unknown name 'X3'");
        row("syntax error", model_text(j("{'Y': 'X1 * (X2 + '}"), normal),
            "outputs.Y, position 11: the formula ends too early");
        row("unclosed parenthesis", model_text(j("{'Y': 'sin(X1'}"), normal),
            "outputs.Y, position 6: a parenthesis is not closed");
        row("assignment", model_text(j("{'Y': 'X1 = 3'}"), normal),
            "outputs.Y, position 4: '=' assigns");
        row("empty formula", model_text(j("{'Y': ' '}"), normal),
            "outputs.Y: the expression is empty");
        row("missing parameter",
            model_text(j("{'Y': 'X1'}"), j("{'X1': {'dist': 'normal', 'mean': 1}}")),
            "inputs.X1.sd: missing: normal needs sd");
        row("misspelt parameter",
            model_text(j("{'Y': 'X1'}"), j("{'X1': {'dist': 'rectangular', 'low': 0, 'hihg': 1}}")),
            "inputs.X1.hihg: not a parameter of rectangular");
        row("parameter not a number",
            model_text(j("{'Y': 'X1'}"), j("{'X1': {'dist': 'normal', 'mean': 1, 'sd': '0.1'}}")),
            "inputs.X1.sd: expected a number, found string");
        row("unknown distribution",
            model_text(j("{'Y': 'X1'}"), j("{'X1': {'dist': 'gaussian', 'mean': 1, 'sd': 1}}")),
            "inputs.X1.dist: unknown distribution 'gaussian'");
        row("bad parameter value",
            model_text(j("{'Y': 'X1'}"), j("{'X1': {'dist': 'rectangular', 'low': 2, 'high': 1}}")),
            "inputs.X1: rectangular");
        row("t without variance",
            model_text(j("{'Y': 'X1'}"),
                       j("{'X1': {'dist': 't', 'mean': 0, 'scale': 1, 'dof': 2}}")),
            "inputs.X1: a t distribution needs dof > 2");
        row("negative dof",
            model_text(j("{'Y': 'X1'}"),
                       j("{'X1': {'dist': 'normal', 'mean': 0, 'sd': 1, 'dof': -3}}")),
            "inputs.X1.dof: degrees of freedom must be positive");
        row("not positive definite",
            model_text(
                j("{'Y': 'X1 + X2 + X3'}"),
                j("{'X1': {'dist': 'normal', 'mean': 1, 'sd': 0.1}, 'X2': {'dist': 'normal', "
                  "'mean': 2, 'sd': 0.2}, 'X3': {'dist': 'normal', 'mean': 2, 'sd': 0.2}}"),
                j(", 'correlations': [['X1', 'X2', 0.9], ['X1', 'X3', 0.9], ['X2', 'X3', -0.9]]")),
            "correlations: ");
        row("correlation out of range",
            model_text(j("{'Y': 'X1 + X2'}"), normal, j(", 'correlations': [['X1', 'X2', 1.5]]")),
            "correlations[0]: r = 1.5 is not a correlation coefficient");
        row("correlation of an unknown input",
            model_text(j("{'Y': 'X1 + X2'}"), normal, j(", 'correlations': [['X1', 'Q', 0.5]]")),
            "correlations[0]: 'Q' is not an input");
        row("correlated rectangular",
            model_text(j("{'Y': 'X1 + X2'}"),
                       j("{'X1': {'dist': 'normal', 'mean': 1, 'sd': 0.1}, 'X2': {'dist': "
                         "'rectangular', 'low': 0, 'high': 1}}"),
                       j(", 'correlations': [['X1', 'X2', 0.5]]")),
            "correlations[0]: 'X2' is rectangular: Monte Carlo draws correlated inputs as one "
            "multivariate normal");
        row("reserved name",
            model_text(j("{'Y': 'sin'}"), j("{'sin': {'dist': 'normal', 'mean': 1, 'sd': 1}}")),
            "inputs.sin: 'sin' is a function or constant");
        row("invalid input name",
            model_text(j("{'Y': 'X1'}"), j("{'X1': {'dist': 'normal', 'mean': 1, 'sd': 1}, 'ph?': "
                                           "{'dist': 'normal', 'mean': 1, 'sd': 1}}")),
            "inputs.ph?: 'ph?' is not a valid name");
        row("output named as an input", model_text(j("{'X1': 'X2'}"), normal),
            "outputs.X1: 'X1' is already the name of an input");
        row("duplicate key",
            model_text(j("{'Y': 'X1'}"),
                       j("{'X1': {'dist': 'normal', 'mean': 1, 'sd': 0.1, 'sd': 2}}")),
            "inputs.X1.sd: appears twice");
        row("JSON syntax error",
            "{\"format\": \"triaxcal-model/1\",\n \"outputs\": {\"Y\" \"X1\"}}",
            "the model (line 2, column 21): not valid JSON");
        row("number beyond a double",
            model_text(j("{'Y': 'X1'}"), j("{'X1': {'dist': 'normal', 'mean': 1e999, 'sd': 1}}")),
            "the model: not valid JSON: number overflow");
        row("wrong format", j("{'format': 'triaxcal-model/2', 'outputs': {}, 'inputs': {}}"),
            "format: expected \"triaxcal-model/1\"");
        row("no outputs", model_text("{}", normal), "outputs: the model has no output");
        row("unknown top-level field", model_text(j("{'Y': 'X1'}"), normal, j(", 'trials': 5")),
            "trials: unknown field");
        row("too few trials", model_text(j("{'Y': 'X1'}"), normal, j(", 'mc': {'trials': 10}")),
            "mc.trials: at least 21 trials");
        row("too many trials",
            model_text(j("{'Y': 'X1', 'W': 'X2'}"), normal, j(", 'mc': {'trials': 200000000}")),
            "mc.trials: at most 100000000 trials for 2 output(s)");
        row("coverage probability",
            model_text(j("{'Y': 'X1'}"), normal, j(", 'coverage_probability': 1.2")),
            "coverage_probability: must lie strictly between 0 and 1");
        row("fractional trials",
            model_text(j("{'Y': 'X1'}"), normal, j(", 'mc': {'trials': 1000.5}")),
            "mc.trials: expected a whole number");
    }
    void bad_models() {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        const std::string problems = problems_of(text.toStdString());
        QVERIFY2(QString::fromStdString(problems).contains(expected),
                 qPrintable(QStringLiteral("expected \"%1\" among:\n%2")
                                .arg(expected, QString::fromStdString(problems))));
        auto r = parse_model_json(text.toStdString(), "bad.model.json");
        QVERIFY(!r);
        QVERIFY(r.error().message.starts_with("bad.model.json"));
        QVERIFY(!read_model_json(text.toStdString()).model);
    }

    // The problem's position points at the offending token, for the editor's underline.
    void problem_positions() {
        const ParsedModel p = read_model_json(
            model_text(j("{'Y': 'a + bogus * 2'}"), j("{'a': {'dist': 'constant', 'value': 1}}")));
        QCOMPARE(p.problems.size(), 1u);
        QCOMPARE(p.problems[0].field, std::string("outputs.Y"));
        QCOMPARE(p.problems[0].position, 4);
    }
};

QTEST_APPLESS_MAIN(TestUncertaintyModel)
#include "test_uncertainty_model.moc"
