find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB ARMLINT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(armlint_tests ${ARMLINT_TEST_SOURCES})
target_link_libraries(armlint_tests PRIVATE armlint_core GTest::gtest GTest::gtest_main)
target_include_directories(armlint_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# End-to-end tests run the real binary on the project's samples/ and golden files.
target_compile_definitions(armlint_tests PRIVATE
  ARMLINT_BINARY="$<TARGET_FILE:armlint>"
  ARMLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ARMLINT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
add_dependencies(armlint_tests armlint)
gtest_discover_tests(armlint_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
