# toolkit_library(<name> SOURCES <pattern>... [OUTPUT_NAME <file name>]): one of the toolkit's
# installable libraries — the target <name> and its alias <name>::<name> from the sources the
# patterns match below the calling folder (include/ left out), its public headers in
# include/<name>/ and private ones beside its sources, the project's version and SO version,
# the warnings for our own code, and its CMake package (cmake/InstallPackage.cmake).
# Dependencies are the caller's: target_link_libraries after this call.
include(InstallPackage)
function(toolkit_library name)
  cmake_parse_arguments(ARG "" "OUTPUT_NAME" "SOURCES" ${ARGN})
  set(sources)
  foreach(pattern ${ARG_SOURCES})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${pattern})
    list(APPEND sources ${found})
  endforeach()
  list(FILTER sources EXCLUDE REGEX "/include/")
  add_library(${name} ${sources})
  add_library(${name}::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:msk_warnings>)
  set_target_properties(${name} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  if(MSK_UNITY_BUILD)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
  if(MSK_PRECOMPILED_HEADERS)
    # Private: the installed headers still include what they use (scripts/check_headers.sh).
    target_precompile_headers(${name} PRIVATE ${MSK_PRECOMPILED})
  endif()
  if(ARG_OUTPUT_NAME)
    set_target_properties(${name} PROPERTIES OUTPUT_NAME ${ARG_OUTPUT_NAME})
  endif()
  install_package(${name} TARGETS ${name})
endfunction()
