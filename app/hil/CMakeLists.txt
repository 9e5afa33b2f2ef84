# posicast-hil: the reference firmware on an emulated AVR (simavr) in the loop with the simulated arm.
# Built only where libsimavr is found (Debian: libsimavr-dev, libsimavrparts1, libelf-dev).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(SIMAVR simavr)
endif()
if(NOT SIMAVR_FOUND)
    message(STATUS "posicast-hil: not built (libsimavr not found by pkg-config; scripts/install-deps.sh installs "
                   "libsimavr-dev, libsimavrparts1 and libelf-dev)")
    return()
endif()
message(STATUS "posicast-hil: simavr ${SIMAVR_VERSION}")
add_executable(posicast-hil main.cpp wire_log.cpp text.cpp)
# simavr's headers as system headers: their C casts are not ours to warn about.
target_include_directories(posicast-hil SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIRS})
target_link_libraries(posicast-hil PRIVATE posicast_rig posicast_version ${SIMAVR_LINK_LIBRARIES})
posicast_set_warnings(posicast-hil)
set_target_properties(posicast-hil PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
