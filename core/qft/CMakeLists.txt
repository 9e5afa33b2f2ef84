# posicast_qft: plain C++20 and Eigen over posicast_control. No Qt here.
# Plant coefficients are expressions in the uncertain parameters, evaluated by muparser (libmuparser-dev);
# automatic loop and prefilter shaping optimise with NLopt (libnlopt-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

add_library(posicast_qft STATIC
    analysis.cpp
    bounds.cpp
    controller.cpp
    controller_structure.cpp
    design.cpp
    evaluation.cpp
    frequency_grid.cpp
    loop_shaping.cpp
    measured_template.cpp
    plant_family.cpp
    prefilter_shaping.cpp
    rational.cpp
    specification.cpp
    step_specs.cpp
)
target_include_directories(posicast_qft PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_qft PUBLIC posicast_control PRIVATE PkgConfig::MUPARSER PkgConfig::NLOPT)
posicast_set_warnings(posicast_qft)
