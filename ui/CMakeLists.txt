# posicast_workbench: the live workbench without a screen (rig, engine, recorder and serial lifecycle).
# With the channel labels and rig descriptions in the interface's language (channel_labels), which the
# windows use too. Qt Core only: no window, dock or widget (checked by tests/layering/check_layers.cmake and below).
add_library(posicast_workbench STATIC
    channel_labels.cpp
    channel_labels.hpp
    workbench/locale_number.hpp
    workbench/workbench.cpp
    workbench/workbench.hpp
)
target_include_directories(posicast_workbench PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_workbench PUBLIC posicast_storage posicast_engine posicast_rig Qt6::Core)
posicast_set_warnings(posicast_workbench)

# posicast_ui: windows, docks, plots, the Nichols editor, the session browser.
add_library(posicast_ui STATIC
    about_dialog.cpp
    about_dialog.hpp
    calibrate/calibrate_window.cpp
    calibrate/calibrate_window.hpp
    calibrate/frf_plot.cpp
    calibrate/frf_plot.hpp
    emergency_stop_keys.cpp
    emergency_stop_keys.hpp
    form_fields.cpp
    form_fields.hpp
    main_window.cpp
    main_window.hpp
    message_banner.cpp
    message_banner.hpp
    docks/reference_dock.cpp
    docks/reference_dock.hpp
    docks/rig_dock.cpp
    docks/rig_dock.hpp
    docks/shaping_dock.cpp
    docks/shaping_dock.hpp
    docks/stats_dock.cpp
    docks/stats_dock.hpp
    plots/decimation.cpp
    plots/decimation.hpp
    plots/live_plots.cpp
    plots/live_plots.hpp
    plots/plot_timeline.cpp
    plots/plot_timeline.hpp
    plots/sample_history.cpp
    plots/sample_history.hpp
    plots/time_plot.cpp
    plots/time_plot.hpp
    qft/design_document.cpp
    qft/design_document.hpp
    qft/design_tables.cpp
    qft/design_tables.hpp
    qft/nichols_chart.cpp
    qft/nichols_chart.hpp
    qft/qft_designer_window.cpp
    qft/qft_designer_window.hpp
    robustness/robustness_window.cpp
    robustness/robustness_window.hpp
    sessions/compare_window.cpp
    sessions/compare_window.hpp
    sessions/filter_controls.cpp
    sessions/filter_controls.hpp
    sessions/lab_browser.cpp
    sessions/lab_browser.hpp
    sessions/recording_details_bar.cpp
    sessions/recording_details_bar.hpp
    sessions/replay_window.cpp
    sessions/replay_window.hpp
    sessions/session_browser.cpp
    sessions/session_browser.hpp
    sessions/session_export.cpp
    sessions/session_export.hpp
    sessions/session_summary.cpp
    sessions/session_summary.hpp
    sessions/session_table.cpp
    sessions/session_table.hpp
)
target_include_directories(posicast_ui PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_ui
    PUBLIC posicast_workbench posicast_ident posicast_study posicast_storage posicast_engine posicast_io posicast_qft posicast_rig posicast_control
           Qt6::Widgets Qt6::Charts Qt6::SerialPort Qt6::Svg
    PUBLIC posicast_version)
posicast_set_warnings(posicast_ui)
