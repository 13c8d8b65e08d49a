# triaxcal_store: the laboratory database (STYLE.md): SQLite schema and its migrations, the
# repositories of every record, the hash-chained audit trail, the content-addressed raw-record
# folder beside the database, integrity check and online backup (docs/database.md). Qt Sql.
add_library(triaxcal_store STATIC
    src/database.cpp
    src/migrations.cpp
    src/schema_v1.cpp
    src/schema_v2.cpp
    src/schema_v3.cpp
    src/sql.cpp
    src/raw_store.cpp
    src/audit.cpp
    src/check.cpp
    src/backup.cpp
    src/json_codec.cpp
    src/laboratory.cpp
    src/settings.cpp
    src/users.cpp
    src/customers.cpp
    src/devices.cpp
    src/reference_sensors.cpp
    src/planes.cpp
    src/raw_records.cpp
    src/sessions.cpp
    src/conditions.cpp
    src/points.cpp
    src/results.cpp
    src/certificates.cpp
)
add_library(triaxcal::store ALIAS triaxcal_store)
target_include_directories(triaxcal_store PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(triaxcal_store PUBLIC triaxcal_engine Qt6::Core Qt6::Sql)
triaxcal_warnings(triaxcal_store)
# No QObject in the store: no moc (which would also make every compile wait for the engine).
set_target_properties(triaxcal_store PROPERTIES AUTOMOC OFF)
