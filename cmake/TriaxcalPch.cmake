# Precompiled headers: Qt, Eigen and the standard library are most of what every translation
# unit parses (a 60-line store file preprocesses to ~140,000 lines), so each library precompiles
# them once, and the tests share one precompiled header per set of linked libraries. This keeps
# the sanitizer build of test.sh within its time on 2 cores. The presets turn it on; a plain
# configure builds without (so does the fuzz build's parser library, which also catches a source
# that forgot an include).
option(TRIAXCAL_PCH "Precompile the common heavy headers (Qt, Eigen, std); the presets turn it on" OFF)

set(_triaxcal_pch_std <algorithm> <array> <cmath> <cstdint> <functional> <map> <memory>
    <optional> <string> <string_view> <utility> <vector>)
set(_triaxcal_pch_Core <QtCore/QByteArray> <QtCore/QJsonArray> <QtCore/QJsonDocument>
    <QtCore/QJsonObject> <QtCore/QObject> <QtCore/QString> <QtCore/QStringList>
    <QtCore/QVariant>)
set(_triaxcal_pch_Sql <QtSql/QSqlDatabase> <QtSql/QSqlError> <QtSql/QSqlQuery>)
set(_triaxcal_pch_Gui <QtGui/QImage> <QtGui/QPainter>)
set(_triaxcal_pch_Widgets <QtWidgets/QComboBox> <QtWidgets/QLabel> <QtWidgets/QLineEdit>
    <QtWidgets/QPushButton> <QtWidgets/QTableWidget> <QtWidgets/QVBoxLayout>
    <QtWidgets/QWidget>)
set(_triaxcal_pch_Test <QtTest/QTest>)
set(_triaxcal_pch_Eigen <Eigen/Core> <Eigen/Dense>)

# triaxcal_pch(<target> [PARTS Core Sql Gui Widgets Test Eigen] [REUSE_FROM <target>])
function(triaxcal_pch target)
    cmake_parse_arguments(P "" "REUSE_FROM" "PARTS" ${ARGN})
    if(NOT TRIAXCAL_PCH)
        return()
    endif()
    if(P_REUSE_FROM)
        target_precompile_headers(${target} REUSE_FROM ${P_REUSE_FROM})
        return()
    endif()
    set(headers ${_triaxcal_pch_std})
    foreach(part IN LISTS P_PARTS)
        list(APPEND headers ${_triaxcal_pch_${part}})
    endforeach()
    target_precompile_headers(${target} PRIVATE ${headers})
endfunction()
