// User administration (users_page.hpp).
#include "users_page.hpp"

#include "audit_view.hpp"
#include "form_widgets.hpp"
#include "sign_in_page.hpp" // run_in_background, error labels

#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/users.hpp>

#include <QAbstractTableModel>
#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include <vector>

namespace triaxcal::ui {

QString role_name(store::Role role) {
    switch (role) {
    case store::Role::operator_:
        return UsersPage::tr("Operator");
    case store::Role::metrologist:
        return UsersPage::tr("Metrologist");
    case store::Role::administrator:
        return UsersPage::tr("Administrator");
    }
    return {};
}

namespace {

QComboBox* role_combo(QWidget* parent, const QString& object_name) {
    auto* combo = new QComboBox(parent);
    combo->setObjectName(object_name);
    for (store::Role role :
         {store::Role::operator_, store::Role::metrologist, store::Role::administrator}) {
        combo->addItem(role_name(role), static_cast<int>(role));
    }
    return combo;
}

} // namespace

/// The users as a read-only table: username, full name, role, active, locked.
class UsersModel : public QAbstractTableModel {
public:
    enum Column { Username, FullName, Role, Active, Locked, ColumnCount };

    using QAbstractTableModel::QAbstractTableModel;

    void set_users(std::vector<store::User> users, QDateTime now_utc) {
        beginResetModel();
        users_ = std::move(users);
        now_utc_ = std::move(now_utc);
        endResetModel();
    }
    const store::User* user_at(int row) const {
        return row >= 0 && row < static_cast<int>(users_.size())
                   ? &users_[static_cast<std::size_t>(row)]
                   : nullptr;
    }
    int row_of(std::int64_t id) const {
        for (std::size_t i = 0; i < users_.size(); ++i) {
            if (users_[i].id == id) {
                return static_cast<int>(i);
            }
        }
        return -1;
    }

    int rowCount(const QModelIndex& parent = {}) const override {
        return parent.isValid() ? 0 : static_cast<int>(users_.size());
    }
    int columnCount(const QModelIndex& parent = {}) const override {
        return parent.isValid() ? 0 : ColumnCount;
    }
    QVariant data(const QModelIndex& index, int role) const override {
        const store::User* u = user_at(index.row());
        if (!u || role != Qt::DisplayRole) {
            return {};
        }
        switch (index.column()) {
        case Username:
            return QString::fromStdString(u->username);
        case FullName:
            return QString::fromStdString(u->full_name);
        case Role:
            return role_name(u->role);
        case Active:
            return u->active ? UsersPage::tr("Yes") : UsersPage::tr("No");
        case Locked:
            if (auto until = session::locked_until(*u, now_utc_)) {
                return UsersPage::tr("Until %1")
                    .arg(until->toLocalTime().toString(QStringLiteral("HH:mm")));
            }
            return {};
        default:
            return {};
        }
    }
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override {
        if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
            return {};
        }
        switch (section) {
        case Username:
            return UsersPage::tr("Username");
        case FullName:
            return UsersPage::tr("Full name");
        case Role:
            return UsersPage::tr("Role");
        case Active:
            return UsersPage::tr("Active");
        case Locked:
            return UsersPage::tr("Locked");
        default:
            return {};
        }
    }

private:
    std::vector<store::User> users_;
    QDateTime now_utc_;
};

UsersPage::UsersPage(AppContext& context, QWidget* parent) : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("usersPage"));
    refusal_ = new QLabel(this);
    refusal_->setObjectName(QStringLiteral("usersRefusal"));
    refusal_->setWordWrap(true);
    refusal_->setAlignment(Qt::AlignCenter);

    stack_ = new QStackedWidget(this);
    stack_->addWidget(refusal_);
    stack_->addWidget(build_admin_view());
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(stack_);

    connect(&context_, &AppContext::userChanged, this, &UsersPage::update_access);
    connect(&context_, &AppContext::databaseChanged, this, [this] {
        if (stack_->currentIndex() == 1) {
            reload();
        }
    });
    update_access();
}

UsersPage::~UsersPage() {
    if (worker_) {
        worker_->wait();
    }
}

QWidget* UsersPage::build_admin_view() {
    auto* view = new QWidget(this);
    model_ = new UsersModel(this);
    table_ = new QTableView(view);
    table_->setObjectName(QStringLiteral("usersTable"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &UsersPage::selection_changed);

    forms_ = new QTabWidget(view);
    forms_->setObjectName(QStringLiteral("userForms"));
    forms_->addTab(build_create_form(), tr("&New user"));
    forms_->addTab(build_edit_form(), tr("&Edit selected"));
    forms_->addTab(build_reset_form(), tr("&Reset password"));

    status_ = new QLabel(view);
    status_->setObjectName(QStringLiteral("usersStatus"));
    status_->setWordWrap(true);

    audit_ = new AuditView(context_, view);
    audit_->setObjectName(QStringLiteral("userAudit"));
    auto* audit_title = new QLabel(tr("History of the selected user"), view);
    auto* audit_box = new QWidget(view);
    auto* audit_layout = new QVBoxLayout(audit_box);
    audit_layout->setContentsMargins(0, 0, 0, 0);
    audit_layout->addWidget(audit_title);
    audit_layout->addWidget(audit_, 1);

    auto* top = new QWidget(view);
    auto* top_layout = new QHBoxLayout(top);
    top_layout->setContentsMargins(0, 0, 0, 0);
    top_layout->addWidget(table_, 3);
    top_layout->addWidget(forms_, 2);

    auto* splitter = new QSplitter(Qt::Vertical, view);
    splitter->addWidget(top);
    splitter->addWidget(audit_box);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);

    auto* layout = new QVBoxLayout(view);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(splitter, 1);
    layout->addWidget(status_);
    return view;
}

QWidget* UsersPage::build_create_form() {
    auto* form_widget = new QWidget(this);
    new_username_ = line_edit(form_widget, QStringLiteral("newUsername"));
    new_full_name_ = line_edit(form_widget, QStringLiteral("newFullName"));
    new_role_ = role_combo(form_widget, QStringLiteral("newRole"));
    new_password_ = line_edit(form_widget, QStringLiteral("newPassword"), true);
    new_repeat_ = line_edit(form_widget, QStringLiteral("newPasswordRepeat"), true);
    create_ = new QPushButton(tr("&Create user"), form_widget);
    create_->setObjectName(QStringLiteral("createUserButton"));
    create_error_ = make_error_label(form_widget, QStringLiteral("createUserError"));
    auto* form = new QFormLayout(form_widget);
    form->addRow(buddy_label(tr("&Username:"), new_username_, form_widget), new_username_);
    form->addRow(buddy_label(tr("&Full name:"), new_full_name_, form_widget), new_full_name_);
    form->addRow(buddy_label(tr("R&ole:"), new_role_, form_widget), new_role_);
    form->addRow(buddy_label(tr("&Password:"), new_password_, form_widget), new_password_);
    form->addRow(buddy_label(tr("Repea&t password:"), new_repeat_, form_widget), new_repeat_);
    form->addRow(QString(), create_);
    form->addRow(QString(), create_error_);
    connect(create_, &QPushButton::clicked, this, &UsersPage::create_user);
    connect(new_repeat_, &QLineEdit::returnPressed, this, &UsersPage::create_user);
    return form_widget;
}

QWidget* UsersPage::build_edit_form() {
    auto* form_widget = new QWidget(this);
    edit_title_ = new QLabel(form_widget);
    edit_title_->setObjectName(QStringLiteral("editUserTitle"));
    edit_full_name_ = line_edit(form_widget, QStringLiteral("editFullName"));
    edit_role_ = role_combo(form_widget, QStringLiteral("editRole"));
    edit_active_ = new QCheckBox(tr("&Active (may sign in)"), form_widget);
    edit_active_->setObjectName(QStringLiteral("editActive"));
    save_ = new QPushButton(tr("&Save changes"), form_widget);
    save_->setObjectName(QStringLiteral("saveUserButton"));
    edit_error_ = make_error_label(form_widget, QStringLiteral("editUserError"));
    auto* form = new QFormLayout(form_widget);
    form->addRow(edit_title_);
    form->addRow(buddy_label(tr("&Full name:"), edit_full_name_, form_widget), edit_full_name_);
    form->addRow(buddy_label(tr("R&ole:"), edit_role_, form_widget), edit_role_);
    form->addRow(QString(), edit_active_);
    form->addRow(QString(), save_);
    form->addRow(QString(), edit_error_);
    connect(save_, &QPushButton::clicked, this, &UsersPage::save_user);
    return form_widget;
}

QWidget* UsersPage::build_reset_form() {
    auto* form_widget = new QWidget(this);
    reset_title_ = new QLabel(form_widget);
    reset_title_->setObjectName(QStringLiteral("resetPasswordTitle"));
    reset_title_->setWordWrap(true);
    reset_current_ = line_edit(form_widget, QStringLiteral("resetCurrentPassword"), true);
    reset_current_label_ = buddy_label(tr("&Current password:"), reset_current_, form_widget);
    reset_password_ = line_edit(form_widget, QStringLiteral("resetPassword"), true);
    reset_repeat_ = line_edit(form_widget, QStringLiteral("resetPasswordRepeat"), true);
    reset_ = new QPushButton(tr("Set &password"), form_widget);
    reset_->setObjectName(QStringLiteral("resetPasswordButton"));
    reset_error_ = make_error_label(form_widget, QStringLiteral("resetPasswordError"));
    auto* form = new QFormLayout(form_widget);
    form->addRow(reset_title_);
    form->addRow(reset_current_label_, reset_current_);
    form->addRow(buddy_label(tr("&New password:"), reset_password_, form_widget), reset_password_);
    form->addRow(buddy_label(tr("Repea&t password:"), reset_repeat_, form_widget), reset_repeat_);
    form->addRow(QString(), reset_);
    form->addRow(QString(), reset_error_);
    connect(reset_, &QPushButton::clicked, this, &UsersPage::reset_password);
    connect(reset_repeat_, &QLineEdit::returnPressed, this, &UsersPage::reset_password);
    return form_widget;
}

void UsersPage::update_access() {
    const auto& user = context_.user();
    if (user && user->active && user->role == store::Role::administrator) {
        stack_->setCurrentIndex(1);
        reload();
        return;
    }
    refusal_->setText(
        user ? tr("Only an administrator can manage users. You are signed in as "
                  "%1, with the role %2.")
                   .arg(QString::fromStdString(user->username), role_name(user->role).toLower())
             : tr("Sign in as an administrator to manage users."));
    stack_->setCurrentIndex(0);
    model_->set_users({}, QDateTime::currentDateTimeUtc());
    audit_->clear();
}

void UsersPage::reload() {
    const auto keep = selected_user_id();
    auto users = store::list_users(context_.db());
    if (!users) {
        status_->setText(sentence(users.error()));
        return;
    }
    model_->set_users(std::move(*users), QDateTime::currentDateTimeUtc());
    table_->resizeColumnsToContents();
    if (keep) {
        select_user(*keep);
    }
    selection_changed();
}

std::optional<std::int64_t> UsersPage::selected_user_id() const {
    const store::User* u = model_->user_at(table_->currentIndex().row());
    return u ? std::optional<std::int64_t>(u->id) : std::nullopt;
}

void UsersPage::select_user(std::int64_t id) {
    const int row = model_->row_of(id);
    if (row >= 0) {
        table_->selectRow(row);
        table_->setCurrentIndex(model_->index(row, 0));
    }
}

void UsersPage::selection_changed() {
    const store::User* u = model_->user_at(table_->currentIndex().row());
    const bool any = u != nullptr;
    const bool self = any && context_.user() && context_.user()->id == u->id;
    for (QWidget* w : std::initializer_list<QWidget*>{edit_full_name_, edit_role_, edit_active_,
                                                      reset_password_, reset_repeat_}) {
        w->setEnabled(any);
    }
    save_->setEnabled(any && !busy());
    reset_->setEnabled(any && !busy());
    reset_current_->setVisible(self);
    reset_current_label_->setVisible(self);
    show_error(edit_error_, {});
    show_error(reset_error_, {});
    if (!any) {
        edit_title_->setText(tr("Select a user in the table."));
        reset_title_->setText(tr("Select a user in the table."));
        audit_->clear();
        return;
    }
    const QString name = QString::fromStdString(u->username);
    edit_title_->setText(tr("User %1").arg(name));
    reset_title_->setText(
        self ? tr("Change your own password.")
             : tr("Set a new password for %1; it also unlocks the account.").arg(name));
    edit_full_name_->setText(QString::fromStdString(u->full_name));
    edit_role_->setCurrentIndex(edit_role_->findData(static_cast<int>(u->role)));
    edit_active_->setChecked(u->active);
    audit_->show_record(QStringLiteral("users"), u->id);
}

void UsersPage::set_busy(bool busy) {
    create_->setEnabled(!busy);
    const bool any = selected_user_id().has_value();
    save_->setEnabled(!busy && any);
    reset_->setEnabled(!busy && any);
    if (busy) {
        status_->setText(tr("Hashing the password…"));
    }
}

void UsersPage::done(const QString& status) {
    status_->setText(status);
    emit context_.databaseChanged(); // reloads this page too
}

void UsersPage::create_user() {
    if (busy() || !context_.user()) {
        return;
    }
    show_error(create_error_, {});
    const QString username = new_username_->text().trimmed();
    if (username.isEmpty()) {
        show_error(create_error_, tr("Enter a username."));
        new_username_->setFocus();
        return;
    }
    const QString password = new_password_->text();
    if (auto ok = session::check_password_policy(password.toStdString(), username.toStdString());
        !ok) {
        show_error(create_error_, sentence(ok.error()));
        new_password_->setFocus();
        return;
    }
    if (new_repeat_->text() != password) {
        show_error(create_error_, tr("The two passwords differ."));
        new_repeat_->setFocus();
        return;
    }
    store::User user;
    user.username = username.toStdString();
    user.full_name = new_full_name_->text().trimmed().toStdString();
    user.role = static_cast<store::Role>(new_role_->currentData().toInt());
    user.active = true;
    const std::int64_t by = context_.user()->id;
    set_busy(true);
    worker_ = run_in_background(
        this, [p = password.toStdString()] { return session::hash_password(p); },
        [this, user, by](Result<std::string> hash) {
            set_busy(false);
            if (!hash) {
                show_error(create_error_, sentence(hash.error()));
                status_->clear();
                return;
            }
            auto added = session::add_user(context_.db(), by, user, *hash);
            if (!added) {
                show_error(create_error_, sentence(added.error()));
                status_->clear();
                return;
            }
            new_username_->clear();
            new_full_name_->clear();
            new_password_->clear();
            new_repeat_->clear();
            done(tr("User %1 created.").arg(QString::fromStdString(added->username)));
            select_user(added->id);
        });
}

void UsersPage::save_user() {
    const store::User* selected = model_->user_at(table_->currentIndex().row());
    if (!selected || !context_.user()) {
        return;
    }
    store::User edited = *selected;
    edited.full_name = edit_full_name_->text().trimmed().toStdString();
    edited.role = static_cast<store::Role>(edit_role_->currentData().toInt());
    edited.active = edit_active_->isChecked();
    auto saved = session::edit_user(context_.db(), context_.user()->id, edited);
    if (!saved) {
        show_error(edit_error_, sentence(saved.error()));
        return;
    }
    if (saved->id == context_.user()->id) {
        context_.set_user(*saved); // may have changed this page's own access
    }
    done(tr("User %1 saved.").arg(QString::fromStdString(saved->username)));
}

void UsersPage::reset_password() {
    const auto id = selected_user_id();
    if (busy() || !id || !context_.user()) {
        return;
    }
    show_error(reset_error_, {});
    if (reset_repeat_->text() != reset_password_->text()) {
        show_error(reset_error_, tr("The two passwords differ."));
        reset_repeat_->setFocus();
        return;
    }
    auto plan = session::plan_password_change(context_.db(), context_.user()->id, *id);
    if (!plan) {
        show_error(reset_error_, sentence(plan.error()));
        return;
    }
    std::optional<std::string> old_password;
    if (plan->needs_old_password) {
        old_password = reset_current_->text().toStdString();
    }
    set_busy(true);
    worker_ = change_password_in_background(
        this, context_.db(), *plan, old_password, reset_password_->text().toStdString(),
        [this, plan = *plan](const Result<bool>& applied) {
            set_busy(false);
            if (!applied) {
                show_error(reset_error_, sentence(applied.error()));
                status_->clear();
                return;
            }
            reset_current_->clear();
            reset_password_->clear();
            reset_repeat_->clear();
            done(tr("Password of %1 set.").arg(QString::fromStdString(plan.username)));
        });
}

} // namespace triaxcal::ui
