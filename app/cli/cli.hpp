// Shared plumbing of triaxcal-cli's commands: the context every command gets (output streams,
// --json, --db), exit codes of FORMATS.md §1, and option parsing helpers.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QTextStream>

#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>

namespace triaxcal::cli {

/// FORMATS.md §1: 0 success, 1 the work failed, 2 bad usage or bad input.
enum ExitCode : int { exit_success = 0, exit_work_failed = 1, exit_bad_input = 2 };

struct Context {
    QString command;   ///< e.g. "fit"
    QStringList args;  ///< the command's own arguments (global options removed)
    bool json = false; ///< --json: machine-readable JSON on stdout
    QString db_path;   ///< --db PATH (empty: the per-user default)
    QTextStream& out;
    QTextStream& err;
};

inline QString to_qstring(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

/// Prints "triaxcal-cli <command>: <message>" on stderr and returns the exit code.
int fail(Context& context, int code, const QString& message);

/// Prints a JSON object (indented) on stdout.
void print_json(Context& context, const QJsonObject& object);

/// Parses the command's arguments with `parser` (which gets --help added); on a usage error
/// prints it and returns the exit code to return, otherwise nothing.
std::optional<int> parse_command_line(Context& context, QCommandLineParser& parser);

/// A finite number from option `name`, or an error message naming the option.
std::optional<double> number_option(const QCommandLineParser& parser, const QString& name,
                                    QString& error);

/// A whole number of at least `minimum` from option `name` (std::int64_t or std::uint64_t, the
/// whole range of either), or an error message naming the option.
template <class Integer>
std::optional<Integer> whole_number_option(const QCommandLineParser& parser, const QString& name,
                                           Integer minimum, QString& error) {
    static_assert(std::is_same_v<Integer, std::int64_t> || std::is_same_v<Integer, std::uint64_t>);
    if (!parser.isSet(name)) {
        return std::nullopt;
    }
    bool ok = false;
    const QString text = parser.value(name);
    Integer v = 0;
    if constexpr (std::is_signed_v<Integer>) {
        v = text.toLongLong(&ok);
    } else {
        v = text.toULongLong(&ok);
    }
    if (!ok || v < minimum) {
        error = QStringLiteral("--%1: expected a whole number of at least %2, got '%3'")
                    .arg(name)
                    .arg(minimum)
                    .arg(text);
        return std::nullopt;
    }
    return v;
}

/// The database named by --db, or the per-user default (store::default_database_path(), the
/// one the desktop application opens too), created on first use with its folder.
Result<store::Database> open_database(const Context& context);
/// The path open_database() opens.
QString database_path(const Context& context);

int run_fit(Context& context);
int run_correct(Context& context);
int run_mems(Context& context);
int run_demo(Context& context);
int run_analyze(Context& context);
int run_db(Context& context);
int run_verify(Context& context);
int run_certificate(Context& context);
int run_uncertainty(Context& context);

} // namespace triaxcal::cli
