cmake_minimum_required(VERSION 3.25)
project(armlint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(ARMLINT_WERROR "Treat compiler warnings as errors" OFF)
option(ARMLINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARMLINT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ARMLINT_BUILD_BENCH "Build the benchmark in bench/ (not run by ctest)" ON)
# A shipped binary starts faster with fmt compiled in; a test build compiles faster against the
# shared library (header-only fmt is compiled again in every file that formats).
option(ARMLINT_FMT_HEADER_ONLY "Compile fmt into armlint instead of linking libfmt" ON)
# The libFuzzer targets in fuzz/ (clang only): armlint_core and the targets, nothing else, so
# that CI's fuzz smoke run builds quickly (fuzz/README.md).
option(ARMLINT_FUZZ "Build only the libFuzzer targets (clang; implies ASan and UBSan)" OFF)

find_package(RapidJSON REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

# libgit2 (ignore rules) and libzip (archives) are opened at run time, only when a walk or an
# archive needs them (src/pack/shared_library.hpp): the build needs their headers and SONAMEs.
function(armlint_runtime_library package module library out_soname)
  pkg_check_modules(${package} REQUIRED ${module})
  find_library(${package}_FILE NAMES ${library} HINTS ${${package}_LIBRARY_DIRS} REQUIRED)
  execute_process(COMMAND objdump -p ${${package}_FILE} OUTPUT_VARIABLE dump
                  COMMAND_ERROR_IS_FATAL ANY)
  if(NOT dump MATCHES "SONAME +([^\n ]+)")
    message(FATAL_ERROR "no SONAME in ${${package}_FILE}")
  endif()
  set(${out_soname} ${CMAKE_MATCH_1} PARENT_SCOPE)
  set(${package}_INCLUDE_DIRS ${${package}_INCLUDE_DIRS} PARENT_SCOPE)
endfunction()
armlint_runtime_library(LIBGIT2 libgit2 git2 ARMLINT_LIBGIT2_SONAME)
armlint_runtime_library(LIBZIP libzip zip ARMLINT_LIBZIP_SONAME)

# Forge's arithmetic is float32 with round-to-nearest for every operation: no contraction into
# FMA and no fast-math anywhere, or `armlint sample` stops matching Forge bit for bit.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)
# Sections per function let the linker drop unused code: a smaller binary faults in fewer pages
# at start-up, which is most of a one-file pre-commit run.
add_compile_options(-ffunction-sections -fdata-sections)
if(ARMLINT_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 reports -Wrestrict for `"literal" + std::string` at -O2 and above, a false positive
# (GCC bug 105651) that depends on inlining; it is not a warning about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(ARMLINT_FUZZ)
  include(cmake/fuzz.cmake)
endif()
if(ARMLINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # The tests start the sanitized binary hundreds of times: without position-independent code and
  # with the sanitizer runtimes linked in, its start-up takes half as long (the dynamic loader's
  # relocations were most of it).
  add_link_options(-no-pie)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_link_options(-static-libasan -static-libubsan)
  endif()
endif()

file(GLOB ARMLINT_LIBRARY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/config/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pack/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/json/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/kinds/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/kinds/*/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/evaluate/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/render/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/render/sample/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/report/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/fix/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lsp/*.cpp)
if(ARMLINT_FUZZ)
  # The fuzz targets draw no pictures and serve no editor: the picture renderers (read only by
  # the CLI) and the language server are left out; the sample documents (src/render/sample) are
  # what fuzz_sample checks.
  list(FILTER ARMLINT_LIBRARY_SOURCES EXCLUDE REGEX "/src/render/[^/]+$|/src/lsp/")
endif()
add_library(armlint_core STATIC ${ARMLINT_LIBRARY_SOURCES})
# The files that instantiate RapidJSON's reader with a kind's walker (each kind's check.cpp):
# GCC's default budget for inlining into one translation unit stops short of RapidJSON's own
# whitespace skipper once the walker's callbacks are inlined into its parse loop, which costs the
# checker about 7 % of its instructions on a big file (callgrind, bench/README.md).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  file(GLOB ARMLINT_KIND_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/src/kinds/*/check.cpp)
  set_source_files_properties(${ARMLINT_KIND_CHECKS}
    PROPERTIES COMPILE_OPTIONS "--param=inline-unit-growth=80")
endif()
target_include_directories(armlint_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(armlint_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(armlint_core SYSTEM PUBLIC ${RAPIDJSON_INCLUDE_DIRS})
target_include_directories(armlint_core SYSTEM PRIVATE ${LIBGIT2_INCLUDE_DIRS}
                           ${LIBZIP_INCLUDE_DIRS})
# The version is written once, in project() above; code reads it from this generated header.
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/armlint/version.hpp @ONLY)
target_include_directories(armlint_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(armlint_core PRIVATE TOML_HEADER_ONLY=1
  ARMLINT_LIBGIT2_SONAME="${ARMLINT_LIBGIT2_SONAME}" ARMLINT_LIBZIP_SONAME="${ARMLINT_LIBZIP_SONAME}")
target_link_libraries(armlint_core PUBLIC ${CMAKE_DL_LIBS})
# Header-only fmt and toml++, and the C++ runtime linked in: a pre-commit run on one file is
# mostly process start-up, and every shared library costs part of the 5 ms budget.
if(ARMLINT_FMT_HEADER_ONLY)
  target_link_libraries(armlint_core PUBLIC fmt::fmt-header-only)
else()
  target_link_libraries(armlint_core PUBLIC fmt::fmt)
endif()

if(ARMLINT_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

file(GLOB ARMLINT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(armlint ${ARMLINT_CLI_SOURCES})
target_include_directories(armlint PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(armlint PRIVATE armlint_core CLI11::CLI11 Threads::Threads)
# How the shipped binary links its runtime; bench/ builds its hello-world reference the same way.
set(ARMLINT_BINARY_LINK_OPTIONS -static-libstdc++ -static-libgcc -Wl,--gc-sections -Wl,-O1)
target_link_options(armlint PRIVATE ${ARMLINT_BINARY_LINK_OPTIONS})

include(cmake/install.cmake)

if(ARMLINT_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(ARMLINT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
