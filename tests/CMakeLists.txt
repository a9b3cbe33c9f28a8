# Tests: tests/<stage>/*.cpp build into one GoogleTest executable `<stage>_tests` linked with
# that stage only, so each stage's tests build and run without the others.
# tests/cli/*.cpp test the command-line tool and need the `scribble` binary.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(scribble_test_support STATIC ${PROJECT_SOURCE_DIR}/tests/support/synthetic.cpp)
target_include_directories(scribble_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests
                           ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(scribble_test_support PUBLIC scribble_core GTest::gtest)
target_compile_definitions(scribble_test_support PRIVATE
                           SCRIBBLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
scribble_set_flags(scribble_test_support)

file(GLOB stage_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${stage_dirs})
  get_filename_component(stage ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR stage STREQUAL "support" OR stage STREQUAL "data")
    continue()
  endif()
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  add_executable(${stage}_tests ${srcs})
  if(stage STREQUAL "cli")
    # The CLI's table of option flags is tested against the binary's help texts.
    target_sources(${stage}_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/scribble/option_flags.cpp)
    target_include_directories(${stage}_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/scribble)
    target_link_libraries(${stage}_tests PRIVATE scribble scribble_test_support GTest::gtest_main)
    target_compile_definitions(${stage}_tests PRIVATE
                               SCRIBBLE_BINARY="$<TARGET_FILE:scribble_cli>")
    add_dependencies(${stage}_tests scribble_cli)
  else()
    target_link_libraries(${stage}_tests PRIVATE scribble_${stage} scribble_test_support
                          GTest::gtest_main)
  endif()
  if(stage STREQUAL "stipple")  # the multigrid solver's tests build their own matrices
    target_link_libraries(${stage}_tests PRIVATE Eigen3::Eigen)
  endif()
  if(stage STREQUAL "studio")  # a cpp-httplib client against the studio's server
    target_link_libraries(${stage}_tests PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
    target_compile_definitions(${stage}_tests PRIVATE SCRIBBLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
  if(stage STREQUAL "core" OR stage STREQUAL "cli")  # encode their own PNG/JPEG test files
    target_link_libraries(${stage}_tests PRIVATE scribble_test_encode)
  endif()
  scribble_set_flags(${stage}_tests)
  gtest_discover_tests(${stage}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# tests/clients/*.test.js: real clients read scribble's files (hp2xx, the npm G-code interpreter
# pinned in tests/clients/package-lock.json, rsvg-convert). Each skips (exit 77) when its client
# is not installed; scripts/install-deps.sh --dev installs them all.
find_program(SCRIBBLE_NODE NAMES node nodejs)
foreach(client hp2xx gcode rsvg)
  if(SCRIBBLE_NODE)
    add_test(NAME clients.${client}
             COMMAND ${SCRIBBLE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/clients/${client}.test.js
                     $<TARGET_FILE:scribble_cli>)
  else()
    add_test(NAME clients.${client} COMMAND sh -c "echo 'SKIP: node is not installed'; exit 77")
  endif()
  set_tests_properties(clients.${client} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                       LABELS clients)
endforeach()

# tests/studio/browser.test.js: the studio end to end in Debian's chromium, driven by the
# playwright-core pinned in tests/studio/package-lock.json; screenshots in studio-artifacts/.
# Skips (exit 77) without node, chromium or playwright-core; scripts/install-deps.sh --dev
# installs them.
if(SCRIBBLE_NODE)
  add_test(NAME studio.browser
           COMMAND ${SCRIBBLE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/studio/browser.test.js
                   $<TARGET_FILE:scribble_cli> ${PROJECT_BINARY_DIR}/studio-artifacts)
else()
  add_test(NAME studio.browser COMMAND sh -c "echo 'SKIP: node is not installed'; exit 77")
endif()
set_tests_properties(studio.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS studio)
