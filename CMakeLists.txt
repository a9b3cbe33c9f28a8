cmake_minimum_required(VERSION 3.22)
project(scribble VERSION 0.1.0 DESCRIPTION "Photographs to plotter line art with the tone right"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SCRIBBLE_WERROR "Treat compiler warnings as errors" OFF)
option(SCRIBBLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SCRIBBLE_TESTS "Build the test suite" ON)
option(SCRIBBLE_BENCH "Build the benchmarks" ON)
option(SCRIBBLE_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)
option(SCRIBBLE_PYTHON "Build the Python module (python/) when pybind11, Python and NumPy are found"
       ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ScribbleFlags)

# Dependencies: all from Debian 12 packages (scripts/install-deps.sh), linked PRIVATE.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(SCRIBBLE_PYTHON)
  include(ScribblePython)  # optional: sets SCRIBBLE_PYTHON_FOUND
endif()

# One static library per pipeline stage (src/<stage>/*.cpp), so a stage and its tests build
# without the others. `scribble` is the whole library.
function(scribble_stage name)
  cmake_parse_arguments(S "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(scribble_${name} STATIC ${srcs} ${S_EXTRA_SOURCES})
  target_include_directories(scribble_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include
                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(scribble_${name} PUBLIC ${S_PUBLIC_DEPS} PRIVATE ${S_PRIVATE_DEPS})
  scribble_set_flags(scribble_${name})
endfunction()

include(EmbedFile)
embed_file(${PROJECT_SOURCE_DIR}/data/camera.png ${PROJECT_BINARY_DIR}/generated/sample_camera.cpp
           kSampleCameraPng)

scribble_stage(core PRIVATE_DEPS PNG::PNG JPEG::JPEG)
target_sources(scribble_core PRIVATE ${PROJECT_BINARY_DIR}/generated/sample_camera.cpp)
scribble_stage(geometry PUBLIC_DEPS scribble_core PRIVATE_DEPS CGAL::CGAL)
scribble_stage(colour PUBLIC_DEPS scribble_core)
scribble_stage(stipple PUBLIC_DEPS scribble_core
               PRIVATE_DEPS scribble_geometry CGAL::CGAL Eigen3::Eigen Threads::Threads)
scribble_stage(tsp PUBLIC_DEPS scribble_core PRIVATE_DEPS scribble_geometry)
scribble_stage(connect PUBLIC_DEPS scribble_core PRIVATE_DEPS scribble_geometry scribble_tsp)
scribble_stage(output PUBLIC_DEPS scribble_core scribble_colour
               PRIVATE_DEPS scribble_plot PkgConfig::CAIRO)
scribble_stage(evaluate PUBLIC_DEPS scribble_core scribble_colour
               PRIVATE_DEPS scribble_output scribble_geometry)
scribble_stage(rd PUBLIC_DEPS scribble_core PRIVATE_DEPS scribble_geometry)
scribble_stage(plot PUBLIC_DEPS scribble_core PRIVATE_DEPS scribble_geometry)
scribble_stage(pipeline PUBLIC_DEPS scribble_core scribble_colour
               PRIVATE_DEPS scribble_stipple scribble_connect scribble_rd scribble_output
                            scribble_evaluate)

add_library(scribble INTERFACE)
target_link_libraries(scribble INTERFACE scribble_core scribble_colour scribble_geometry
                      scribble_stipple scribble_tsp scribble_connect scribble_output
                      scribble_evaluate scribble_rd scribble_plot scribble_pipeline)

# The CLI's commands and its flags -> options mapping (apps/scribble/), shared with the studio.
file(GLOB app_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/scribble/*.cpp)
list(REMOVE_ITEM app_srcs ${PROJECT_SOURCE_DIR}/apps/scribble/main.cpp)
add_library(scribble_front STATIC ${app_srcs})
target_include_directories(scribble_front PUBLIC ${PROJECT_SOURCE_DIR}/apps/scribble
                           PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(scribble_front PUBLIC scribble CLI11::CLI11)
scribble_set_flags(scribble_front)

# scribble studio (apps/scribble/studio/): the local web app, its page embedded.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)
embed_file(${PROJECT_SOURCE_DIR}/apps/scribble/studio/page.html
           ${PROJECT_BINARY_DIR}/generated/studio_page.cpp kStudioPage)
file(GLOB studio_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/scribble/studio/*.cpp)
add_library(scribble_studio STATIC ${studio_srcs} ${PROJECT_BINARY_DIR}/generated/studio_page.cpp)
target_include_directories(scribble_studio PUBLIC ${PROJECT_SOURCE_DIR}/apps/scribble/studio)
target_link_libraries(scribble_studio PUBLIC scribble_front
                      PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(scribble_studio PRIVATE SCRIBBLE_VERSION="${PROJECT_VERSION}")
scribble_set_flags(scribble_studio)

add_executable(scribble_cli ${PROJECT_SOURCE_DIR}/apps/scribble/main.cpp)
set_target_properties(scribble_cli PROPERTIES OUTPUT_NAME scribble)
target_compile_definitions(scribble_cli PRIVATE SCRIBBLE_VERSION="${PROJECT_VERSION}")
target_link_libraries(scribble_cli PRIVATE scribble_front scribble_studio)
target_include_directories(scribble_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
scribble_set_flags(scribble_cli)

if(SCRIBBLE_TESTS OR SCRIBBLE_FUZZ)
  # Tiny PNG/JPEG encoders for the tests and the fuzz seeds.
  add_library(scribble_test_encode STATIC ${PROJECT_SOURCE_DIR}/tests/support/encode.cpp)
  target_include_directories(scribble_test_encode PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(scribble_test_encode PUBLIC PNG::PNG JPEG::JPEG)
  scribble_set_flags(scribble_test_encode)
endif()
if(SCRIBBLE_FUZZ)
  add_subdirectory(fuzz)
endif()
if(SCRIBBLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SCRIBBLE_BENCH)
  add_subdirectory(bench)
endif()
if(SCRIBBLE_PYTHON_FOUND)
  add_subdirectory(python)
endif()
