# The reference firmware (docs/firmware/posicast_rig) for real boards, built from Debian's gcc-avr, avr-libc
# and arduino-core-avr as the Arduino IDE builds it: the sketch and the board's Arduino core compiled with
# avr-gcc/avr-g++, linked with unused sections dropped. One ELF per board,
# firmware/posicast_rig-<board>.elf in the build tree; each link prints its flash and RAM use (avr-size) and
# the test firmware_size_<board> holds them against the chip. Built only when the AVR toolchain and the
# Arduino core are found.

find_program(POSICAST_AVR_GCC avr-gcc)
find_program(POSICAST_AVR_GXX avr-g++)
find_program(POSICAST_AVR_SIZE avr-size)
set(POSICAST_ARDUINO_AVR_DIR "/usr/share/arduino/hardware/arduino/avr" CACHE PATH
    "The Arduino AVR core (Debian's arduino-core-avr): cores/arduino and variants/")
set(core "${POSICAST_ARDUINO_AVR_DIR}/cores/arduino")
if(NOT POSICAST_AVR_GCC OR NOT POSICAST_AVR_GXX OR NOT POSICAST_AVR_SIZE OR NOT EXISTS "${core}/Arduino.h")
    message(STATUS "Firmware for real boards: not built (needs avr-gcc, avr-g++, avr-size and the Arduino AVR core "
                   "in ${POSICAST_ARDUINO_AVR_DIR}; scripts/install-deps.sh installs gcc-avr, avr-libc and arduino-core-avr)")
    return()
endif()
message(STATUS "Firmware for real boards: ${POSICAST_AVR_GCC}, Arduino core ${core}")

set(sketch "${PROJECT_SOURCE_DIR}/docs/firmware/posicast_rig/posicast_rig.ino")
file(GLOB core_sources "${core}/*.c" "${core}/*.cpp" "${core}/*.S")
# Debian's WString.cpp does not compile with Debian's avr-gcc 5.4; the sketch uses no String.
list(FILTER core_sources EXCLUDE REGEX "/WString\\.cpp$")
list(SORT core_sources)

set(POSICAST_FIRMWARE_ELVES "")

# posicast_add_firmware(BOARD MCU VARIANT BOARD_MACRO FLASH_BYTES RAM_BYTES): the limits are the chip's flash
# less its bootloader (boards.txt's upload.maximum_size) and its SRAM.
function(posicast_add_firmware board mcu variant boardMacro flashBytes ramBytes)
    set(dir "${CMAKE_CURRENT_BINARY_DIR}/${board}")
    set(flags -mmcu=${mcu} -DF_CPU=16000000L -DARDUINO=10807 -DARDUINO_${boardMacro} -DARDUINO_ARCH_AVR
              -I${core} -I${POSICAST_ARDUINO_AVR_DIR}/variants/${variant}
              -Os -g -ffunction-sections -fdata-sections -MMD)
    set(cxxflags -std=gnu++11 -fpermissive -fno-exceptions -fno-threadsafe-statics -Wno-error=narrowing)
    set(objects "")
    foreach(source IN LISTS core_sources ITEMS "${sketch}")
        get_filename_component(name "${source}" NAME)
        set(object "${dir}/${name}.o")
        if(name MATCHES "\\.c$")
            set(compile "${POSICAST_AVR_GCC}" ${flags} -std=gnu11 -c "${source}")
        elseif(name MATCHES "\\.S$")
            set(compile "${POSICAST_AVR_GCC}" ${flags} -x assembler-with-cpp -c "${source}")
        elseif(name MATCHES "\\.ino$")   # the sketch: C++ that includes Arduino.h itself
            set(compile "${POSICAST_AVR_GXX}" ${flags} ${cxxflags} -Wall -Wextra -x c++ -c "${source}")
        else()
            set(compile "${POSICAST_AVR_GXX}" ${flags} ${cxxflags} -c "${source}")
        endif()
        add_custom_command(OUTPUT "${object}"
            COMMAND ${CMAKE_COMMAND} -E make_directory "${dir}"
            COMMAND ${compile} -o "${object}" -MF "${object}.d"
            DEPENDS "${source}"
            DEPFILE "${object}.d"
            COMMENT "avr-gcc (${board}) ${name}"
            VERBATIM)
        list(APPEND objects "${object}")
    endforeach()
    set(elf "${CMAKE_CURRENT_BINARY_DIR}/posicast_rig-${board}.elf")
    add_custom_command(OUTPUT "${elf}"
        COMMAND "${POSICAST_AVR_GCC}" -mmcu=${mcu} -Os -Wl,--gc-sections ${objects} -lm -o "${elf}"
        COMMAND ${CMAKE_COMMAND} -DSIZE=${POSICAST_AVR_SIZE} -DELF=${elf} -DBOARD=${board}
                -DFLASH=${flashBytes} -DRAM=${ramBytes} -DREPORT_ONLY=ON -P "${CMAKE_CURRENT_SOURCE_DIR}/check_size.cmake"
        DEPENDS ${objects} "${CMAKE_CURRENT_SOURCE_DIR}/check_size.cmake"
        COMMENT "Linking the firmware for ${board} (${mcu})"
        VERBATIM)
    set(POSICAST_FIRMWARE_ELVES ${POSICAST_FIRMWARE_ELVES} "${elf}" PARENT_SCOPE)
    if(POSICAST_BUILD_TESTS)
        add_test(NAME firmware_size_${board}
            COMMAND ${CMAKE_COMMAND} -DSIZE=${POSICAST_AVR_SIZE} -DELF=${elf} -DBOARD=${board}
                    -DFLASH=${flashBytes} -DRAM=${ramBytes} -P "${CMAKE_CURRENT_SOURCE_DIR}/check_size.cmake")
        set_tests_properties(firmware_size_${board} PROPERTIES LABELS firmware)
    endif()
endfunction()

# Arduino Mega 2560: 256 KiB flash less the 8 KiB stk500v2 bootloader, 8 KiB SRAM.
posicast_add_firmware(mega2560 atmega2560 mega AVR_MEGA2560 253952 8192)
# Arduino Uno: 32 KiB flash less the 512-byte optiboot, 2 KiB SRAM.
posicast_add_firmware(uno atmega328p standard AVR_UNO 32256 2048)

add_custom_target(posicast_firmware ALL DEPENDS ${POSICAST_FIRMWARE_ELVES})
# For the programs and tests that run the firmware (posicast-hil, tests/app/tst_hil.cpp).
set(POSICAST_FIRMWARE_DIR "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)
