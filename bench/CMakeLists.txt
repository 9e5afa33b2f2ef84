# Google Benchmark programs: bench/<layer>/bench_<what>.cpp becomes bench_<layer>_<what>, linked with
# that layer. Built by the run and test commands, run by hand (docs/benchmarks.md), never by CI.
find_package(benchmark REQUIRED)

foreach(layer control qft ident rig engine storage study ui)
    file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/bench_*.cpp")
    foreach(source IN LISTS sources)
        get_filename_component(what "${source}" NAME_WE)
        string(REPLACE "bench_" "bench_${layer}_" name "${what}")
        add_executable(${name} "${source}")
        target_link_libraries(${name} PRIVATE posicast_${layer} benchmark::benchmark)
        posicast_set_warnings(${name})
        set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
    endforeach()
endforeach()
