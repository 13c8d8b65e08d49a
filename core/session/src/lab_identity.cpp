// The laboratory's signing identity (lab_identity.hpp).
#include <triaxcal/session/lab_identity.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/settings.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <algorithm>

namespace triaxcal::session {

namespace {

constexpr std::string_view identity_key = "signing_identity";

struct Identity {
    std::string certificate_pem;
    QString key_file;
    std::vector<std::string> earlier_certificates; ///< newest first
};

// A key in the database's folder (the one the simulated bench makes beside it, or one installed
// from there) is stored by its path relative to that folder, so the database, its raw records
// and its key move together to another folder or machine (administrator-guide.md); a key kept
// elsewhere is stored by its absolute path. Older databases hold absolute paths: still read.
QDir database_folder(const store::Database& db) {
    return QFileInfo(db.path()).absoluteDir();
}

QString stored_key_path(const store::Database& db, const QString& key_file) {
    const QString absolute = QFileInfo(key_file).absoluteFilePath();
    const QString relative = database_folder(db).relativeFilePath(absolute);
    return relative.startsWith(QLatin1String("../")) || QDir::isAbsolutePath(relative) ? absolute
                                                                                       : relative;
}

QString resolved_key_path(const store::Database& db, const QString& stored) {
    return QDir::isAbsolutePath(stored) ? stored
                                        : QDir::cleanPath(database_folder(db).filePath(stored));
}

Result<std::optional<Identity>> read_identity(store::Database& db) {
    auto text = store::get_setting(db, identity_key);
    if (!text) {
        return text.error();
    }
    if (!*text) {
        return std::optional<Identity>{};
    }
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(**text)).object();
    const QString pem = o.value(QStringLiteral("certificate_pem")).toString();
    const QString file = o.value(QStringLiteral("key_file")).toString();
    if (pem.isEmpty() || file.isEmpty()) {
        return make_error("setting signing_identity: expected certificate_pem and key_file; "
                          "install the laboratory key again");
    }
    Identity id{pem.toStdString(), resolved_key_path(db, file), {}};
    for (const QJsonValue& earlier : o.value(QStringLiteral("earlier_certificates")).toArray()) {
        if (earlier.isString() && !earlier.toString().isEmpty()) {
            id.earlier_certificates.push_back(earlier.toString().toStdString());
        }
    }
    return std::optional<Identity>{std::move(id)};
}

/// Saves `id` as the laboratory's identity. The certificate it replaces, if another, joins the
/// earlier ones (newest first, each once), so what was signed with it still verifies.
Result<bool> save_identity(store::Database& db, const store::Actor& actor, const Identity& id) {
    auto current = read_identity(db);
    if (!current) {
        return current.error();
    }
    std::vector<std::string> earlier;
    if (*current) {
        const auto keep = [&](const std::string& pem) {
            if (pem != id.certificate_pem &&
                std::find(earlier.begin(), earlier.end(), pem) == earlier.end()) {
                earlier.push_back(pem);
            }
        };
        keep((*current)->certificate_pem);
        for (const std::string& pem : (*current)->earlier_certificates) {
            keep(pem);
        }
    }
    QJsonArray earlier_json;
    for (const std::string& pem : earlier) {
        earlier_json.append(QString::fromStdString(pem));
    }
    QJsonObject o{{"certificate_pem", QString::fromStdString(id.certificate_pem)},
                  {"key_file", stored_key_path(db, id.key_file)}};
    if (!earlier_json.isEmpty()) {
        o.insert(QStringLiteral("earlier_certificates"), earlier_json);
    }
    return store::set_setting(db, actor, identity_key,
                              QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString());
}

} // namespace

Result<std::optional<std::string>> laboratory_certificate(store::Database& db) {
    auto id = read_identity(db);
    if (!id) {
        return id.error();
    }
    return *id ? std::optional<std::string>((*id)->certificate_pem) : std::nullopt;
}

Result<std::vector<std::string>> laboratory_certificates(store::Database& db) {
    auto id = read_identity(db);
    if (!id) {
        return id.error();
    }
    std::vector<std::string> all;
    if (*id) {
        all.push_back((*id)->certificate_pem);
        all.insert(all.end(), (*id)->earlier_certificates.begin(),
                   (*id)->earlier_certificates.end());
    }
    return all;
}

Result<report::LabKey> laboratory_key(store::Database& db) {
    auto id = read_identity(db);
    if (!id) {
        return id.error();
    }
    if (!*id) {
        return make_error("the laboratory has no signing key yet: install one (triaxcal-cli "
                          "certificate key --install KEY.pem --certificate CERT.pem) or let "
                          "TriaxCal create one on the simulated bench");
    }
    QFile file((*id)->key_file);
    if (!file.open(QIODevice::ReadOnly)) {
        return make_error("the laboratory's signing key " + (*id)->key_file.toStdString() +
                          " cannot be read (" + file.errorString().toStdString() +
                          "): restore it from the backup or install a new key");
    }
    report::LabKey key{file.readAll().toStdString(), (*id)->certificate_pem};
    if (auto ok = report::check_lab_key(key); !ok) {
        return make_error("the laboratory's signing key " + (*id)->key_file.toStdString() + ": " +
                          ok.error().message);
    }
    return key;
}

Result<report::LabKey> ensure_laboratory_key(store::Database& db, const store::Actor& actor) {
    auto id = read_identity(db);
    if (!id) {
        return id.error();
    }
    if (*id) {
        return laboratory_key(db);
    }
    auto lab = store::get_laboratory(db);
    if (!lab) {
        return lab.error();
    }
    const std::string name = *lab ? (*lab)->name : std::string("TriaxCal laboratory");
    // X.509 limits the common name to 64 characters (and the organisation too).
    const std::string short_name = QString::fromStdString(name).left(48).toStdString();
    auto key = report::create_self_signed_lab_key(
        {short_name + " certificates", QString::fromStdString(name).left(64).toStdString(), 3650});
    if (!key) {
        return key.error();
    }
    const QString path = db.path() + QStringLiteral(".signing-key.pem");
    QSaveFile file(path);
    constexpr auto owner_only = QFileDevice::ReadOwner | QFileDevice::WriteOwner;
    if (!file.open(QIODevice::WriteOnly)) {
        return make_error("cannot write the laboratory's signing key " + path.toStdString() + ": " +
                          file.errorString().toStdString());
    }
    file.setPermissions(owner_only); // the temporary file, before the key is in it
    if (file.write(QByteArray::fromStdString(key->private_key_pem)) < 0 || !file.commit() ||
        !QFile::setPermissions(path, owner_only)) {
        return make_error("cannot write the laboratory's signing key " + path.toStdString() + ": " +
                          file.errorString().toStdString());
    }
    store::Actor a = actor;
    a.reason = "laboratory signing key created (self-signed): " + a.reason;
    if (auto saved = save_identity(db, a, {key->certificate_pem, path, {}}); !saved) {
        return saved.error();
    }
    return *key;
}

Result<bool> install_laboratory_key(store::Database& db, const store::Actor& actor,
                                    const QString& key_file, const std::string& certificate_pem) {
    QFile file(key_file);
    if (!file.open(QIODevice::ReadOnly)) {
        return make_error("cannot read the key file " + key_file.toStdString() + ": " +
                          file.errorString().toStdString());
    }
    const report::LabKey key{file.readAll().toStdString(), certificate_pem};
    if (auto ok = report::check_lab_key(key); !ok) {
        return make_error(key_file.toStdString() + ": " + ok.error().message);
    }
    return save_identity(db, actor, {certificate_pem, key_file, {}});
}

} // namespace triaxcal::session
