# armlint_bench: generates synthetic valid armature files and measures, in one run and on the same
# bytes, the bare RapidJSON SAX pass, the checker in-process and the whole `armlint check`
# process. Built with the project, never run by ctest: `./build/bench/armlint_bench`.
add_executable(armlint_bench main.cpp generate.cpp measure.cpp startup.cpp stream.cpp lsp_latency.cpp)
# The bare pass uses the checker's own reader flags and chunked stream (internal headers).
target_include_directories(armlint_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
# libzip writes the pack's jar (armlint itself opens libzip at run time, only to read).
target_link_libraries(armlint_bench PRIVATE armlint_core zip)
# The start-up rows' reference: a hello-world with armlint's compiler flags (the directory's
# compile options), fmt linked as armlint links it, and armlint's runtime link options.
add_executable(armlint_hello hello.cpp)
if(ARMLINT_FMT_HEADER_ONLY)
  target_link_libraries(armlint_hello PRIVATE fmt::fmt-header-only)
else()
  target_link_libraries(armlint_hello PRIVATE fmt::fmt)
endif()
target_link_libraries(armlint_hello PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
target_link_options(armlint_hello PRIVATE ${ARMLINT_BINARY_LINK_OPTIONS})
target_compile_definitions(armlint_bench PRIVATE ARMLINT_BINARY="$<TARGET_FILE:armlint>"
  ARMLINT_HELLO="$<TARGET_FILE:armlint_hello>")
add_dependencies(armlint_bench armlint armlint_hello)
