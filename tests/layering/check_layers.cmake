# Include rules of docs/ARCHITECTURE.md, checked on the sources under ROOT/core:
#  - core/control, core/qft and core/ident include no Qt header;
#  - nothing under core/ includes a widget or chart header;
#  - no layer includes a layer above it;
#  - ui/workbench (the widget-free workbench) includes no widget, chart or GUI header and nothing else of ui/.
# Run: cmake -DROOT=<source dir> -P check_layers.cmake   (exits non-zero and lists every violation)

if(NOT DEFINED ROOT)
    message(FATAL_ERROR "check_layers.cmake: pass -DROOT=<source dir>")
endif()

# Layer order, bottom up; a layer may include only itself and those before it.
set(order control qft ident rig engine storage study)
set(violations "")

function(scan layer)
    file(GLOB_RECURSE files "${ROOT}/core/${layer}/*.hpp" "${ROOT}/core/${layer}/*.cpp" "${ROOT}/core/${layer}/*.h")
    list(FIND order ${layer} rank)
    foreach(f IN LISTS files)
        file(STRINGS "${f}" includes REGEX "^[ \t]*#[ \t]*include")
        file(RELATIVE_PATH rel "${ROOT}" "${f}")
        foreach(line IN LISTS includes)
            if(layer STREQUAL "control" OR layer STREQUAL "qft" OR layer STREQUAL "ident")
                if(line MATCHES "[<\"](Qt[A-Za-z]*/|Q[A-Z][A-Za-z]*[>\"])")
                    list(APPEND violations "${rel}: a Qt header in core/${layer} (${line})")
                endif()
            endif()
            if(line MATCHES "[<\"](QtWidgets|QtCharts|QWidget|QMainWindow|QDialog|QChart|QApplication|QPushButton|QLabel)[/>\"]|[\"]ui/")
                list(APPEND violations "${rel}: a widget header in core/ (${line})")
            endif()
            foreach(other IN LISTS order)
                list(FIND order ${other} otherRank)
                if(otherRank GREATER rank AND line MATCHES "[\"<]core/${other}/")
                    list(APPEND violations "${rel}: core/${layer} includes the higher layer core/${other} (${line})")
                endif()
            endforeach()
        endforeach()
    endforeach()
    set(violations "${violations}" PARENT_SCOPE)
endfunction()

foreach(layer IN LISTS order)
    scan(${layer})
endforeach()

# The workbench is below every window: Qt Core and core/ only.
file(GLOB_RECURSE workbench_files "${ROOT}/ui/workbench/*.hpp" "${ROOT}/ui/workbench/*.cpp")
foreach(f IN LISTS workbench_files)
    file(STRINGS "${f}" includes REGEX "^[ \t]*#[ \t]*include")
    file(RELATIVE_PATH rel "${ROOT}" "${f}")
    foreach(line IN LISTS includes)
        if(line MATCHES "[<\"](QtWidgets|QtCharts|QtGui|QWidget|QMainWindow|QDialog|QDockWidget|QChart|QApplication|QGuiApplication|QPushButton|QLabel|QAction|QPainter)[/>\"]")
            list(APPEND violations "${rel}: a widget or GUI header in the workbench (${line})")
        endif()
        if(line MATCHES "[\"<]ui/" AND NOT line MATCHES "[\"<]ui/workbench/")
            list(APPEND violations "${rel}: the workbench includes a window, dock or plot (${line})")
        endif()
    endforeach()
endforeach()

if(violations)
    list(JOIN violations "\n  " text)
    message(FATAL_ERROR "Layer rules broken:\n  ${text}")
endif()
message(STATUS "Layer rules hold under ${ROOT}/core and ${ROOT}/ui/workbench")
