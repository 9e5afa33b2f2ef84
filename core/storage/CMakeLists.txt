# posicast_storage: the session store in SQLite, the lab library on PostgreSQL (libpq), the recorder thread, replay readers, export.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LibPQ REQUIRED IMPORTED_TARGET libpq)

add_library(posicast_storage STATIC
    atomic_file.cpp
    calibration_session.cpp
    checksum.cpp
    database.cpp
    engine_recording.cpp
    export.cpp
    lab_connection.cpp
    lab_library.cpp
    lab_publisher.cpp
    recorder.cpp
    session_metrics.cpp
    session_reader.cpp
    session_store.cpp
    what_if.cpp
)
target_include_directories(posicast_storage PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_storage PUBLIC posicast_engine posicast_io SQLite::SQLite3 PkgConfig::LibPQ PRIVATE posicast_version)
posicast_set_warnings(posicast_storage)
