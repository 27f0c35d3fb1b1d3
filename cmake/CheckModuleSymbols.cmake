# Run after a library links (cmake/ModuleLayering.cmake, layering_link_check): every symbol a
# module's object files leave undefined and another module of the library defines must be
# defined by a module it may depend on. The include check at configure time cannot see a call
# made through a declaration written by hand; this sees every call the linker resolves.
#
#   cmake -DNM=<nm> -DLIBRARY=<name> -DRULES=<module>=<allowed>,...|... -DOBJECTS=<o>|... -P CheckModuleSymbols.cmake
#
# An object's module is its unity group (unity_<module>_<k>_cxx.cxx.o) or the folder of its source
# (<target>.dir/<module>/.../<file>.cpp.o). Only strong definitions count (T, D, B, R): an inline
# function or template instance is weak and defined again in each file that uses it.
cmake_minimum_required(VERSION 3.25)

string(REPLACE "|" ";" RULES "${RULES}")
string(REPLACE "|" ";" OBJECTS "${OBJECTS}")
list(FILTER OBJECTS EXCLUDE REGEX "cmake_pch")  # a precompiled header's object, where the compiler makes one
foreach(rule ${RULES})
  string(REPLACE "=" ";" parts "${rule}")
  list(GET parts 0 module)
  list(LENGTH parts n)
  set(allowed_${module} "")
  if(n GREATER 1)
    list(GET parts 1 deps)
    string(REPLACE "," ";" allowed_${module} "${deps}")
  endif()
  list(APPEND modules ${module})
endforeach()

function(module_of object out)
  get_filename_component(name ${object} NAME)
  if(name MATCHES "^unity_(.+)_[0-9]+_cxx\\.cxx\\.o(bj)?$")
    set(${out} ${CMAKE_MATCH_1} PARENT_SCOPE)
    return()
  endif()
  if(object MATCHES "\\.dir/(\\./)?([^/]+)/.+$")
    set(${out} ${CMAKE_MATCH_2} PARENT_SCOPE)
    return()
  endif()
  set(${out} "" PARENT_SCOPE)
endfunction()

# Pass 1: who defines what (one variable per symbol: a hash lookup, not a list search).
foreach(object ${OBJECTS})
  module_of(${object} module)
  if(NOT module IN_LIST modules)
    message(FATAL_ERROR "layering (${LIBRARY}): ${object} belongs to no declared module")
  endif()
  execute_process(COMMAND ${NM} -P --defined-only ${object} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "layering (${LIBRARY}): ${NM} failed on ${object}")
  endif()
  string(REGEX MATCHALL "[^\n ]+ [TDBR] " defined "${out}")
  foreach(entry ${defined})
    string(REGEX REPLACE " [TDBR] $" "" symbol "${entry}")
    set("def_${symbol}" ${module})
  endforeach()
endforeach()

# Pass 2: each module's undefined symbols that another module defines.
set(violations "")
foreach(object ${OBJECTS})
  module_of(${object} module)
  execute_process(COMMAND ${NM} -P --undefined-only ${object} OUTPUT_VARIABLE out)
  string(REGEX MATCHALL "[^\n ]+ U" used "${out}")
  foreach(entry ${used})
    string(REGEX REPLACE " U$" "" symbol "${entry}")
    if(NOT DEFINED "def_${symbol}")
      continue()  # outside the library: the standard library, Eigen's, Ipopt, another library
    endif()
    set(owner ${def_${symbol}})
    if(owner STREQUAL module OR owner IN_LIST allowed_${module})
      continue()
    endif()
    list(APPEND violations "${module} -> ${owner}: ${symbol}")
  endforeach()
endforeach()

if(violations)
  list(REMOVE_DUPLICATES violations)
  list(LENGTH violations count)
  # Named as in the source where binutils' demangler sits beside nm.
  get_filename_component(bin ${NM} DIRECTORY)
  find_program(CXXFILT NAMES c++filt HINTS ${bin})
  set(text "")
  foreach(v ${violations})
    if(CXXFILT AND v MATCHES "^(.*: )(.*)$")
      execute_process(COMMAND ${CXXFILT} ${CMAKE_MATCH_2} OUTPUT_VARIABLE readable OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(v "${CMAKE_MATCH_1}${readable}")
    endif()
    string(APPEND text "\n  ${v}")
  endforeach()
  message(FATAL_ERROR "layering (${LIBRARY}): ${count} call(s) from a module into one it may not depend on "
                      "(the graph in its CMakeLists.txt, cmake/ModuleLayering.cmake):${text}")
endif()
