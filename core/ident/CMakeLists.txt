# posicast_ident: system identification on recorded signals, plain C++20 over posicast_control. No Qt here.
# Spectra use FFTW3 (libfftw3-dev, double precision).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

add_library(posicast_ident STATIC
    spectra.cpp
    modal_fit.cpp
    excitation.cpp
    recommendation.cpp
    identification.cpp
)
target_include_directories(posicast_ident PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(posicast_ident PUBLIC posicast_control PRIVATE PkgConfig::FFTW3)
posicast_set_warnings(posicast_ident)
