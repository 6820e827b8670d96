# libFuzzer targets (fuzz/README.md): each is armlint_core, the shared invariants and one
# LLVMFuzzerTestOneInput, linked with libFuzzer's main.
add_library(armlint_fuzz_support STATIC invariants.cpp check_harness.cpp)
target_link_libraries(armlint_fuzz_support PUBLIC armlint_core)

function(armlint_fuzz_target name)
  add_executable(fuzz_${name} fuzz_${name}.cpp ${ARGN})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fuzz_${name} PRIVATE armlint_fuzz_support Threads::Threads)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

armlint_fuzz_target(check)
armlint_fuzz_target(asm)
armlint_fuzz_target(sample sample_request.cpp)
armlint_fuzz_target(pack)
# armlint.toml's reader (src/config).
armlint_fuzz_target(config)
