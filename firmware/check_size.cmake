# Prints a firmware ELF's flash and RAM use and holds them against the chip:
#   flash = .text + .data (the initial values of .data are stored in flash) <= FLASH (the flash less the
#   bootloader), RAM = .data + .bss + .noinit <= RAM - 512 bytes, the headroom the stack needs (the deepest
#   call chain with an interrupt on top; posicast-hil reports the stack depth it measured).
# Run: cmake -DSIZE=avr-size -DELF=file.elf -DBOARD=name -DFLASH=bytes -DRAM=bytes [-DREPORT_ONLY=ON] -P check_size.cmake
# With REPORT_ONLY it prints and never fails (the build's report); without it, it is the test.

set(stack_headroom 512)
execute_process(COMMAND "${SIZE}" -A "${ELF}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ELF}: avr-size failed (${rc})")
endif()
foreach(section text data bss noinit)
    set(${section} 0)
    if(out MATCHES "\n\\.${section}[ \t]+([0-9]+)")
        set(${section} ${CMAKE_MATCH_1})
    endif()
endforeach()
math(EXPR flash_used "${text} + ${data}")
math(EXPR ram_used "${data} + ${bss} + ${noinit}")
math(EXPR ram_limit "${RAM} - ${stack_headroom}")
math(EXPR stack_left "${RAM} - ${ram_used}")
math(EXPR flash_permille "1000 * ${flash_used} / ${FLASH}")
math(EXPR ram_permille "1000 * ${ram_used} / ${RAM}")
string(REGEX REPLACE "([0-9])$" ".\\1" flash_percent "${flash_permille}")
string(REGEX REPLACE "([0-9])$" ".\\1" ram_percent "${ram_permille}")
get_filename_component(name "${ELF}" NAME)
message("${name} (${BOARD}): flash ${flash_used} of ${FLASH} bytes (${flash_percent} %), "
        "RAM ${ram_used} of ${RAM} bytes (${ram_percent} %), ${stack_left} bytes left for the stack (at least ${stack_headroom} wanted)")
if(REPORT_ONLY)
    return()
endif()
if(text EQUAL 0)
    message(FATAL_ERROR "${ELF}: no .text section in: ${out}")
endif()
if(flash_used GREATER FLASH)
    message(FATAL_ERROR "${name}: ${flash_used} bytes of flash do not fit the ${FLASH} bytes ${BOARD} has beside its bootloader")
endif()
if(ram_used GREATER ram_limit)
    message(FATAL_ERROR "${name}: ${ram_used} bytes of RAM leave ${stack_left} of ${RAM} for the stack, less than ${stack_headroom}")
endif()
