// The text layer of the FORMATS.md §8 tables (see table_text.hpp for the rules).
#include "table_text.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

namespace triaxcal::rig::formats {
namespace {

bool is_blank(char c) {
    return c == ' ' || c == '\t';
}

bool is_control(unsigned char c) {
    return (c < 0x20 && c != '\t') || c == 0x7F;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_blank(s.front())) {
        s.remove_prefix(1);
    }
    while (!s.empty() && is_blank(s.back())) {
        s.remove_suffix(1);
    }
    return s;
}

std::string hex_byte(char c) {
    std::array<char, 8> buf{};
    std::snprintf(buf.data(), buf.size(), "0x%02X", static_cast<unsigned char>(c));
    return buf.data();
}

} // namespace

std::string for_message(std::string_view s) {
    constexpr std::size_t max_bytes = 60;
    std::string out;
    for (std::size_t i = 0; i < s.size() && i < max_bytes; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (is_control(c)) {
            out += "\\x" + hex_byte(static_cast<char>(c)).substr(2);
        } else {
            out += static_cast<char>(c);
        }
    }
    if (s.size() > max_bytes) {
        out += "...";
    }
    return out;
}

namespace {

std::string at_line(const std::string& source, int line) {
    return source + ": line " + std::to_string(line);
}

// Lines of the text with their 1-based numbers, "\r\n" and "\n" endings removed.
struct Line {
    int number = 0;
    std::string_view text;
};

std::vector<Line> split_lines(std::string_view text) {
    constexpr std::string_view bom = "\xEF\xBB\xBF";
    if (text.substr(0, bom.size()) == bom) {
        text.remove_prefix(bom.size());
    }
    std::vector<Line> lines;
    int number = 1;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        if (!line.empty() && line.back() == '\r') {
            line.remove_suffix(1);
        }
        lines.push_back({number, line});
        if (end == std::string_view::npos) {
            break;
        }
        text.remove_prefix(end + 1);
        ++number;
    }
    return lines;
}

std::vector<std::string_view> split_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    for (;;) {
        const std::size_t comma = line.find(',');
        fields.push_back(trim(line.substr(0, comma)));
        if (comma == std::string_view::npos) {
            return fields;
        }
        line.remove_prefix(comma + 1);
    }
}

std::optional<std::size_t> first_control(std::string_view s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (is_control(static_cast<unsigned char>(s[i]))) {
            return i;
        }
    }
    return std::nullopt;
}

// The key=value pairs after the tag on the format line.
Result<std::vector<std::pair<std::string, std::string>>> parse_keys(std::string_view rest,
                                                                    const std::string& where) {
    std::vector<std::pair<std::string, std::string>> keys;
    std::set<std::string, std::less<>> seen;
    for (;;) {
        rest = trim(rest);
        if (rest.empty()) {
            return keys;
        }
        const std::size_t token_end = std::min(rest.find_first_of(" \t"), rest.size());
        const std::size_t eq = rest.find('=');
        if (eq == std::string_view::npos || eq > token_end || eq == 0) {
            return make_error(where + ": expected key=value after the format tag, got \"" +
                              for_message(rest.substr(0, token_end)) + "\"");
        }
        std::string key(rest.substr(0, eq));
        if (!is_valid_key(key)) {
            return make_error(where + ": \"" + for_message(key) +
                              "\" is not a valid key (letters, digits, '_', '-', '.')");
        }
        rest.remove_prefix(eq + 1);
        std::string value;
        if (!rest.empty() && rest.front() == '"') {
            std::size_t i = 1;
            bool closed = false;
            for (; i < rest.size(); ++i) {
                const char c = rest[i];
                if (c == '"') {
                    closed = true;
                    break;
                }
                if (c == '\\') {
                    if (i + 1 < rest.size() && (rest[i + 1] == '"' || rest[i + 1] == '\\')) {
                        value += rest[++i];
                        continue;
                    }
                    return make_error(
                        where + ", key \"" + key +
                        "\": only \\\" and \\\\ may follow a backslash inside quotes");
                }
                value += c;
            }
            if (!closed) {
                return make_error(where + ", key \"" + key +
                                  "\": the quoted value has no closing '\"'");
            }
            rest.remove_prefix(i + 1);
            if (!rest.empty() && !is_blank(rest.front())) {
                return make_error(where + ", key \"" + key +
                                  "\": expected a space after the closing '\"'");
            }
        } else {
            const std::size_t end = std::min(rest.find_first_of(" \t"), rest.size());
            value = std::string(rest.substr(0, end));
            rest.remove_prefix(end);
        }
        if (!seen.insert(key).second) {
            return make_error(where + ", key \"" + key + "\": given twice; keep one");
        }
        keys.emplace_back(std::move(key), std::move(value));
    }
}

} // namespace

bool is_valid_key(std::string_view key) {
    return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-' || c == '.';
    });
}

Result<TextTable> parse_text_table(std::string_view text, std::string_view tag,
                                   const std::string& source) {
    const std::string example = "\"# " + std::string(tag) + " key=value ...\"";
    const std::vector<Line> lines = split_lines(text);
    auto it = std::find_if(lines.begin(), lines.end(),
                           [](const Line& l) { return !trim(l.text).empty(); });
    if (it == lines.end()) {
        return make_error(source + ": is empty; expected the format line " + example +
                          ", a column header line and rows");
    }
    TextTable table;
    table.format_line = it->number;
    const std::string where = at_line(source, it->number);
    const std::string_view format_line = trim(it->text);
    if (const auto bad = first_control(format_line)) {
        return make_error(where + ": control character " + hex_byte(format_line[*bad]) +
                          " in the format line; expected printable text");
    }
    if (format_line.front() != '#') {
        return make_error(where + ": expected the format line " + example + " first, got \"" +
                          for_message(format_line) + "\"");
    }
    std::string_view rest = trim(format_line.substr(1));
    const std::size_t tag_end = std::min(rest.find_first_of(" \t"), rest.size());
    const std::string_view got_tag = rest.substr(0, tag_end);
    if (got_tag != tag) {
        return make_error(where + ": expected the format tag " + std::string(tag) + " (" + example +
                          "), got \"" + for_message(got_tag) + "\"");
    }
    auto keys = parse_keys(rest.substr(tag_end), where);
    if (!keys) {
        return keys.error();
    }
    table.keys = std::move(*keys);

    // The column header: the next line that is neither blank nor a comment.
    for (++it; it != lines.end(); ++it) {
        const std::string_view t = trim(it->text);
        if (!t.empty() && t.front() != '#') {
            break;
        }
    }
    if (it == lines.end()) {
        return make_error(source + ": ends after the format line; expected a column header "
                                   "line and rows");
    }
    table.column_line = it->number;
    const std::string header_where = at_line(source, it->number);
    if (const auto bad = first_control(it->text)) {
        return make_error(header_where + ": control character " + hex_byte(it->text[*bad]) +
                          " in the column header; expected printable column names");
    }
    std::set<std::string_view> seen;
    for (const std::string_view name : split_fields(it->text)) {
        if (name.empty()) {
            return make_error(header_where + ", column " +
                              std::to_string(table.columns.size() + 1) +
                              ": empty column name; expected a header line naming every column");
        }
        if (parse_finite(name)) {
            return make_error(header_where +
                              ": expected the column header line (names such as "
                              "frequency_hz), found the number \"" +
                              for_message(name) + "\"");
        }
        if (!seen.insert(name).second) {
            return make_error(header_where + ": column \"" + for_message(name) +
                              "\" appears twice; name each column once");
        }
        table.columns.emplace_back(name);
    }

    for (++it; it != lines.end(); ++it) {
        const std::string_view t = trim(it->text);
        if (t.empty() || t.front() == '#') {
            continue;
        }
        TableRow row{it->number, split_fields(it->text)};
        if (row.fields.size() != table.columns.size()) {
            return make_error(
                at_line(source, it->number) + ": " + std::to_string(row.fields.size()) +
                " fields; expected " + std::to_string(table.columns.size()) +
                " as in the column header on line " + std::to_string(table.column_line));
        }
        table.rows.push_back(std::move(row));
    }
    return table;
}

const std::string* find_key(const TextTable& table, std::string_view key) {
    for (const auto& [k, v] : table.keys) {
        if (k == key) {
            return &v;
        }
    }
    return nullptr;
}

std::optional<std::size_t> find_column(const TextTable& table, std::string_view name) {
    const auto it = std::find(table.columns.begin(), table.columns.end(), name);
    if (it == table.columns.end()) {
        return std::nullopt;
    }
    return static_cast<std::size_t>(it - table.columns.begin());
}

Error field_error(const std::string& source, int line, std::string_view column,
                  std::string_view expected, std::string_view got) {
    return make_error(
        at_line(source, line) + ", column \"" + std::string(column) + "\": expected " +
        std::string(expected) + ", got " +
        (got.empty() ? std::string("an empty field") : "\"" + for_message(got) + "\""));
}

Error key_error(const std::string& source, int line, std::string_view key,
                std::string_view expected, std::string_view got) {
    return make_error(
        at_line(source, line) + ", key \"" + std::string(key) + "\": expected " +
        std::string(expected) + ", got " +
        (got.empty() ? std::string("an empty value") : "\"" + for_message(got) + "\""));
}

std::optional<double> parse_finite(std::string_view text) {
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);
        if (text.empty() || text.front() == '-' || text.front() == '+') {
            return std::nullopt;
        }
    }
    if (text.empty()) {
        return std::nullopt;
    }
    double v = 0.0;
    const auto [end, ec] =
        std::from_chars(text.data(), text.data() + text.size(), v, std::chars_format::general);
    if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

std::optional<QDate> parse_iso_date(std::string_view text) {
    if (text.size() != 10 || text[4] != '-' || text[7] != '-') {
        return std::nullopt;
    }
    auto number = [&](std::size_t at, std::size_t n) -> std::optional<int> {
        int v = 0;
        for (std::size_t i = at; i < at + n; ++i) {
            if (text[i] < '0' || text[i] > '9') {
                return std::nullopt;
            }
            v = v * 10 + (text[i] - '0');
        }
        return v;
    };
    const auto y = number(0, 4), m = number(5, 2), d = number(8, 2);
    if (!y || !m || !d) {
        return std::nullopt;
    }
    const QDate date(*y, *m, *d);
    if (!date.isValid()) {
        return std::nullopt;
    }
    return date;
}

std::string format_iso_date(const QDate& date) {
    return date.toString(Qt::ISODate).toStdString();
}

std::string format_number(double v) {
    std::array<char, 64> buf{};
    const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return ec == std::errc{} ? std::string(buf.data(), end) : std::string("nan");
}

std::string format_number(double v, int digits) {
    std::array<char, 64> buf{};
    const auto [end, ec] =
        std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, digits);
    return ec == std::errc{} ? std::string(buf.data(), end) : std::string("nan");
}

std::optional<std::string> format_key_value(std::string_view value) {
    if (first_control(value)) {
        return std::nullopt;
    }
    const bool needs_quotes = value.empty() ||
                              value.find_first_of(" \t") != std::string_view::npos ||
                              value.front() == '"';
    if (!needs_quotes) {
        return std::string(value);
    }
    std::string out = "\"";
    for (const char c : value) {
        if (c == '"' || c == '\\') {
            out += '\\';
        }
        out += c;
    }
    out += '"';
    return out;
}

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& s : items) {
        out += (out.empty() ? "" : ", ") + s;
    }
    return out;
}

} // namespace triaxcal::rig::formats
