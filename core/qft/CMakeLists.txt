# posicast_qft: plain C++20 and Eigen over posicast_control. No Qt here.
# Plant coefficients are expressions in the uncertain parameters, evaluated by muparser (libmuparser-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

add_library(posicast_qft STATIC
    analysis.cpp
    bounds.cpp
    controller.cpp
    design.cpp
    evaluation.cpp
    frequency_grid.cpp
    plant_family.cpp
    rational.cpp
    specification.cpp
)
target_include_directories(posicast_qft PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_qft PUBLIC posicast_control PRIVATE PkgConfig::MUPARSER)
posicast_set_warnings(posicast_qft)
