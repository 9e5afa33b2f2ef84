# posicast_control: plain C++20 and Eigen. No Qt here (checked at configure and at test build).
# Specified-insensitivity shapers solve linear programs with GLPK (libglpk-dev, no pkg-config file).
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(posicast_control STATIC
    polynomial.cpp
    mode.cpp
    impulse_sequence.cpp
    impulse_shapers.cpp
    shaper_registry.cpp
    specified_insensitivity.cpp
    streaming_shaper.cpp
    response_metrics.cpp
    adaptive_tuner.cpp
    delayed_input_tuning.cpp
    estimator.cpp
    iir.cpp
    lti.cpp
    pole_zero_shaper.cpp
    reference_model.cpp
    rls.cpp
    zero_phase_filter.cpp
)
target_include_directories(posicast_control PUBLIC "${PROJECT_SOURCE_DIR}")
target_include_directories(posicast_control PRIVATE "${GLPK_INCLUDE_DIR}")
target_link_libraries(posicast_control PUBLIC Eigen3::Eigen PRIVATE "${GLPK_LIBRARY}")
posicast_set_warnings(posicast_control)
