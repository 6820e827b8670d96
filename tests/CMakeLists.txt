find_package(GTest REQUIRED)
# Debian's python3 (with python3-jsonschema from scripts/install-deps), not whichever python3
# comes first on PATH.
find_program(ARMLINT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ARMLINT_PYTHON)
  find_program(ARMLINT_PYTHON python3 REQUIRED)
endif()
include(GoogleTest)

file(GLOB ARMLINT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(armlint_tests ${ARMLINT_TEST_SOURCES})
# The tests' own code needs no speed (the library and the binary they drive keep -O3): -O1
# compiles the 47 GoogleTest files in much less time, which CI's 25 minutes need.
target_compile_options(armlint_tests PRIVATE $<$<CONFIG:Release>:-O1>)
target_link_libraries(armlint_tests PRIVATE armlint_core GTest::gtest GTest::gtest_main)
# The picture commands' pure parts (src/render, src/pack) are tested directly.
target_include_directories(armlint_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
# End-to-end tests run the real binary on the project's samples/ and golden files.
target_compile_definitions(armlint_tests PRIVATE
  ARMLINT_BINARY="$<TARGET_FILE:armlint>"
  ARMLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ARMLINT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
add_dependencies(armlint_tests armlint)
gtest_discover_tests(armlint_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# SARIF output against the official schema, committed in tests/data (a published standard).
add_test(NAME SarifValidatesAgainstTheOfficialSchema
  COMMAND ${ARMLINT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sarif_validate.py $<TARGET_FILE:armlint>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data/sarif-schema-2.1.0.json)
set_tests_properties(SarifValidatesAgainstTheOfficialSchema PROPERTIES SKIP_RETURN_CODE 77)

# The pre-commit hook, run for real by pre-commit in a temporary repository.
add_test(NAME PreCommitHookFailsOnBadAndPassesOnFixed
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/precommit_test.sh ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE_DIR:armlint>)
set_tests_properties(PreCommitHookFailsOnBadAndPassesOnFixed PROPERTIES SKIP_RETURN_CODE 77
  TIMEOUT 300)

# A real LSP client: Debian's Neovim, headless, drives `armlint lsp` on a copy of the sample pack
# (tests/nvim; skipped without nvim).
add_test(NAME NeovimLspClientSeesDiagnosticsFixesAndUnsavedModels
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nvim/run-test $<TARGET_FILE:armlint> ${PROJECT_SOURCE_DIR})
set_tests_properties(NeovimLspClientSeesDiagnosticsFixesAndUnsavedModels PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 180)

# The JSON Schema against the samples and armlint itself (Debian's python3-jsonschema).
add_test(NAME SchemaValidatesSamples
  COMMAND ${ARMLINT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema_validate.py ${PROJECT_SOURCE_DIR}
    $<TARGET_FILE:armlint>)

# The picture commands' pages in Debian's Chromium, driven by playwright-core (tests/browser;
# skipped without them).
foreach(page preview plot)
  add_test(NAME BrowserShows_${page}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run-test ${page}_page_test.js
            $<TARGET_FILE:armlint> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser-${page})
  set_tests_properties(BrowserShows_${page} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
endforeach()

# `cmake --install` and `cpack -G DEB` install the same files, and they work.
add_test(NAME InstallAndDebianPackage
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# Alone: cpack first builds what is out of date in the build tree (its preinstall step), which
# must not relink the binaries other tests are running.
set_tests_properties(InstallAndDebianPackage PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                     RUN_SERIAL TRUE)
