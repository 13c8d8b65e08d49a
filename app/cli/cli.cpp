#include "cli.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QJsonDocument>

#include <cmath>

namespace triaxcal::cli {

int fail(Context& context, int code, const QString& message) {
    context.err << "triaxcal-cli " << context.command << ": " << message << Qt::endl;
    return code;
}

void print_json(Context& context, const QJsonObject& object) {
    context.out << QString::fromUtf8(QJsonDocument(object).toJson(QJsonDocument::Indented));
    context.out.flush();
}

std::optional<int> parse_command_line(Context& context, QCommandLineParser& parser) {
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Shows this help."));
    parser.addOption(help);
    QStringList argv{QStringLiteral("triaxcal-cli %1").arg(context.command)};
    argv += context.args;
    if (!parser.parse(argv)) {
        return fail(context, exit_bad_input, parser.errorText() + QStringLiteral(" (see --help)"));
    }
    if (parser.isSet(help)) {
        context.out << parser.helpText();
        context.out.flush();
        return exit_success;
    }
    return std::nullopt;
}

std::optional<double> number_option(const QCommandLineParser& parser, const QString& name,
                                    QString& error) {
    if (!parser.isSet(name)) {
        return std::nullopt;
    }
    bool ok = false;
    const QString text = parser.value(name);
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        error = QStringLiteral("--%1: expected a number, got '%2'").arg(name, text);
        return std::nullopt;
    }
    return v;
}

QString database_path(const Context& context) {
    if (!context.db_path.isEmpty()) {
        return context.db_path;
    }
    return store::default_database_path();
}

Result<store::Database> open_database(const Context& context) {
    const QString path = database_path(context);
    return store::Database::open(path);
}

} // namespace triaxcal::cli
