find_package(GTest REQUIRED)
include(GoogleTest)

# sketchstage_test(NAME SOURCES... LIBS libs...): one test executable, its cases registered with ctest.
function(sketchstage_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SKETCHSTAGE_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES ${ARG_PROPERTIES})
endfunction()

add_subdirectory(engine)
add_subdirectory(systems)
add_subdirectory(game)
