# The Python package `scribble`: python/scribble/ (the pure-Python part, the type stub) and the
# pybind11 module _scribble (python/src/), assembled in <build>/python/scribble/ so that
# PYTHONPATH=<build>/python imports it; `cmake --install` copies that folder.
set(package_dir ${PROJECT_BINARY_DIR}/python/scribble)
file(GLOB binding_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_scribble MODULE NO_EXTRAS ${binding_srcs})
target_link_libraries(_scribble PRIVATE scribble)
target_compile_definitions(_scribble PRIVATE SCRIBBLE_VERSION="${PROJECT_VERSION}")
set_target_properties(_scribble PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
scribble_set_flags(_scribble)
foreach(file __init__.py __init__.pyi py.typed)
  configure_file(scribble/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# Debian's interpreter reads /usr/local/lib/python3.X/dist-packages; others site-packages.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                        "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
get_filename_component(packages_name "${platlib}" NAME)
if(NOT packages_name STREQUAL "dist-packages")
  set(packages_name site-packages)
endif()
set(SCRIBBLE_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${packages_name}"
    CACHE STRING "Where `cmake --install` puts the Python package (under the prefix)")
install(DIRECTORY ${package_dir} DESTINATION ${SCRIBBLE_PYTHON_INSTALL_DIR}
        PATTERN __pycache__ EXCLUDE)

# python/tests/test_*.py, one CTest test per file, run by the interpreter the module is for.
if(SCRIBBLE_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE pytest_missing
                  OUTPUT_QUIET ERROR_QUIET)
  set(test_env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
      SCRIBBLE_CLI=$<TARGET_FILE:scribble_cli> SCRIBBLE_BUILD_DIR=${PROJECT_BINARY_DIR}
      SCRIBBLE_PYTHON_INSTALL_DIR=${SCRIBBLE_PYTHON_INSTALL_DIR})
  file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(file ${test_files})
    get_filename_component(name ${file} NAME_WE)
    string(REGEX REPLACE "^test_" "python." name ${name})
    if(pytest_missing)
      add_test(NAME ${name}
               COMMAND sh -c "echo 'SKIP: no pytest (Debian: python3-pytest)'; exit 77")
    else()
      add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    endif()
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS python
                         ENVIRONMENT "${test_env}")
  endforeach()
endif()
