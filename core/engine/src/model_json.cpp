// `triaxcal-model/1` files (FORMATS.md §7) to and from UncertaintyModel, and the output JSON,
// with nlohmann::json (ordered, so that outputs and inputs keep the file's order).
#include "text.hpp"

#include <triaxcal/engine/uncertainty_model.hpp>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

namespace triaxcal::engine {

namespace {

using json = nlohmann::ordered_json;
using detail::format_number;

constexpr std::string_view format_name = "triaxcal-model/1";

// 1-based line and column of a byte offset.
std::pair<int, int> line_column(std::string_view text, std::size_t offset) {
    int line = 1;
    int column = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
            ++column; // count characters, not UTF-8 continuation bytes
        }
    }
    return {line, column};
}

std::string type_name(const json& v) {
    return v.type_name();
}

class Reader {
public:
    std::vector<ModelProblem> problems;

    void add(std::string field, std::string message) {
        problems.push_back(ModelProblem{std::move(field), -1, 0, 0, std::move(message)});
    }

    // A finite number at `field`.
    std::optional<double> number(const json& v, const std::string& field) {
        if (!v.is_number()) {
            add(field, "expected a number, found " + type_name(v));
            return std::nullopt;
        }
        const double d = v.get<double>();
        if (!std::isfinite(d)) {
            add(field, "expected a finite number");
            return std::nullopt;
        }
        return d;
    }

    // A whole number ≥ low; 1e6 (a JSON float) counts when it is whole.
    std::optional<std::uint64_t> whole(const json& v, const std::string& field, std::uint64_t low) {
        if (v.is_number_float()) {
            const double d = v.get<double>();
            if (d >= static_cast<double>(low) && d < 9.0e15 && d == std::floor(d))
                return static_cast<std::uint64_t>(d);
        }
        if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0)) {
            add(field, "expected a whole number ≥ " + std::to_string(low) + ", found " +
                           (v.is_number() ? v.dump() : type_name(v)));
            return std::nullopt;
        }
        const auto u = v.get<std::uint64_t>();
        if (u < low) {
            add(field, "expected a whole number ≥ " + std::to_string(low) + ", found " +
                           std::to_string(u));
            return std::nullopt;
        }
        return u;
    }

    void only(const json& object, const std::string& field,
              std::initializer_list<std::string_view> allowed) {
        for (const auto& [key, value] : object.items()) {
            bool known = false;
            for (std::string_view a : allowed)
                known = known || key == a;
            if (!known) {
                std::string list;
                for (std::string_view a : allowed)
                    list += (list.empty() ? "" : ", ") + std::string(a);
                add(field.empty() ? key : field + "." + key,
                    "unknown field (expected one of: " + list + ")");
            }
        }
    }

    std::optional<ModelInputSpec> input(const std::string& name, const json& v) {
        const std::string field = "inputs." + name;
        if (!v.is_object()) {
            add(field, "expected an object such as {\"dist\": \"normal\", \"mean\": 1, \"sd\": "
                       "0.1}, found " +
                           type_name(v));
            return std::nullopt;
        }
        const auto dist = v.find("dist");
        if (dist == v.end() || !dist->is_string()) {
            add(field + ".dist", dist == v.end() ? "missing: name the distribution (normal, "
                                                   "rectangular, t, …)"
                                                 : "expected the distribution's name");
            return std::nullopt;
        }
        const auto kind = distribution_from_file_name(dist->get<std::string>());
        if (!kind) {
            std::string list;
            for (DistributionKind k : all_distribution_kinds())
                list += (list.empty() ? "" : ", ") + std::string(distribution_file_name(k));
            add(field + ".dist", "unknown distribution '" + dist->get<std::string>() +
                                     "' (expected one of: " + list + ")");
            return std::nullopt;
        }
        const auto names = distribution_parameters(*kind);
        std::vector<std::string_view> allowed{"dist", "dof"};
        allowed.insert(allowed.end(), names.begin(), names.end());
        for (const auto& [key, value] : v.items()) {
            if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
                std::string list;
                for (std::string_view a : names)
                    list += (list.empty() ? "" : ", ") + std::string(a);
                add(field + "." + key, "not a parameter of " + dist->get<std::string>() +
                                           " (it takes " + list + ", and dof)");
            }
        }
        std::vector<double> params;
        bool complete = true;
        for (std::string_view p : names) {
            const auto it = v.find(p);
            const std::string pf = field + "." + std::string(p);
            if (it == v.end()) {
                add(pf, "missing: " + dist->get<std::string>() + " needs " + std::string(p));
                complete = false;
            } else if (auto d = number(*it, pf)) {
                params.push_back(*d);
            } else {
                complete = false;
            }
        }
        if (!complete)
            return std::nullopt;
        auto d = make_distribution(*kind, params);
        if (!d) {
            add(field, d.error().message);
            return std::nullopt;
        }
        ModelInputSpec spec{name, *d, std::numeric_limits<double>::infinity()};
        if (*kind == DistributionKind::student_t) {
            spec.dof = d->c;
        } else if (const auto dof = v.find("dof"); dof != v.end() && !dof->is_null()) {
            if (auto x = number(*dof, field + ".dof")) {
                if (*x <= 0.0)
                    add(field + ".dof", "degrees of freedom must be positive (leave them out "
                                        "for an exactly known input)");
                spec.dof = *x;
            }
        }
        return spec;
    }

    UncertaintyModel model(const json& root) {
        UncertaintyModel m;
        if (!root.is_object()) {
            add("", "expected a JSON object with \"format\": \"triaxcal-model/1\"");
            return m;
        }
        only(root, "",
             {"format", "title", "outputs", "inputs", "correlations", "coverage_probability", "mc",
              "gum"});
        const auto format = root.find("format");
        if (format == root.end())
            add("format", "missing: the file must say \"format\": \"triaxcal-model/1\"");
        else if (!format->is_string() || format->get<std::string>() != format_name)
            add("format", "expected \"triaxcal-model/1\", found " + format->dump());
        if (const auto t = root.find("title"); t != root.end()) {
            if (t->is_string())
                m.title = t->get<std::string>();
            else
                add("title", "expected a string");
        }
        const auto outputs = root.find("outputs");
        if (outputs == root.end() || !outputs->is_object()) {
            add("outputs", outputs == root.end()
                               ? "missing: name each output with its formula, e.g. {\"Y\": "
                                 "\"X1 + X2\"}"
                               : "expected an object of NAME: \"formula\"");
        } else {
            for (const auto& [name, e] : outputs->items()) {
                if (!e.is_string())
                    add("outputs." + name,
                        "expected the formula as a string, found " + type_name(e));
                else
                    m.outputs.push_back({name, e.get<std::string>()});
            }
        }
        const auto inputs = root.find("inputs");
        if (inputs == root.end() || !inputs->is_object()) {
            add("inputs", inputs == root.end() ? "missing: describe each input's distribution"
                                               : "expected an object of NAME: {distribution}");
        } else {
            for (const auto& [name, v] : inputs->items())
                if (auto in = input(name, v))
                    m.inputs.push_back(std::move(*in));
        }
        if (const auto c = root.find("correlations"); c != root.end()) {
            if (!c->is_array()) {
                add("correlations", "expected an array of [\"A\", \"B\", r]");
            } else {
                for (std::size_t i = 0; i < c->size(); ++i) {
                    const json& e = (*c)[i];
                    const std::string field = "correlations[" + std::to_string(i) + "]";
                    if (!e.is_array() || e.size() != 3 || !e[0].is_string() || !e[1].is_string()) {
                        add(field, "expected [\"A\", \"B\", r], found " + e.dump());
                        continue;
                    }
                    if (auto r = number(e[2], field))
                        m.correlations.push_back(
                            {e[0].get<std::string>(), e[1].get<std::string>(), *r});
                }
            }
        }
        if (const auto p = root.find("coverage_probability"); p != root.end())
            if (auto x = number(*p, "coverage_probability"))
                m.coverage_probability = *x;
        if (const auto mc = root.find("mc"); mc != root.end()) {
            if (!mc->is_object()) {
                add("mc", "expected an object such as {\"trials\": 1000000, \"seed\": 1}");
            } else {
                only(*mc, "mc", {"trials", "seed", "adaptive", "significant_digits", "max_trials"});
                if (const auto t = mc->find("trials"); t != mc->end())
                    if (auto x = whole(*t, "mc.trials", 1))
                        m.mc.trials = static_cast<std::size_t>(*x);
                if (const auto s = mc->find("seed"); s != mc->end())
                    if (auto x = whole(*s, "mc.seed", 0))
                        m.mc.seed = *x;
                if (const auto a = mc->find("adaptive"); a != mc->end()) {
                    if (a->is_boolean())
                        m.mc.adaptive = a->get<bool>();
                    else
                        add("mc.adaptive", "expected true or false");
                }
                if (const auto d = mc->find("significant_digits"); d != mc->end())
                    if (auto x = whole(*d, "mc.significant_digits", 1))
                        m.mc.significant_digits = static_cast<int>(std::min<std::uint64_t>(*x, 99));
                if (const auto t = mc->find("max_trials"); t != mc->end())
                    if (auto x = whole(*t, "mc.max_trials", 1))
                        m.mc.max_trials = static_cast<std::size_t>(*x);
            }
        }
        if (const auto g = root.find("gum"); g != root.end()) {
            if (!g->is_object()) {
                add("gum", "expected an object such as {\"higher_order\": true}");
            } else {
                only(*g, "gum", {"higher_order"});
                if (const auto h = g->find("higher_order"); h != g->end()) {
                    if (h->is_boolean())
                        m.higher_order = h->get<bool>();
                    else
                        add("gum.higher_order", "expected true or false");
                }
            }
        }
        return m;
    }
};

json number_or_null(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

json interval(double low, double high) {
    return json::array({number_or_null(low), number_or_null(high)});
}

} // namespace

ParsedModel read_model_json(std::string_view text) {
    ParsedModel out;
    // Duplicate keys: nlohmann keeps the last one silently; a model must not.
    std::vector<std::set<std::string>> keys;
    std::vector<std::string> path;
    std::vector<ModelProblem> duplicates;
    std::string last_key;
    const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
        switch (event) {
        case json::parse_event_t::object_start:
            keys.emplace_back();
            path.push_back(last_key);
            break;
        case json::parse_event_t::object_end:
            if (!keys.empty())
                keys.pop_back();
            if (!path.empty())
                path.pop_back();
            break;
        case json::parse_event_t::key: {
            last_key = parsed.get<std::string>();
            if (!keys.empty() && !keys.back().insert(last_key).second) {
                std::string field;
                for (std::size_t i = 1; i < path.size(); ++i)
                    field += path[i] + ".";
                duplicates.push_back(
                    {field + last_key, -1, 0, 0, "appears twice in the same object: keep one"});
            }
            break;
        }
        default:
            break;
        }
        return true;
    };
    json root;
    try {
        root = json::parse(text.begin(), text.end(), callback, true, false);
    } catch (const json::parse_error& e) {
        const auto [line, column] = line_column(text, e.byte > 0 ? e.byte - 1 : 0);
        std::string what = e.what(); // "[json.exception…] parse error at line 3, column 5: …"
        if (const auto colon = what.find(": ", what.find("column")); colon != std::string::npos)
            what = what.substr(colon + 2);
        out.problems.push_back({"", -1, line, column, "not valid JSON: " + what});
        return out;
    } catch (const json::exception& e) { // e.g. a number beyond the range of a double
        std::string what = e.what();
        if (const auto close = what.find("] "); close != std::string::npos)
            what = what.substr(close + 2);
        out.problems.push_back({"", -1, 0, 0, "not valid JSON: " + what});
        return out;
    }
    Reader reader;
    UncertaintyModel m = reader.model(root);
    out.problems = std::move(duplicates);
    out.problems.insert(out.problems.end(), reader.problems.begin(), reader.problems.end());
    if (out.problems.empty()) {
        out.problems = check_model(m);
        if (out.problems.empty())
            out.model = std::move(m);
    }
    return out;
}

Result<UncertaintyModel> parse_model_json(std::string_view text, std::string_view source) {
    ParsedModel parsed = read_model_json(text);
    if (parsed.model)
        return std::move(*parsed.model);
    std::string m(source);
    m += parsed.problems.size() == 1 ? ": " : ":";
    for (const ModelProblem& p : parsed.problems)
        m += (parsed.problems.size() == 1 ? "" : "\n  ") + describe(p);
    return make_error(std::move(m));
}

std::string model_to_json(const UncertaintyModel& m) {
    json root;
    root["format"] = format_name;
    if (!m.title.empty())
        root["title"] = m.title;
    json outputs = json::object();
    for (const ModelOutput& o : m.outputs)
        outputs[o.name] = o.expression;
    root["outputs"] = std::move(outputs);
    json inputs = json::object();
    for (const ModelInputSpec& in : m.inputs) {
        json v;
        v["dist"] = distribution_file_name(in.distribution.kind);
        const auto names = distribution_parameters(in.distribution.kind);
        const auto values = distribution_parameter_values(in.distribution);
        for (std::size_t i = 0; i < names.size(); ++i)
            v[std::string(names[i])] = values[i];
        if (in.distribution.kind != DistributionKind::student_t && std::isfinite(in.dof))
            v["dof"] = in.dof;
        inputs[in.name] = std::move(v);
    }
    root["inputs"] = std::move(inputs);
    if (!m.correlations.empty()) {
        json c = json::array();
        for (const ModelCorrelation& k : m.correlations)
            c.push_back(json::array({k.first, k.second, k.r}));
        root["correlations"] = std::move(c);
    }
    root["coverage_probability"] = m.coverage_probability;
    json mc;
    mc["trials"] = m.mc.trials;
    mc["seed"] = m.mc.seed;
    if (m.mc.adaptive) {
        mc["adaptive"] = true;
        mc["max_trials"] = m.mc.max_trials;
    }
    if (m.mc.adaptive || m.mc.significant_digits != 2)
        mc["significant_digits"] = m.mc.significant_digits;
    root["mc"] = std::move(mc);
    if (m.higher_order)
        root["gum"] = json{{"higher_order", true}};
    return root.dump(2) + "\n";
}

std::string model_result_to_json(const UncertaintyModel& model, const ModelResult& r) {
    json root = json::object();
    for (std::size_t j = 0; j < r.outputs.size(); ++j) {
        const ModelOutputResult& o = r.outputs[j];
        const auto correlations = [&](const Eigen::MatrixXd& c) {
            json out = json::object();
            for (std::size_t k = 0; k < r.outputs.size(); ++k)
                if (k != j && c.rows() > static_cast<Eigen::Index>(std::max(j, k)))
                    out[model.outputs[k].name] = number_or_null(
                        c(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)));
            return out;
        };
        json gum{{"estimate", number_or_null(o.gum.estimate)},
                 {"u", number_or_null(o.gum.u)},
                 {"nu_eff", number_or_null(o.gum.nu_eff)},
                 {"k", number_or_null(o.gum.k)},
                 {"interval", interval(o.gum.interval_low, o.gum.interval_high)},
                 {"U", number_or_null(o.gum.U)},
                 {"coverage_probability", o.gum.coverage_probability},
                 {"higher_order", r.higher_order}};
        json mc{{"mean", number_or_null(o.mc.mean)},
                {"u", number_or_null(o.mc.u)},
                {"interval_symmetric",
                 interval(o.mc.interval_symmetric_low, o.mc.interval_symmetric_high)},
                {"interval_shortest",
                 interval(o.mc.interval_shortest_low, o.mc.interval_shortest_high)},
                {"trials", r.trials},
                {"seed", r.seed},
                {"coverage_probability", o.mc.coverage_probability},
                {"converged", r.converged}};
        if (r.outputs.size() > 1) {
            gum["correlations"] = correlations(r.gum_correlation);
            mc["correlations"] = correlations(r.mc_correlation);
        }
        json budget = json::array();
        for (const BudgetLine& b : o.gum.budget)
            budget.push_back(json{{"input", b.input},
                                  {"value", number_or_null(b.value)},
                                  {"u", number_or_null(b.u)},
                                  {"c", number_or_null(b.c)},
                                  {"contribution", number_or_null(b.contribution)},
                                  {"share", number_or_null(b.share)}});
        json validation{{"delta", number_or_null(o.validation.delta)},
                        {"d_low", number_or_null(o.validation.d_low)},
                        {"d_high", number_or_null(o.validation.d_high)},
                        {"significant_digits", model.mc.significant_digits}};
        if (!o.validation.note.empty())
            validation["note"] = o.validation.note;
        root[model.outputs[j].name] = json{{"gum", std::move(gum)},
                                           {"mc", std::move(mc)},
                                           {"gum_validated", o.validation.validated},
                                           {"validation", std::move(validation)},
                                           {"budget", std::move(budget)}};
    }
    return root.dump(2) + "\n";
}

} // namespace triaxcal::engine
