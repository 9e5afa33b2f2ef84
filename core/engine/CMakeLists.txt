# posicast_engine: experiment configuration, the per-tick pipeline, the real-time worker, queues.
add_library(posicast_engine STATIC
    commands.cpp
    engine.cpp
    experiment.cpp
    modal.cpp
    period_stats.cpp
    pipeline.cpp
    timing_json.cpp
    uncertainty.cpp
)
target_include_directories(posicast_engine PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_engine PUBLIC posicast_control posicast_qft posicast_ident posicast_rig posicast_io Qt6::Core)
posicast_set_warnings(posicast_engine)

# The built-in rig and experiment files, embedded (":/rigs/NAME.json", ":/experiments/NAME.json").
file(GLOB POSICAST_BUILTIN_CONFIGS CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/resources/rigs/*.json" "${PROJECT_SOURCE_DIR}/resources/experiments/*.json")
qt_add_resources(posicast_engine posicast_builtin_configs
    PREFIX "/"
    BASE "${PROJECT_SOURCE_DIR}/resources"
    FILES ${POSICAST_BUILTIN_CONFIGS})
