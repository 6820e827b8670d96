# armlint_bench: generates synthetic valid armature files and measures, in one run and on the same
# bytes, the bare RapidJSON SAX pass, the checker in-process and the whole `armlint check`
# process. Built with the project, never run by ctest: `./build/bench/armlint_bench`.
add_executable(armlint_bench main.cpp generate.cpp measure.cpp lsp_latency.cpp)
# The bare pass uses the checker's own reader flags and chunked stream (internal headers).
target_include_directories(armlint_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
# libzip writes the pack's jar (armlint itself opens libzip at run time, only to read).
target_link_libraries(armlint_bench PRIVATE armlint_core zip)
target_compile_definitions(armlint_bench PRIVATE ARMLINT_BINARY="$<TARGET_FILE:armlint>")
add_dependencies(armlint_bench armlint)
