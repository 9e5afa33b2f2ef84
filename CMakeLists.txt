cmake_minimum_required(VERSION 3.25)
project(Posicast VERSION 0.1.0
        DESCRIPTION "Workbench for tuning and monitoring vibration control on lab rigs"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(POSICAST_BUILD_TESTS "Build the QtTest suite" ON)
option(POSICAST_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(POSICAST_WERROR "Treat compiler warnings as errors" OFF)
option(POSICAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POSICAST_BUILD_GUI "Build the workbench (posicast) and its widgets" ON)
option(POSICAST_FUZZ "Build only the core layers and the libFuzzer harnesses in fuzz/ (clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/PosicastWarnings.cmake)

# Sanitizers for every target (the "sanitize" and "fuzz" presets; docs/reliability.md). UBSan findings
# are errors, not warnings, so a test that triggers one fails. Line tables only (-g1): enough for file and
# line in every report, at a third less compile time than full debug information.
if(POSICAST_SANITIZE OR POSICAST_FUZZ)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1)
    add_link_options(-fsanitize=address,undefined)
endif()
if(POSICAST_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
if(POSICAST_FUZZ)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core SerialPort)
else()
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts SerialPort Svg Test LinguistTools)
endif()
qt_standard_project_setup()

# The version, generated once, for every layer that wants to report it.
configure_file(cmake/version.hpp.in "${PROJECT_BINARY_DIR}/generated/posicast/version.hpp" @ONLY)
add_library(posicast_version INTERFACE)
target_include_directories(posicast_version INTERFACE "${PROJECT_BINARY_DIR}/generated")

# Layers, bottom up (docs/ARCHITECTURE.md). Each is its own target; links never point upward.
add_subdirectory(core/control)
add_subdirectory(core/qft)
add_subdirectory(core/ident)
add_subdirectory(core/rig)
add_subdirectory(core/io)
add_subdirectory(core/engine)
add_subdirectory(core/storage)
add_subdirectory(core/study)
if(POSICAST_FUZZ)
    add_subdirectory(fuzz)
    return()
endif()
if(POSICAST_BUILD_GUI)
    add_subdirectory(ui)
else()
    add_subdirectory(ui EXCLUDE_FROM_ALL) # only what posicast-cli needs of it (the QFT design files)
endif()
add_subdirectory(app)

include(cmake/PosicastLayers.cmake)
posicast_check_link_rules()

if(POSICAST_BUILD_TESTS)
    enable_testing()
endif()
add_subdirectory(firmware) # the reference firmware for real boards (docs/firmware), when avr-gcc is found
if(POSICAST_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(POSICAST_BUILD_BENCH)
    add_subdirectory(bench)
endif()
