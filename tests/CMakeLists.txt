find_package(Catch2 2 CONFIG REQUIRED)
include(Catch)

# Simbody, as OpenSim uses it: the independent implementation libmsk's kinematics and inverse
# dynamics are checked against. Every translation unit that includes a Simbody header is
# compiled without NDEBUG: Debian's libSimTK was built without it and State's layout depends on
# it (docs/build_notes.md, pitfall 1).
find_package(Simbody 3.7 CONFIG REQUIRED)
add_library(msk_simbody_reference STATIC simbody_reference/simbody_system.cpp simbody_reference/simbody_inverse_dynamics.cpp)
target_include_directories(msk_simbody_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(msk_simbody_reference PUBLIC msk::msk SimTKsimbody SimTKmath SimTKcommon PRIVATE msk_warnings)
target_compile_options(msk_simbody_reference PUBLIC -UNDEBUG)

add_library(msk_test_main STATIC support/main.cpp support/paths.cpp support/run_tool.cpp support/model_comparison.cpp support/random_pose.cpp)
target_include_directories(msk_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# White-box tests of a library's internal pieces (libmsk/path/internal/...) include them from the source tree.
target_include_directories(msk_test_main PUBLIC ${PROJECT_SOURCE_DIR}/libmsk)
target_link_libraries(msk_test_main PUBLIC Catch2::Catch2 msk::msk phri::phri nlohmann_json::nlohmann_json)
target_compile_definitions(msk_test_main PUBLIC
  MSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MSK_BINARY_DIR="${PROJECT_BINARY_DIR}")
# Catch2's header and the common ones parsed once for every test file, reused by the test
# executables, which compile with the same flags (GCC only; see apps/CMakeLists.txt). Not where a
# test links the Simbody reference: those files compile without NDEBUG (above), and a header
# precompiled with it would carry it in.
set(MSK_TEST_PRECOMPILED OFF)
if(MSK_PRECOMPILED_HEADERS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(MSK_TEST_PRECOMPILED ON)
  add_executable(msk_test_precompiled support/precompiled_headers.cpp)  # the tests' flags (-fPIE), as apps/ does
  target_link_libraries(msk_test_precompiled PRIVATE msk_test_main msk_warnings)
  target_precompile_headers(msk_test_precompiled PRIVATE ${MSK_PRECOMPILED} <catch2/catch.hpp>)
endif()

# catch_discover_tests splits test names at ';' (CMake lists): such a test would be registered
# as two names that match nothing and "pass" without running. Refuse them.
file(GLOB_RECURSE all_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${all_test_sources})
  file(STRINGS ${src} bad REGEX "TEST_CASE\\(\"[^\"]*;")
  if(bad)
    message(FATAL_ERROR "${src}: a TEST_CASE name contains ';', which CTest would split: ${bad}")
  endif()
endforeach()

# Every test has a timeout: 300 s, four times that under the sanitizers (ASan + UBSan at -O1 run
# the path sweeps 5-10x slower than Release).
set(MSK_TEST_TIMEOUT 300)
if(MSK_SANITIZE)
  set(MSK_TEST_TIMEOUT 1200)
endif()

# One test executable per library module folder: tests/<lib>/<module>/*_test.cpp (lib: base, msk, phri, trial, view).
file(GLOB MSK_TEST_MODULES LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/base/* ${CMAKE_CURRENT_SOURCE_DIR}/msk/* ${CMAKE_CURRENT_SOURCE_DIR}/phri/*
  ${CMAKE_CURRENT_SOURCE_DIR}/trial/* ${CMAKE_CURRENT_SOURCE_DIR}/view/*)
foreach(dir ${MSK_TEST_MODULES})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(NOT sources)
    continue()
  endif()
  get_filename_component(module ${dir} NAME)
  if(MSK_SANITIZE AND module STREQUAL "realtime")
    # These tests interpose malloc to count allocations, which AddressSanitizer owns.
    message(STATUS "MSK_SANITIZE: ${dir} (allocation counting) is not built")
    continue()
  endif()
  get_filename_component(libdir ${dir} DIRECTORY)
  get_filename_component(lib ${libdir} NAME)
  set(target test_${lib}_${module})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE msk_test_main msk_warnings)
  if(lib STREQUAL "msk" AND (module STREQUAL "model" OR module STREQUAL "id"))
    target_link_libraries(${target} PRIVATE msk_simbody_reference)  # kinematics and ID against Simbody
  elseif(MSK_TEST_PRECOMPILED)
    target_precompile_headers(${target} REUSE_FROM msk_test_precompiled)
  endif()
  if(lib STREQUAL "trial")
    target_link_libraries(${target} PRIVATE trial::trial)  # libtrial: the simulated sessions and trials
  endif()
  if(lib STREQUAL "view")
    target_link_libraries(${target} PRIVATE view::view trial::trial assimp::assimp)  # the .glb read back with assimp's importer
  endif()
  if(module STREQUAL "realtime")
    target_sources(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/heap_allocations.cpp)
  endif()
  catch_discover_tests(${target} TEST_PREFIX "${lib}/${module}: " PROPERTIES LABELS "${lib}" TIMEOUT ${MSK_TEST_TIMEOUT})
endforeach()

if(MSK_BUILD_APPS)
  file(GLOB app_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*_test.cpp)
  add_executable(test_apps ${app_tests})
  target_link_libraries(test_apps PRIVATE msk_test_main msk_warnings assimp::assimp)  # msk-view's .glb read back
  if(MSK_TEST_PRECOMPILED)
    target_precompile_headers(test_apps REUSE_FROM msk_test_precompiled)
  endif()
  get_property(tools GLOBAL PROPERTY MSK_TOOLS)
  add_dependencies(test_apps ${tools})
  catch_discover_tests(test_apps TEST_PREFIX "apps: " PROPERTIES LABELS "apps" TIMEOUT ${MSK_TEST_TIMEOUT})
endif()

# Installs the libraries into a scratch prefix and builds a small consumer project against
# them with find_package(msk) / find_package(phri). Not under MSK_SANITIZE: the installed
# libraries then need the sanitizer runtime loaded first, which a plain consumer does not do.
if(MSK_SANITIZE)
  message(STATUS "MSK_SANITIZE: the install/consumer test is not registered")
else()
add_test(NAME "install: consumer project builds against the installed packages"
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties("install: consumer project builds against the installed packages" PROPERTIES LABELS "install" TIMEOUT 600)
# The libraries build with precompiled headers, which would hide an installed header that does not
# include what it uses; a consumer would meet it. Each header alone, as a consumer includes it.
add_test(NAME "install: every installed header compiles on its own" COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_headers.sh ${CMAKE_CXX_COMPILER})
set_tests_properties("install: every installed header compiles on its own" PROPERTIES LABELS "install" TIMEOUT 900)
endif()

# The link-level layering check that runs after each library links (cmake/ModuleLayering.cmake):
# shown to stop a call into a module that may not be used, and to pass an allowed one.
add_test(NAME "build: the layering link check stops a call into a module it may not use"
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DNM=${CMAKE_NM} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layering_link_check
                 -DCHECK=${PROJECT_SOURCE_DIR}/cmake/CheckModuleSymbols.cmake -P ${CMAKE_CURRENT_SOURCE_DIR}/build/layering_link_check_test.cmake)
set_tests_properties("build: the layering link check stops a call into a module it may not use" PROPERTIES LABELS "build" TIMEOUT 120)

# The study workflow (workflow/Snakefile through scripts/study.sh) on a generated two-participant
# study: Snakemake from .venv-workflow (scripts/setup.sh), the Release tools of this build. Not
# under the sanitizers (the workflow runs the tools, not their instrumented copies' checks).
if(MSK_BUILD_APPS AND NOT MSK_SANITIZE)
  add_test(NAME "workflow: a generated study, interrupted and resumed, with a corrupt trial isolated"
    COMMAND ${PROJECT_SOURCE_DIR}/.venv-workflow/bin/python -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_study_workflow.py)
  set_tests_properties("workflow: a generated study, interrupted and resumed, with a corrupt trial isolated" PROPERTIES
    LABELS "workflow" TIMEOUT 900 ENVIRONMENT "MSK_BUILD_DIR=${PROJECT_BINARY_DIR}")
  # The study benchmark: a 10-participant study's workflow time (not a timed test; label benchmark).
  add_test(NAME "benchmark: study workflow, 10 participants on 2 cores" COMMAND ${PROJECT_SOURCE_DIR}/scripts/study_benchmark.sh 2)
  set_tests_properties("benchmark: study workflow, 10 participants on 2 cores" PROPERTIES LABELS "benchmark" TIMEOUT 3600
    ENVIRONMENT "MSK_BIN=${PROJECT_BINARY_DIR}/apps")
  # On a SLURM that scripts/slurm_local.sh started (scripts/test.sh does when it can, and leaves
  # the label out, saying why, when it cannot).
  add_test(NAME "workflow: the same study through SLURM (sbatch, sacct) gives the local run's cohort tables"
    COMMAND ${PROJECT_SOURCE_DIR}/.venv-workflow/bin/python -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_slurm_workflow.py)
  set_tests_properties("workflow: the same study through SLURM (sbatch, sacct) gives the local run's cohort tables" PROPERTIES
    LABELS "slurm" TIMEOUT 1200 ENVIRONMENT "MSK_BUILD_DIR=${PROJECT_BINARY_DIR}")
endif()
