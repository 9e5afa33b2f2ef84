# posicast_study: studies above the engine (Monte-Carlo over a rig's uncertain parameters), in parallel.
find_package(Threads REQUIRED)
add_library(posicast_study STATIC
    robustness_study.cpp
)
target_include_directories(posicast_study PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_study PUBLIC posicast_engine Threads::Threads)
posicast_set_warnings(posicast_study)
