# Fails if a translatable string of the sources is missing from a translations/*.ts file or is left
# unfinished there. lupdate runs on a copy, so the checked-in files are never touched.
# Run: cmake -DLUPDATE=<lupdate> -DROOT=<source dir> -DWORK=<scratch dir> -P check_translations.cmake

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(GLOB tsFiles "${ROOT}/translations/*.ts")
if(NOT tsFiles)
    message(FATAL_ERROR "no translations found in ${ROOT}/translations")
endif()
set(dirs "${ROOT}/app" "${ROOT}/ui" "${ROOT}/core/rig" "${ROOT}/core/io" "${ROOT}/core/engine" "${ROOT}/core/storage")
set(failed "")
foreach(ts IN LISTS tsFiles)
    get_filename_component(name "${ts}" NAME)
    configure_file("${ts}" "${WORK}/${name}" COPYONLY)
    execute_process(COMMAND "${LUPDATE}" -no-obsolete -locations none -extensions cpp,hpp -I "${ROOT}" ${dirs} -ts "${WORK}/${name}"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "lupdate failed on ${name}:\n${output}")
    endif()
    # Unfinished, or finished but empty (a plural form left blank reads as nothing on screen).
    file(STRINGS "${WORK}/${name}" unfinished REGEX "type=\"unfinished\"|<numerusform></numerusform>|<translation></translation>")
    list(LENGTH unfinished count)
    if(count GREATER 0)
        # Name the source texts, so the fix is obvious.
        file(READ "${WORK}/${name}" content)
        string(REGEX MATCHALL "<source>[^<]*</source>[ \n\t]*(<comment>[^<]*</comment>[ \n\t]*)?<translation( type=\"unfinished\"|>[ \n\t]*<numerusform></numerusform>|></translation>)" missing "${content}")
        list(JOIN missing "\n" missingText)
        list(APPEND failed "${name}: ${count} string(s) untranslated:\n${missingText}")
    endif()
endforeach()
if(failed)
    list(JOIN failed "\n" text)
    message(FATAL_ERROR "Translations incomplete (run: cmake --build <build> --target update_translations, then translate):\n${text}")
endif()
message(STATUS "All translations complete")
