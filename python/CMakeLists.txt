# The Python package: two extension modules (msk._msk over libmsk, phri._phri over libphri) and the
# pure-Python layer beside them (python/msk, python/phri). In the CMake tree they are assembled in
# <build>/python, importable with PYTHONPATH=<build>/python; `pip install .` (pyproject.toml,
# scikit-build-core) builds only this folder's targets and installs them as the wheel.
#
# pybind11, not nanobind: Debian ships it (pybind11-dev), so the CMake tree builds the bindings
# from Debian packages alone as every other part does, and its Eigen type casters turn the
# libraries' Eigen matrices into NumPy arrays without code of ours.
if(NOT SKBUILD AND NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter: the one Debian's NumPy and pytest (the in-tree tests) are installed for.
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python_FOUND)
  message(STATUS "Python bindings: pybind11 or Python's headers not found (Debian: pybind11-dev python3-dev); not built")
  return()
endif()

# NO_EXTRAS: no link-time optimisation (its serial link doubled the build of the two modules).
set(MSK_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(MSK_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter the modules were built for (benchmarks/)")

pybind11_add_module(_msk NO_EXTRAS src/msk_module.cpp src/msk_tables.cpp src/msk_model.cpp src/msk_tools.cpp src/msk_emg.cpp src/msk_motion.cpp src/msk_edits.cpp src/msk_trial.cpp)
# trial::trial for run_trial (msk-trial); it brings libphri along.
target_link_libraries(_msk PRIVATE msk::msk trial::trial msk_warnings)
pybind11_add_module(_phri NO_EXTRAS src/phri_module.cpp src/phri_robot.cpp src/phri_mp.cpp src/phri_assess.cpp)
target_link_libraries(_phri PRIVATE phri::phri msk_warnings)
target_include_directories(_msk PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(_phri PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(_msk PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MSK_PYTHON_DIR}/msk)
set_target_properties(_phri PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MSK_PYTHON_DIR}/phri)

# The pure-Python files, copied next to the modules at build time.
foreach(package msk phri)
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${package}/*)
  set(copied)
  foreach(f ${files})
    get_filename_component(n ${f} NAME)
    add_custom_command(OUTPUT ${MSK_PYTHON_DIR}/${package}/${n} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${MSK_PYTHON_DIR}/${package}/${n} DEPENDS ${f})
    list(APPEND copied ${MSK_PYTHON_DIR}/${package}/${n})
  endforeach()
  add_custom_target(python_${package}_files ALL DEPENDS ${copied})
  add_dependencies(_${package} python_${package}_files)
endforeach()

if(SKBUILD)
  # The wheel: the modules and the Python files, in their packages; the libraries are linked in
  # statically (pyproject.toml builds them with BUILD_SHARED_LIBS=OFF).
  install(TARGETS _msk LIBRARY DESTINATION msk COMPONENT python)
  install(TARGETS _phri LIBRARY DESTINATION phri COMPONENT python)
  install(DIRECTORY msk/ DESTINATION msk COMPONENT python)
  install(DIRECTORY phri/ DESTINATION phri COMPONENT python)
endif()

if(MSK_BUILD_TESTS)
  # The pytest suite (python/tests) against the modules of this tree.
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(STATUS "Python bindings: ${Python_EXECUTABLE} has no pytest or NumPy (Debian: python3-pytest python3-numpy); their tests are not registered")
  else()
    add_test(NAME python:pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python:pytest PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${MSK_PYTHON_DIR};MSK_SOURCE_DIR=${PROJECT_SOURCE_DIR};MSK_BINARY_DIR=${PROJECT_BINARY_DIR}")
    # The notebook-style example of docs/python.md runs as written.
    add_test(NAME python:example COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/examples/mobl_ik_id_so.py ${PROJECT_BINARY_DIR}/python_example)
    set_tests_properties(python:example PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT "PYTHONPATH=${MSK_PYTHON_DIR}")
  endif()
endif()
