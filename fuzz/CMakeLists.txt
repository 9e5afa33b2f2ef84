# libFuzzer harnesses (docs/reliability.md). Built by the "fuzz" preset only (clang, POSICAST_FUZZ=ON),
# where every core target is compiled with -fsanitize=fuzzer-no-link,address,undefined. Each harness is a
# thin call to one reader's entry point; its seed corpus is in fuzz/corpus/<name>/.
foreach(harness serial_decoder experiment_reader rig_reader qft_design_reader session_reader)
    add_executable(fuzz_${harness} fuzz_${harness}.cpp)
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
# The serial codec has no dependencies (docs/protocol.md): its sources directly, not all of posicast_rig.
target_sources(fuzz_serial_decoder PRIVATE
    "${PROJECT_SOURCE_DIR}/core/rig/protocol/cobs.cpp" "${PROJECT_SOURCE_DIR}/core/rig/protocol/crc16.cpp"
    "${PROJECT_SOURCE_DIR}/core/rig/protocol/frame.cpp" "${PROJECT_SOURCE_DIR}/core/rig/protocol/messages.cpp")
target_include_directories(fuzz_serial_decoder PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_experiment_reader PRIVATE posicast_engine)
target_link_libraries(fuzz_rig_reader PRIVATE posicast_engine)
# The reading side of the session library needs neither the engine nor Eigen: its sources directly.
target_sources(fuzz_session_reader PRIVATE
    "${PROJECT_SOURCE_DIR}/core/storage/checksum.cpp" "${PROJECT_SOURCE_DIR}/core/storage/database.cpp"
    "${PROJECT_SOURCE_DIR}/core/storage/session_reader.cpp" "${PROJECT_SOURCE_DIR}/core/storage/session_store.cpp")
target_include_directories(fuzz_session_reader PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_session_reader PRIVATE SQLite::SQLite3 Qt6::Core)

# The QFT design reader as the designer and posicast-cli use it (core/io), without the widgets around it.
target_link_libraries(fuzz_qft_design_reader PRIVATE posicast_io)

# posicast-cli's option parsing: the subcommands' sources (all of app/cli but main.cpp) under --check,
# on the layers they use.
add_executable(fuzz_cli_options fuzz_cli_options.cpp)
target_link_options(fuzz_cli_options PRIVATE -fsanitize=fuzzer)
file(GLOB POSICAST_FUZZ_CLI_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/app/cli/*.cpp")
list(FILTER POSICAST_FUZZ_CLI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
target_sources(fuzz_cli_options PRIVATE ${POSICAST_FUZZ_CLI_SOURCES})
target_include_directories(fuzz_cli_options PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_cli_options PRIVATE posicast_study posicast_storage posicast_engine posicast_ident posicast_io
                                               posicast_qft posicast_rig posicast_control posicast_version)

# The session library's structure: a valid library damaged through SQL, then every reader, the metrics and
# the exports (fuzz_session_structure.cpp); the metrics need the engine's reference kinds and control's
# metrics, hence posicast_engine.
add_executable(fuzz_session_structure fuzz_session_structure.cpp
    "${PROJECT_SOURCE_DIR}/core/storage/atomic_file.cpp" "${PROJECT_SOURCE_DIR}/core/storage/checksum.cpp"
    "${PROJECT_SOURCE_DIR}/core/storage/database.cpp" "${PROJECT_SOURCE_DIR}/core/storage/export.cpp"
    "${PROJECT_SOURCE_DIR}/core/storage/session_metrics.cpp" "${PROJECT_SOURCE_DIR}/core/storage/session_reader.cpp"
    "${PROJECT_SOURCE_DIR}/core/storage/session_store.cpp")
target_link_options(fuzz_session_structure PRIVATE -fsanitize=fuzzer)
target_include_directories(fuzz_session_structure PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_session_structure PRIVATE posicast_engine SQLite::SQLite3 Qt6::Core)
