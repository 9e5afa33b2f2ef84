# The layers of docs/ARCHITECTURE.md, bottom up: a layer may include and link only itself and those
# before it. Read by the configure-time link rules (PosicastLayers.cmake) and by the layer check
# (tests/layering/check_layers.cmake). Each layer's folder, and the folder of each target's sources.
set(POSICAST_LAYER_ORDER control qft rig io engine storage ui app)
set(POSICAST_LAYER_FOLDER_control core/control)
set(POSICAST_LAYER_FOLDER_qft core/qft)
set(POSICAST_LAYER_FOLDER_rig core/rig)
set(POSICAST_LAYER_FOLDER_io core/io)
set(POSICAST_LAYER_FOLDER_engine core/engine)
set(POSICAST_LAYER_FOLDER_storage core/storage)
set(POSICAST_LAYER_FOLDER_ui ui)
set(POSICAST_LAYER_FOLDER_app app)
# target -> layer, and the folder its sources are in (what its includes are read from)
set(POSICAST_TARGETS posicast_control posicast_qft posicast_rig posicast_io posicast_engine posicast_storage
                     posicast_workbench posicast_ui posicast_appcommon posicast posicast-cli posicast-rigd)
foreach(layer control qft rig io engine storage ui)
    set(POSICAST_TARGET_LAYER_posicast_${layer} ${layer})
    set(POSICAST_TARGET_FOLDER_posicast_${layer} ${POSICAST_LAYER_FOLDER_${layer}})
endforeach()
# The widget-free workbench is part of ui/ (below every window, checked by the layer check).
set(POSICAST_TARGET_LAYER_posicast_workbench ui)
set(POSICAST_TARGET_FOLDER_posicast_workbench ui/workbench)
foreach(target posicast_appcommon posicast posicast-cli posicast-rigd)
    set(POSICAST_TARGET_LAYER_${target} app)
endforeach()
set(POSICAST_TARGET_FOLDER_posicast_appcommon app/common)
set(POSICAST_TARGET_FOLDER_posicast app/gui)
set(POSICAST_TARGET_FOLDER_posicast-cli app/cli)
set(POSICAST_TARGET_FOLDER_posicast-rigd app/rigd)
