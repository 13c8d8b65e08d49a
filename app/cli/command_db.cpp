// `triaxcal-cli db check | backup FILE [--hard-link] | audit [filters]` (FORMATS.md §1,
// docs/database.md): the integrity and audit-chain check, the online backup and the audit trail
// listing, as thin front ends over core/store's check(), backup(), list_audit() and
// verify_audit_chain().
//
// None of them creates a database: a --db that does not exist is bad input (exit 2, naming the
// path), since a freshly created empty database would "pass" a check it was never meant for.
// Exit status: 0 the database is sound (info findings allowed), 1 damage found or the work
// failed, 2 bad usage (missing FILE, a backup target that exists, a database that cannot be
// opened).
//
// JSON shapes (extensions are optional fields, FORMATS.md):
//  check:  {"ok", "database", "audit_rows", "raw_records", "audit_head_hash",
//           "counts": {"error","warning","info"},
//           "findings": [{"severity","code","message","table","row_id","sha256"}]}
//          (table, row_id, sha256 are null when the finding has none)
//  backup: {"ok", "source", "database_path", "raw_path", "raw_files_copied",
//           "raw_files_linked", "raw_mode", "check": <the copy's check, as above>}
//  audit:  {"database", "chain_ok", "chain_rows", "audit_head_hash",
//           "chain_problems": [{"id","message"}],
//           "entries": [{"id","at","user_id","user_name","action","table","row_id",
//                        "old_value","new_value","reason","prev_hash","hash"}]}
//          old_value/new_value are the stored JSON texts parsed (null when absent); a text that
//          is not a JSON object or array, or that holds an integer beyond 64 bits (which Qt would
//          round), is given as the stored string, never reinterpreted.
#include "cli.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/check.hpp>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace triaxcal::cli {

namespace {

const char* const db_usage =
    "Usage: triaxcal-cli [--db PATH] [--json] db check\n"
    "       triaxcal-cli [--db PATH] [--json] db backup FILE [--hard-link]\n"
    "       triaxcal-cli [--db PATH] [--json] db audit [--table NAME] [--row ID] [--after ID]\n"
    "                                                 [--limit N] [--newest-first] [--values]\n";

QJsonValue text_or_null(const std::string& text) {
    return text.empty() ? QJsonValue() : QJsonValue(QString::fromStdString(text));
}

QJsonValue id_or_null(const std::optional<std::int64_t>& id) {
    return id ? QJsonValue(static_cast<qint64>(*id)) : QJsonValue();
}

/// The opened database, or an error naming the path. Never creates a file.
Result<store::Database> open_existing(const Context& context) {
    store::DatabaseOptions options;
    options.create = false;
    const QString path = database_path(context);
    auto db = store::Database::open(path, options);
    if (!db && !QFileInfo::exists(path)) {
        return make_error(db.error().message +
                          "; give an existing database with --db PATH (the db commands never "
                          "create one)");
    }
    return db;
}

/// Parses the subcommand's options; `positionals` is how many arguments must follow the
/// subcommand's name. Returns an exit code when the command is done (usage error or --help).
std::optional<int> parse_sub(Context& context, QCommandLineParser& parser, const QString& name,
                             qsizetype positionals, const QString& positional_help) {
    if (auto code = parse_command_line(context, parser)) {
        return code;
    }
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != positionals + 1) {
        if (pos.size() <= positionals) {
            return fail(
                context, exit_bad_input,
                QStringLiteral("db %1 needs %2 (see db %1 --help)").arg(name, positional_help));
        }
        return fail(context, exit_bad_input,
                    QStringLiteral("db %1 takes %2, got also '%3' (see db %1 --help)")
                        .arg(name,
                             positionals == 0 ? QStringLiteral("no arguments besides its options")
                                              : positional_help,
                             pos.mid(positionals + 1).join(QLatin1Char(' '))));
    }
    return std::nullopt;
}

// ----------------------------------------------------------------------------- check

QJsonObject check_json(const store::CheckReport& report, const QString& database) {
    QJsonArray findings;
    for (const store::Finding& f : report.findings) {
        findings.append(QJsonObject{
            {QStringLiteral("severity"), to_qstring(store::to_string(f.severity))},
            {QStringLiteral("code"), QString::fromStdString(f.code)},
            {QStringLiteral("message"), QString::fromStdString(f.message)},
            {QStringLiteral("table"), text_or_null(f.table)},
            {QStringLiteral("row_id"), id_or_null(f.row_id)},
            {QStringLiteral("sha256"), text_or_null(f.sha256)},
        });
    }
    return QJsonObject{
        {QStringLiteral("ok"), report.ok()},
        {QStringLiteral("database"), database},
        {QStringLiteral("audit_rows"), static_cast<qint64>(report.audit_rows)},
        {QStringLiteral("raw_records"), static_cast<qint64>(report.raw_records)},
        {QStringLiteral("audit_head_hash"), QString::fromStdString(report.audit_head_hash)},
        {QStringLiteral("counts"),
         QJsonObject{
             {QStringLiteral("error"), static_cast<qint64>(report.count(store::Severity::error))},
             {QStringLiteral("warning"),
              static_cast<qint64>(report.count(store::Severity::warning))},
             {QStringLiteral("info"), static_cast<qint64>(report.count(store::Severity::info))},
         }},
        {QStringLiteral("findings"), findings},
    };
}

void print_check_text(QTextStream& s, const store::CheckReport& report, const QString& database,
                      const QString& indent = {}) {
    s << indent << database << ": " << report.audit_rows << " audit rows and " << report.raw_records
      << " raw records verified; audit head hash " << QString::fromStdString(report.audit_head_hash)
      << '\n';
    for (const store::Finding& f : report.findings) {
        s << indent << "  " << to_qstring(store::to_string(f.severity)) << ' '
          << QString::fromStdString(f.code);
        if (!f.table.empty()) {
            s << ' ' << QString::fromStdString(f.table);
            if (f.row_id) {
                s << " row " << *f.row_id;
            }
        }
        if (!f.sha256.empty()) {
            s << " sha256 " << QString::fromStdString(f.sha256);
        }
        s << ": " << QString::fromStdString(f.message) << '\n';
    }
    s << indent << (report.ok() ? "OK" : "DAMAGED") << ": " << report.count(store::Severity::error)
      << " error(s), " << report.count(store::Severity::warning) << " warning(s), "
      << report.count(store::Severity::info) << " information finding(s)\n";
    s.flush();
}

QString error_summary(const store::CheckReport& report) {
    QStringList codes;
    for (const store::Finding& f : report.findings) {
        const QString code = QString::fromStdString(f.code);
        if (f.severity == store::Severity::error && !codes.contains(code)) {
            codes << code;
        }
    }
    return QStringLiteral("%1 error finding(s) (%2)")
        .arg(report.count(store::Severity::error))
        .arg(codes.join(QStringLiteral(", ")));
}

int run_check(Context& context) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Checks the database (SQLite integrity and foreign keys, protective triggers, the audit "
        "chain, rows against their audit entries) and every raw record it refers to. Exit "
        "status 0 when nothing is damaged (information findings such as orphan raw files are "
        "allowed), 1 when anything is."));
    parser.addPositionalArgument(QStringLiteral("check"), QStringLiteral("The subcommand."));
    if (auto code = parse_sub(context, parser, QStringLiteral("check"), 0, {})) {
        return *code;
    }
    auto db = open_existing(context);
    if (!db) {
        return fail(context, exit_bad_input, QString::fromStdString(db.error().message));
    }
    const QString path = QFileInfo(db->path()).absoluteFilePath();
    const auto report = store::check(*db);
    if (!report) {
        return fail(context, exit_work_failed,
                    QStringLiteral("the check of %1 could not run: %2")
                        .arg(path, QString::fromStdString(report.error().message)));
    }
    if (context.json) {
        print_json(context, check_json(*report, path));
    } else {
        print_check_text(context.out, *report, path);
    }
    if (!report->ok()) {
        return fail(context, exit_work_failed,
                    QStringLiteral("%1 has %2; see the findings for what to do")
                        .arg(path, error_summary(*report)));
    }
    return exit_success;
}

// ----------------------------------------------------------------------------- backup

int run_backup(Context& context) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Online backup: a consistent copy of the database (VACUUM INTO, while others may keep "
        "writing) at FILE, its raw records in FILE.raw, then the check of the copy. Never "
        "overwrites: FILE and FILE.raw must not exist."));
    parser.addPositionalArgument(QStringLiteral("backup"), QStringLiteral("The subcommand."));
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("The copy to create (its folder is created)."));
    parser.addOption({QStringLiteral("hard-link"),
                      QStringLiteral("Hard-link the raw records instead of copying them "
                                     "(instant, but on the same disk; copies across "
                                     "filesystems).")});
    if (auto code = parse_sub(context, parser, QStringLiteral("backup"), 1,
                              QStringLiteral("the backup FILE to create"))) {
        return *code;
    }
    const QString target = parser.positionalArguments().at(1);
    if (target.isEmpty()) {
        return fail(context, exit_bad_input, QStringLiteral("db backup: FILE is empty"));
    }
    for (const QString& existing : {target, target + QStringLiteral(".raw")}) {
        if (QFileInfo::exists(existing)) {
            return fail(context, exit_bad_input,
                        QStringLiteral("%1 already exists; a backup never overwrites anything: "
                                       "give a new FILE (e.g. one named by the date) or remove "
                                       "the old backup first")
                            .arg(QFileInfo(existing).absoluteFilePath()));
        }
    }
    auto db = open_existing(context);
    if (!db) {
        return fail(context, exit_bad_input, QString::fromStdString(db.error().message));
    }
    const QString source = QFileInfo(db->path()).absoluteFilePath();
    store::BackupOptions options;
    const bool hard_link = parser.isSet(QStringLiteral("hard-link"));
    options.raw = hard_link ? store::RawCopyMode::hard_link : store::RawCopyMode::copy;
    const auto report = store::backup(*db, target, options);
    if (!report) {
        return fail(context, exit_work_failed, QString::fromStdString(report.error().message));
    }
    const store::CheckReport& copy = report->copy_check;
    if (context.json) {
        print_json(
            context,
            QJsonObject{
                {QStringLiteral("ok"), copy.ok()},
                {QStringLiteral("source"), source},
                {QStringLiteral("database_path"), report->database_path},
                {QStringLiteral("raw_path"), report->raw_path},
                {QStringLiteral("raw_files_copied"), static_cast<qint64>(report->raw_files_copied)},
                {QStringLiteral("raw_files_linked"), static_cast<qint64>(report->raw_files_linked)},
                {QStringLiteral("raw_mode"),
                 hard_link ? QStringLiteral("hard_link") : QStringLiteral("copy")},
                {QStringLiteral("check"), check_json(copy, report->database_path)},
            });
    } else {
        QTextStream& s = context.out;
        s << "Backed up " << source << " to " << report->database_path << '\n'
          << "  raw records in " << report->raw_path << ": " << report->raw_files_copied
          << " copied, " << report->raw_files_linked << " hard-linked\n"
          << "  check of the copy:\n";
        print_check_text(s, copy, report->database_path, QStringLiteral("    "));
    }
    // backup() already refuses a copy that fails its check; this guards the contract anyway.
    if (!copy.ok()) {
        return fail(context, exit_work_failed,
                    QStringLiteral("the copy %1 does not pass its check: %2")
                        .arg(report->database_path, error_summary(copy)));
    }
    return exit_success;
}

// ----------------------------------------------------------------------------- audit

/// Whether the JSON text holds an integer literal outside the 64-bit range: QJsonDocument would
/// read it as a double and print it rounded.
bool has_inexact_integer(std::string_view text) {
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                in_string = false;
            }
            continue;
        }
        if (c == '"') {
            in_string = true;
            continue;
        }
        if (c != '-' && (c < '0' || c > '9')) {
            continue;
        }
        std::size_t end = i + 1;
        bool integer = true;
        while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) ||
                                     std::strchr(".eE+-", text[end]) != nullptr)) {
            integer = integer && std::isdigit(static_cast<unsigned char>(text[end]));
            ++end;
        }
        if (integer) {
            std::int64_t value = 0;
            const auto [ptr, ec] = std::from_chars(text.data() + i, text.data() + end, value);
            if (ec == std::errc::result_out_of_range) {
                return true;
            }
        }
        i = end - 1;
    }
    return false;
}

/// A stored JSON value: parsed when it is an object or array, else the text itself (a scalar,
/// text QJsonDocument cannot read, or an integer it would round), so nothing is silently
/// changed or dropped.
QJsonValue stored_json(const std::optional<std::string>& text) {
    if (!text) {
        return {};
    }
    if (has_inexact_integer(*text)) {
        return QString::fromStdString(*text);
    }
    const QByteArray bytes = QByteArray::fromStdString(*text);
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    if (error.error == QJsonParseError::NoError) {
        if (doc.isObject()) {
            return doc.object();
        }
        if (doc.isArray()) {
            return doc.array();
        }
    }
    return QString::fromStdString(*text);
}

QJsonObject entry_json(const store::AuditEntry& e) {
    return QJsonObject{
        {QStringLiteral("id"), static_cast<qint64>(e.id)},
        {QStringLiteral("at"), QString::fromStdString(e.at)},
        {QStringLiteral("user_id"), id_or_null(e.user_id)},
        {QStringLiteral("user_name"), QString::fromStdString(e.user_name)},
        {QStringLiteral("action"), QString::fromStdString(e.action)},
        {QStringLiteral("table"), QString::fromStdString(e.table_name)},
        {QStringLiteral("row_id"), id_or_null(e.row_id)},
        {QStringLiteral("old_value"), stored_json(e.old_value)},
        {QStringLiteral("new_value"), stored_json(e.new_value)},
        {QStringLiteral("reason"), QString::fromStdString(e.reason)},
        {QStringLiteral("prev_hash"), QString::fromStdString(e.prev_hash)},
        {QStringLiteral("hash"), QString::fromStdString(e.hash)},
    };
}

int run_audit(Context& context) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Lists the audit trail (who changed what, when, from which value to which, and why) and "
        "verifies its hash chain over all rows. Exit status 1 when the chain does not verify."));
    parser.addPositionalArgument(QStringLiteral("audit"), QStringLiteral("The subcommand."));
    parser.addOption({QStringLiteral("table"),
                      QStringLiteral("Only rows about this table (e.g. devices, points)."),
                      QStringLiteral("NAME")});
    parser.addOption({QStringLiteral("row"),
                      QStringLiteral("Only rows about this row id (with --table: the history "
                                     "of one record)."),
                      QStringLiteral("ID")});
    parser.addOption({QStringLiteral("after"), QStringLiteral("Only audit rows after this id."),
                      QStringLiteral("ID")});
    parser.addOption({QStringLiteral("limit"), QStringLiteral("At most N rows (0: all)."),
                      QStringLiteral("N"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("newest-first"), QStringLiteral("Newest rows first.")});
    parser.addOption({QStringLiteral("values"),
                      QStringLiteral("Text output: also print the old and new values.")});
    if (auto code = parse_sub(context, parser, QStringLiteral("audit"), 0, {})) {
        return *code;
    }
    QString error;
    store::AuditFilter filter;
    if (parser.isSet(QStringLiteral("table"))) {
        filter.table_name = parser.value(QStringLiteral("table")).toStdString();
    }
    filter.row_id = whole_number_option<std::int64_t>(parser, QStringLiteral("row"), 1, error);
    filter.after_id = whole_number_option<std::int64_t>(parser, QStringLiteral("after"), 0, error);
    const auto limit = whole_number_option<std::int64_t>(parser, QStringLiteral("limit"), 0, error);
    if (!error.isEmpty()) {
        return fail(context, exit_bad_input, error);
    }
    filter.limit = static_cast<std::size_t>(limit.value_or(0));
    filter.newest_first = parser.isSet(QStringLiteral("newest-first"));

    auto db = open_existing(context);
    if (!db) {
        return fail(context, exit_bad_input, QString::fromStdString(db.error().message));
    }
    const QString path = QFileInfo(db->path()).absoluteFilePath();
    const auto entries = store::list_audit(*db, filter);
    if (!entries) {
        return fail(context, exit_work_failed, QString::fromStdString(entries.error().message));
    }
    const auto chain = store::verify_audit_chain(db->connection());
    if (!chain) {
        return fail(context, exit_work_failed, QString::fromStdString(chain.error().message));
    }
    const bool chain_ok = chain->problems.empty();
    if (context.json) {
        QJsonArray rows;
        for (const store::AuditEntry& e : *entries) {
            rows.append(entry_json(e));
        }
        QJsonArray problems;
        for (const store::AuditChainProblem& p : chain->problems) {
            problems.append(
                QJsonObject{{QStringLiteral("id"), static_cast<qint64>(p.id)},
                            {QStringLiteral("message"), QString::fromStdString(p.message)}});
        }
        print_json(context, QJsonObject{
                                {QStringLiteral("database"), path},
                                {QStringLiteral("chain_ok"), chain_ok},
                                {QStringLiteral("chain_rows"), static_cast<qint64>(chain->rows)},
                                {QStringLiteral("audit_head_hash"),
                                 QString::fromStdString(chain->head_hash)},
                                {QStringLiteral("chain_problems"), problems},
                                {QStringLiteral("entries"), rows},
                            });
    } else {
        QTextStream& s = context.out;
        const bool values = parser.isSet(QStringLiteral("values"));
        for (const store::AuditEntry& e : *entries) {
            s << '#' << e.id << ' ' << QString::fromStdString(e.at) << ' '
              << QString::fromStdString(e.user_name);
            if (e.user_id) {
                s << " (user " << *e.user_id << ')';
            }
            s << ' ' << QString::fromStdString(e.action) << ' '
              << QString::fromStdString(e.table_name);
            if (e.row_id) {
                s << '/' << *e.row_id;
            }
            s << ": " << QString::fromStdString(e.reason) << '\n';
            if (values) {
                s << "    old: " << QString::fromStdString(e.old_value.value_or("null")) << '\n'
                  << "    new: " << QString::fromStdString(e.new_value.value_or("null")) << '\n';
            }
        }
        s << entries->size() << " row(s) listed; audit chain of " << chain->rows << " row(s) "
          << (chain_ok ? QStringLiteral("verifies") : QStringLiteral("DOES NOT VERIFY"))
          << ", head hash " << QString::fromStdString(chain->head_hash) << '\n';
        for (const store::AuditChainProblem& p : chain->problems) {
            s << "  row " << p.id << ": " << QString::fromStdString(p.message) << '\n';
        }
        s.flush();
    }
    if (!chain_ok) {
        return fail(context, exit_work_failed,
                    QStringLiteral("the audit trail of %1 does not verify at row %2: it was "
                                   "tampered with; run db check and compare with a backup")
                        .arg(path)
                        .arg(chain->problems.front().id));
    }
    return exit_success;
}

} // namespace

int run_db(Context& context) {
    const QString sub = context.args.isEmpty() ? QString() : context.args.front();
    if (sub == QLatin1String("check")) {
        return run_check(context);
    }
    if (sub == QLatin1String("backup")) {
        return run_backup(context);
    }
    if (sub == QLatin1String("audit")) {
        return run_audit(context);
    }
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        context.out << db_usage;
        context.out.flush();
        return exit_success;
    }
    context.err << db_usage;
    return fail(
        context, exit_bad_input,
        sub.isEmpty()
            ? QStringLiteral("expected a subcommand: check, backup or audit")
            : QStringLiteral("unknown subcommand '%1'; expected check, backup or audit").arg(sub));
}

} // namespace triaxcal::cli
