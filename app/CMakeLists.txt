# Shared by the three programs: the version, the --lang flag, the translations and the safe end on
# SIGTERM / SIGINT.
add_library(posicast_appcommon STATIC
    common/i18n.cpp
    common/i18n.hpp
    common/termination_signals.cpp
    common/termination_signals.hpp
)
target_include_directories(posicast_appcommon PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_appcommon PUBLIC Qt6::Core posicast_version)
posicast_set_warnings(posicast_appcommon)

# One .ts per language for every string of every Qt layer; lupdate reads all of them.
file(GLOB_RECURSE POSICAST_TRANSLATABLE_SOURCES CONFIGURE_DEPENDS
    "${PROJECT_SOURCE_DIR}/app/*.cpp" "${PROJECT_SOURCE_DIR}/app/*.hpp"
    "${PROJECT_SOURCE_DIR}/ui/*.cpp" "${PROJECT_SOURCE_DIR}/ui/*.hpp"
    "${PROJECT_SOURCE_DIR}/core/rig/*.cpp" "${PROJECT_SOURCE_DIR}/core/io/*.cpp" "${PROJECT_SOURCE_DIR}/core/engine/*.cpp"
    "${PROJECT_SOURCE_DIR}/core/storage/*.cpp")
# The shaper registry's method labels (plain C++, marked with POSICAST_TRANSLATE_NOOP).
list(APPEND POSICAST_TRANSLATABLE_SOURCES "${PROJECT_SOURCE_DIR}/core/control/shaper_registry.cpp")
set(POSICAST_TS_FILES "${PROJECT_SOURCE_DIR}/translations/posicast_de.ts")
set(POSICAST_TS_FILES ${POSICAST_TS_FILES} PARENT_SCOPE)
set(POSICAST_TRANSLATABLE_SOURCES ${POSICAST_TRANSLATABLE_SOURCES} PARENT_SCOPE)
qt_add_translations(posicast_appcommon
    TS_FILES ${POSICAST_TS_FILES}
    SOURCES ${POSICAST_TRANSLATABLE_SOURCES}
    RESOURCE_PREFIX "/i18n"
    LUPDATE_OPTIONS -no-obsolete -locations none -tr-function-alias QT_TRANSLATE_NOOP+=POSICAST_TRANSLATE_NOOP)

if(POSICAST_BUILD_GUI)
    qt_add_executable(posicast gui/main.cpp)
    target_link_libraries(posicast PRIVATE posicast_ui posicast_appcommon)
    posicast_set_warnings(posicast)
    set_target_properties(posicast PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()

file(GLOB POSICAST_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp"
                                                 "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.hpp")
qt_add_executable(posicast-cli ${POSICAST_CLI_SOURCES})
target_link_libraries(posicast-cli PRIVATE posicast_study posicast_storage posicast_engine posicast_ident posicast_io posicast_qft posicast_rig
                                           posicast_control posicast_appcommon)
posicast_set_warnings(posicast-cli)

qt_add_executable(posicast-rigd rigd/main.cpp)
target_link_libraries(posicast-rigd PRIVATE posicast_engine posicast_rig posicast_appcommon)
posicast_set_warnings(posicast-rigd)

set_target_properties(posicast-cli posicast-rigd PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

add_subdirectory(hil)
