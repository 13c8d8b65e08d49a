// The text layer shared by the CSV tables of FORMATS.md §8 (plane characterisation, reference
// accelerometer): a format line `# <tag> key=value ...`, a column header line, then one
// comma-separated row per line. Private to core/rig; the typed readers sit on top of it.
//
// Lexical rules, the same for every table so that every writer's output reads back:
// - lines end in "\n" or "\r\n"; a UTF-8 byte-order mark before the first line is skipped;
// - blank lines, and lines starting with '#' after the format line, are ignored;
// - format line values are bare (no spaces) or double-quoted with \" and \\ escapes, so a
//   reference model such as "B&K 8305" survives; keys are [A-Za-z0-9_.-]+ and unique;
// - fields are trimmed of spaces and tabs; quoted CSV fields are not part of the format;
// - control characters (other than tab) anywhere in the format line or the column header
//   are refused, since no writer produces them and they hide mistakes.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QDate>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace triaxcal::rig::formats {

struct TableRow {
    int line = 0;                         ///< 1-based line number in the file
    std::vector<std::string_view> fields; ///< views into the parsed text, trimmed
};

struct TextTable {
    int format_line = 0;
    std::vector<std::pair<std::string, std::string>> keys; ///< format line key=value, in order
    int column_line = 0;
    std::vector<std::string> columns; ///< trimmed names, unique
    std::vector<TableRow> rows;       ///< each with exactly columns.size() fields
};

/// Splits `text` into a table whose format line carries `tag` (e.g. "triaxcal-plane/1").
/// Errors name `source` and the line, and say what was expected.
Result<TextTable> parse_text_table(std::string_view text, std::string_view tag,
                                   const std::string& source);

/// The value of a format-line key, or nullptr.
const std::string* find_key(const TextTable& table, std::string_view key);

/// Index of a column by exact name, or nullopt.
std::optional<std::size_t> find_column(const TextTable& table, std::string_view name);

/// "<source>: line N, column \"name\": expected <expected>, got \"<got>\"".
Error field_error(const std::string& source, int line, std::string_view column,
                  std::string_view expected, std::string_view got);
/// "<source>: line N, key \"name\": expected <expected>, got \"<got>\"".
Error key_error(const std::string& source, int line, std::string_view key,
                std::string_view expected, std::string_view got);

/// A finite decimal number ("1", "-0.5", "+2e-3"); nullopt for anything else, including
/// "inf", "nan", hex, or values that overflow a double.
std::optional<double> parse_finite(std::string_view text);

/// A strict ISO 8601 calendar date, YYYY-MM-DD, that exists (no 2026-02-30).
std::optional<QDate> parse_iso_date(std::string_view text);
std::string format_iso_date(const QDate& date);

/// The shortest text that reads back as exactly `v` (std::to_chars).
std::string format_number(double v);
/// `v` with at most `digits` significant digits, trailing zeros dropped (%g style).
std::string format_number(double v, int digits);

/// Quotes a format-line value when it needs it; nullopt if it holds a control character or a
/// line break, which the format cannot carry.
std::optional<std::string> format_key_value(std::string_view value);

/// Frequencies within 1e-9 (relative) of each other are the same tabulated frequency, as in
/// the engine's plane interpolation: a frequency computed as 2·40 must find the row at 80, and
/// a table may not hold two rows the engine would take for one.
inline bool same_frequency(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

/// Phases in the tables are degrees within one turn either way; anything larger is a mistake
/// (a unit slip or a typo), not a measurement.
inline bool valid_phase(double deg) {
    return deg >= -360.0 && deg <= 360.0;
}

/// Whether `key` is a valid format-line key.
bool is_valid_key(std::string_view key);

/// Text from a file made safe and short for an error message: control bytes as \xNN, at most
/// 60 bytes, so a binary file does not flood the terminal.
std::string for_message(std::string_view text);

/// Joins `items` with ", " for messages.
std::string join(const std::vector<std::string>& items);

} // namespace triaxcal::rig::formats
