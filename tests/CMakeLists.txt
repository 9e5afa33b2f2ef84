# One QtTest executable per unit: tests/<layer>/tst_<unit>.cpp becomes tst_<layer>_<unit>, linked with
# that layer's library. Every test runs with QT_QPA_PLATFORM=offscreen. Test data sits beside the tests.

set(POSICAST_LAYER_TARGET_control posicast_control)
set(POSICAST_LAYER_TARGET_qft posicast_qft)
set(POSICAST_LAYER_TARGET_ident posicast_ident)
set(POSICAST_LAYER_TARGET_rig posicast_rig)
set(POSICAST_LAYER_TARGET_io posicast_io)
set(POSICAST_LAYER_TARGET_engine posicast_engine)
set(POSICAST_LAYER_TARGET_storage posicast_storage)
set(POSICAST_LAYER_TARGET_study posicast_study)
set(POSICAST_LAYER_TARGET_ui posicast_ui)
set(POSICAST_LAYER_TARGET_app posicast_appcommon)

# The layer check runs before any test is built: a forbidden include fails the build of the tests.
add_custom_target(posicast_layer_check ALL
    COMMAND "${CMAKE_COMMAND}" -DROOT=${PROJECT_SOURCE_DIR} -P "${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake"
    COMMENT "Checking the include rules of the layers"
    VERBATIM)

# The workbench's path for the tests that start it (empty when it is not built).
set(POSICAST_GUI_FILE "")
if(TARGET posicast)
    set(POSICAST_GUI_FILE "$<TARGET_FILE:posicast>")
endif()

# The layers whose tests are built (the sanitize preset builds only the core ones).
set(POSICAST_TEST_LAYERS "control;qft;ident;rig;io;engine;storage;study;ui;app" CACHE STRING "Layers whose tests are built")
foreach(layer IN LISTS POSICAST_TEST_LAYERS)
    file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/tst_*.cpp")
    foreach(source IN LISTS sources)
        get_filename_component(unit "${source}" NAME_WE)
        string(REPLACE "tst_" "tst_${layer}_" name "${unit}")
        add_executable(${name} "${source}")
        target_link_libraries(${name} PRIVATE ${POSICAST_LAYER_TARGET_${layer}} Qt6::Test)
        target_compile_definitions(${name} PRIVATE
            POSICAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
            POSICAST_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/${layer}/data"
            POSICAST_CLI_PATH="$<TARGET_FILE:posicast-cli>"
            POSICAST_GUI_PATH="${POSICAST_GUI_FILE}"
            POSICAST_RIGD_PATH="$<TARGET_FILE:posicast-rigd>")
        add_dependencies(${name} posicast_layer_check posicast-cli posicast-rigd)
        if(TARGET posicast)
            add_dependencies(${name} posicast)
        endif()
        posicast_set_warnings(${name})
        add_test(NAME ${name} COMMAND ${name})
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600
                                                LABELS ${layer})
    endforeach()
endforeach()

# posicast-hil's test runs the Mega firmware on the emulator; without either it skips (QSKIP) and says why.
if(TARGET tst_app_hil)
    target_link_libraries(tst_app_hil PRIVATE posicast_rig)
    if(TARGET posicast-hil AND TARGET posicast_firmware)
        target_compile_definitions(tst_app_hil PRIVATE POSICAST_HIL_PATH="$<TARGET_FILE:posicast-hil>"
                                   POSICAST_HIL_FIRMWARE="${POSICAST_FIRMWARE_DIR}/posicast_rig-mega2560.elf")
        add_dependencies(tst_app_hil posicast-hil posicast_firmware)
    endif()
endif()

# The layer check as a test too, and proof that it catches what it must: each fixture breaks one rule and
# the check must name that violation.
add_test(NAME layer_rules
    COMMAND "${CMAKE_COMMAND}" -DROOT=${PROJECT_SOURCE_DIR} -P "${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake")
set(POSICAST_FIXTURE_qt_in_control "core/control/bad.hpp: a Qt header in core/control")
set(POSICAST_FIXTURE_widget_in_engine "core/engine/bad.cpp: a widget header in core/")
set(POSICAST_FIXTURE_upward_include "core/rig/bad.cpp: core/rig includes the higher layer core/engine")
set(POSICAST_FIXTURE_ui_includes_app "ui/bad.cpp: ui includes the higher layer app")
set(POSICAST_FIXTURE_upward_link "posicast_rig links the higher layer posicast_storage")
set(POSICAST_FIXTURE_unused_link "posicast_engine links posicast_qft but none of its sources includes core/qft/")
set(POSICAST_FIXTURE_widget_in_workbench "ui/workbench/bad.cpp: a widget or GUI header in the workbench")
set(POSICAST_FIXTURE_dock_in_workbench "ui/workbench/bad.hpp: the workbench includes a window, dock or plot")
foreach(fixture qt_in_control widget_in_engine upward_include ui_includes_app upward_link unused_link widget_in_workbench
                dock_in_workbench)
    add_test(NAME layer_rules_catch_${fixture}
        COMMAND "${CMAKE_COMMAND}" -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layering/fixtures/${fixture}
                -P "${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake")
    set_tests_properties(layer_rules_catch_${fixture} PROPERTIES
        PASS_REGULAR_EXPRESSION "${POSICAST_FIXTURE_${fixture}}")
endforeach()

# Every string of the Qt layers is in translations/*.ts and translated.
add_test(NAME translations_complete
    COMMAND "${CMAKE_COMMAND}" -DLUPDATE=$<TARGET_FILE:Qt6::lupdate> -DROOT=${PROJECT_SOURCE_DIR}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/translations_check
            -P "${CMAKE_CURRENT_SOURCE_DIR}/translations/check_translations.cmake")

# The reference firmware (docs/firmware) run on the host against a stub Arduino core, its frames decoded
# with Posicast's codec: HELLO, TELEMETRY, FAULT on a bad command, STOP acknowledged, HOST_SILENT when
# only heartbeats arrive while RUNNING.
add_executable(firmware_host_check "${PROJECT_SOURCE_DIR}/docs/firmware/host_check/check_firmware.cpp")
target_include_directories(firmware_host_check PRIVATE "${PROJECT_SOURCE_DIR}/docs/firmware/host_check")
target_link_libraries(firmware_host_check PRIVATE posicast_rig)
add_test(NAME firmware_host_check COMMAND firmware_host_check)
set_tests_properties(firmware_host_check PROPERTIES LABELS rig)

# The libFuzzer harnesses (fuzz/, docs/reliability.md), a few seconds each on their seed corpora, where
# clang and its libFuzzer runtime are installed (scripts/install-deps.sh installs them).
find_program(POSICAST_CLANGXX clang++)
if(POSICAST_CLANGXX AND NOT POSICAST_SANITIZE)
    execute_process(COMMAND "${POSICAST_CLANGXX}" -print-file-name=libclang_rt.fuzzer-x86_64.a
                    OUTPUT_VARIABLE POSICAST_LIBFUZZER OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(EXISTS "${POSICAST_LIBFUZZER}")
        add_test(NAME fuzz_harnesses COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/fuzz.sh" 5)
        set_tests_properties(fuzz_harnesses PROPERTIES TIMEOUT 3600 LABELS fuzz ENVIRONMENT FUZZ_SEED=1)
    endif()
endif()
