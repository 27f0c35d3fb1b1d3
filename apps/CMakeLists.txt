find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)  # phri-mp evaluate runs its evaluations on all cores

# The shared CLI layer: common flags, --version, error reporting and exit codes, progress, and
# writing a library tool's outputs. The tools themselves are libmsk's tool/ and libtrial.
add_library(msk_cli STATIC cli/tool.cpp cli/progress.cpp)
target_include_directories(msk_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(msk_cli PUBLIC CLI11::CLI11 msk::msk PRIVATE msk_warnings)
# A tool's own code is flags, one library call and writing: no time goes there, while every
# translation unit that includes CLI11 compiles its header-defined validators again (4.8 s at
# -O3 for the header alone). So the CLI layer and the tools build at -O1 where the build type
# optimises — a tool's main 8.1 → 5.8 s, phri-mp's evaluate command 12.1 → 6.7 s — and the
# libraries, where the work is, keep the build type's level. IEEE results do not depend on it.
set(MSK_TOOL_OPTIMISATION $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
target_compile_options(msk_cli PRIVATE ${MSK_TOOL_OPTIMISATION})
# CLI11 and the common headers, parsed once for every tool (about 3 s of each tool file's 8-10 s).
# The header is precompiled in an executable of the tools' own flags (a static library's -fPIC
# would not match their -fPIE) and the tools reuse it. With GCC a file whose flags still differ
# falls back to the plain headers; Clang would refuse it instead, so there each tool compiles
# without one.
set(MSK_TOOL_PRECOMPILED OFF)
if(MSK_PRECOMPILED_HEADERS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(MSK_TOOL_PRECOMPILED ON)
  add_executable(msk_tool_precompiled cli/precompiled_headers.cpp)
  target_link_libraries(msk_tool_precompiled PRIVATE msk_cli msk_warnings)
  target_compile_options(msk_tool_precompiled PRIVATE ${MSK_TOOL_OPTIMISATION})
  target_precompile_headers(msk_tool_precompiled PRIVATE ${MSK_PRECOMPILED} <CLI/CLI.hpp>)
endif()

# One folder per tool, each with main.cpp (and flags in their own file where they grow).
function(msk_add_tool name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE msk_cli msk_warnings)
  target_compile_options(${name} PRIVATE ${MSK_TOOL_OPTIMISATION})
  if(MSK_TOOL_PRECOMPILED)
    target_precompile_headers(${name} REUSE_FROM msk_tool_precompiled)
  endif()
  if(MSK_UNITY_BUILD)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_property(GLOBAL APPEND PROPERTY MSK_TOOLS ${name})
endfunction()

file(GLOB MSK_TOOL_DIRS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*-*)
foreach(tool ${MSK_TOOL_DIRS})
  file(GLOB tool_sources ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/*.cpp)
  msk_add_tool(${tool} ${tool_sources})
endforeach()

# What each tool uses beyond libmsk and the CLI layer.
target_link_libraries(msk-emg PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(msk-trial PRIVATE trial::trial phri::phri)
target_link_libraries(phri-assess PRIVATE phri::phri trial::trial)
target_link_libraries(phri-mp PRIVATE phri::phri trial::trial Threads::Threads)
target_link_libraries(phri-robot PRIVATE phri::phri trial::trial)
target_link_libraries(phri-sim PRIVATE phri::phri trial::trial)
target_link_libraries(msk-view PRIVATE view::view phri::phri)

# `cmake --build build --target msk_tools`: the command-line tools alone (scripts/demo.sh), not
# the tests and benchmarks.
get_property(msk_all_tools GLOBAL PROPERTY MSK_TOOLS)
add_custom_target(msk_tools DEPENDS ${msk_all_tools})
