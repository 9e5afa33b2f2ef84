# posicast_io: the strict JSON reader of every Posicast file (Qt Core), QFT designs as JSON with the
# built-in designs, and identifications and calibrations as JSON. Rig and experiment files are read with it by core/engine.
add_library(posicast_io STATIC
    identification_json.cpp
    json_reader.cpp
    mode_json.cpp
    qft_design_json.cpp
)
target_include_directories(posicast_io PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_io PUBLIC posicast_qft posicast_ident Qt6::Core)
qt_add_resources(posicast_io qft_designs
    PREFIX "/qft"
    BASE "${PROJECT_SOURCE_DIR}/resources/qft"
    FILES "${PROJECT_SOURCE_DIR}/resources/qft/pendulum.json")
posicast_set_warnings(posicast_io)
