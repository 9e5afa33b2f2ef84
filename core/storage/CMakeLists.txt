# posicast_storage: the session store in SQLite, the recorder thread, replay readers, export.
add_library(posicast_storage STATIC
    atomic_file.cpp
    checksum.cpp
    database.cpp
    engine_recording.cpp
    export.cpp
    recorder.cpp
    session_metrics.cpp
    session_reader.cpp
    session_store.cpp
    what_if.cpp
    zero_phase_filter.cpp
)
target_include_directories(posicast_storage PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_storage PUBLIC posicast_engine SQLite::SQLite3 PRIVATE posicast_version)
posicast_set_warnings(posicast_storage)
