# What the Python module (python/) needs, from Debian 12 packages: python3-dev, python3-numpy,
# pybind11-dev (python3-pytest for its tests). Sets SCRIBBLE_PYTHON_FOUND, or says in a status
# line what is missing and leaves the module out. The interpreter is Debian's /usr/bin/python3
# when it exists: a python3 earlier on PATH (pyenv's, a virtualenv's) may lack NumPy, and the
# module only loads into the interpreter it was built for. -DPython3_EXECUTABLE=... picks
# another.
set(SCRIBBLE_PYTHON_FOUND OFF)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
      "Python interpreter the module is built for and tested with")
endif()
find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "Python module: skipped (no Python 3 with its headers; Debian: python3-dev)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing
                OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(STATUS "Python module: skipped (${Python3_EXECUTABLE} has no NumPy; Debian: "
                 "python3-numpy)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python module: skipped (no pybind11; Debian: pybind11-dev)")
  return()
endif()
set(SCRIBBLE_PYTHON_FOUND ON)
message(STATUS "Python module: for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
               "pybind11 ${pybind11_VERSION}")
# The module links the stage libraries into a shared object: position-independent code, with
# calls inside the library bound at link time as in an executable (no interposition).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
