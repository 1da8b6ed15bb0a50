cmake_minimum_required(VERSION 3.25)
project(sketchstage VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SKETCHSTAGE_BUILD_TESTS "Build the test suite" ON)
option(SKETCHSTAGE_BUILD_BENCH "Build the benchmarks" ON)
option(SKETCHSTAGE_BUILD_FUZZ "Build the libFuzzer targets (clang, with sanitizers in CMAKE_CXX_FLAGS)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(glm REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(X11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO config lists /usr/include/opencv4 even when OpenCV's headers are not
# installed; CMake refuses a missing include folder, and nothing here includes OpenCV.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_oiio_includes)
  list(FILTER _oiio_includes EXCLUDE REGEX "opencv")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")
endif()
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)

# Determinism rules (DESIGN.md): no contraction into FMA, no fast math, no tuning for the build
# machine's CPU.
# Warnings are errors on project code only.
add_library(sketchstage_flags INTERFACE)
target_compile_options(sketchstage_flags INTERFACE
  -ffp-contract=off -fno-fast-math
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
target_include_directories(sketchstage_flags INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sketchstage_flags INTERFACE
  GLM_FORCE_XYZW_ONLY
  SKETCHSTAGE_VERSION="${PROJECT_VERSION}")
target_link_libraries(sketchstage_flags INTERFACE glm::glm)

# Where the sources are, for the fixtures of tests, benchmarks and the soak only: the program finds
# its own files beside itself (engine/core/program_files.hpp), installed or in this build tree,
# whose share/sketchstage is the sources' assets/ (lib/sketchstage gets the image module).
add_library(sketchstage_source_tree INTERFACE)
target_compile_definitions(sketchstage_source_tree INTERFACE SKETCHSTAGE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/assets ${CMAKE_BINARY_DIR}/share/sketchstage SYMBOLIC)

add_subdirectory(engine)
add_subdirectory(systems)
add_subdirectory(game)
add_subdirectory(tools/demo_site)
add_subdirectory(tools/soak)
include(tools/cmake/install.cmake)

if(SKETCHSTAGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SKETCHSTAGE_BUILD_BENCH)
  add_subdirectory(tools/bench)
endif()
if(SKETCHSTAGE_BUILD_FUZZ)
  add_subdirectory(tools/fuzz)
endif()
