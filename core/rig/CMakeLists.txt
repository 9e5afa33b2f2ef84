# posicast_rig: the Rig interface, simulations, the serial codec and transport.
add_library(posicast_rig STATIC
    encoder.cpp
    flexible_arm.cpp
    pendulum.cpp
    protocol/cobs.cpp
    protocol/crc16.cpp
    protocol/frame.cpp
    protocol/messages.cpp
    realtime.cpp
    serial_rig.cpp
)
target_include_directories(posicast_rig PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_rig PUBLIC posicast_control Qt6::Core PRIVATE Qt6::SerialPort)
posicast_set_warnings(posicast_rig)
