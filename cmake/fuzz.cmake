# Flags for the libFuzzer build (-DARMLINT_FUZZ=ON): everything is compiled with the fuzzer's
# coverage instrumentation and with ASan and UBSan, and any UB stops the run (a finding, not a
# log line). Only the fuzz targets link libFuzzer's main (fuzz/CMakeLists.txt).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ARMLINT_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
endif()
if(ARMLINT_SANITIZE)
  message(FATAL_ERROR "ARMLINT_FUZZ already builds with ASan and UBSan; drop ARMLINT_SANITIZE")
endif()
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                    -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=address,undefined)
# RapidJSON 1.1's member iterators define == and != for a const other side only, which C++20's
# reversed comparisons make ambiguous to clang in our code's `it != doc.MemberEnd()`; GCC does
# not warn. The comparison is the one intended either way.
add_compile_options(-Wno-ambiguous-reversed-operator)
add_compile_options(-fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/ubsan-ignorelist.txt)
