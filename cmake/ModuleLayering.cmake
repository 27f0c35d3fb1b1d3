# The module graph of a library, declared once and checked at every configure: each module
# (a folder of sources, its public headers under include/<ns>/<module>/ and private ones under
# <module>/internal/) may include only itself and the modules it depends on, directly or
# through them. A violating #include stops the configure with the file, the line and the rule,
# so the one-way graph of docs/architecture.md cannot erode unnoticed.
#
#   layering_module(<ns> <module> [DEPENDS <module>...])   # in dependency order
#   layering_check(<ns> <library source dir> [FORBID <other ns>...])  # libraries it must not include

function(layering_module ns module)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  set(closure ${ARG_DEPENDS})
  foreach(dep ${ARG_DEPENDS})
    get_property(known GLOBAL PROPERTY LAYERING_${ns}_${dep}_DEFINED)
    if(NOT known)
      message(FATAL_ERROR "layering: ${ns}/${module} depends on ${ns}/${dep}, which is not declared before it")
    endif()
    get_property(sub GLOBAL PROPERTY LAYERING_${ns}_${dep})
    list(APPEND closure ${sub})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set_property(GLOBAL PROPERTY LAYERING_${ns}_${module} ${closure})
  set_property(GLOBAL PROPERTY LAYERING_${ns}_${module}_DEFINED TRUE)
  set_property(GLOBAL APPEND PROPERTY LAYERING_${ns}_MODULES ${module})
endfunction()

function(layering_check ns dir)
  cmake_parse_arguments(ARG "" "" "FORBID" ${ARGN})
  get_property(modules GLOBAL PROPERTY LAYERING_${ns}_MODULES)
  # Every folder with sources must be a declared module (a new folder gets a place in the graph).
  file(GLOB entries LIST_DIRECTORIES true RELATIVE ${dir} ${dir}/*)
  foreach(e ${entries})
    if(IS_DIRECTORY ${dir}/${e} AND NOT e STREQUAL "include" AND NOT e IN_LIST modules)
      message(FATAL_ERROR "layering: ${dir}/${e} is not a declared module of ${ns} (add layering_module(${ns} ${e} DEPENDS ...))")
    endif()
  endforeach()
  foreach(module ${modules})
    get_property(allowed GLOBAL PROPERTY LAYERING_${ns}_${module})
    list(APPEND allowed ${module})
    file(GLOB_RECURSE files ${dir}/${module}/*.cpp ${dir}/${module}/*.hpp ${dir}/include/${ns}/${module}/*.hpp)
    foreach(f ${files})
      file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
      foreach(line ${lines})
        string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*" "\\1" inc "${line}")
        string(REPLACE "/" ";" parts "${inc}")
        list(LENGTH parts n)
        list(GET parts 0 first)
        set(target "")
        if(first STREQUAL ns AND n GREATER 2)
          list(GET parts 1 target)          # <ns>/<module>/header.hpp
        elseif(first IN_LIST modules AND n GREATER 2)
          list(GET parts 1 second)
          if(second STREQUAL "internal")
            set(target ${first})             # <module>/internal/header.hpp
          endif()
        endif()
        if(first IN_LIST ARG_FORBID AND n GREATER 1)
          file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
          message(FATAL_ERROR "layering: ${rel}: #include \"${inc}\": ${ns} must not include ${first}")
        endif()
        if(target AND NOT target IN_LIST allowed)
          file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
          message(FATAL_ERROR "layering: ${rel}: #include \"${inc}\": ${ns}/${module} may include only ${allowed}")
        endif()
      endforeach()
    endforeach()
  endforeach()
endfunction()

# layering_link_check(<ns> <target>): the same graph checked on the linker's symbols, after every
# link of the library (cmake/CheckModuleSymbols.cmake): a module that calls into one it may not
# depend on stops the build, even through a declaration it wrote itself. Unity batches are
# grouped by module (at most the target's UNITY_BUILD_BATCH_SIZE files each), so that each object
# file belongs to one module. Call it after marking files SKIP_UNITY_BUILD_INCLUSION.
function(layering_link_check ns target)
  get_property(modules GLOBAL PROPERTY LAYERING_${ns}_MODULES)
  get_target_property(sources ${target} SOURCES)
  get_target_property(dir ${target} SOURCE_DIR)
  get_target_property(batch_size ${target} UNITY_BUILD_BATCH_SIZE)
  if(NOT batch_size)
    set(batch_size 8)  # CMake's own default
  endif()
  set(rules "")
  foreach(module ${modules})
    get_property(allowed GLOBAL PROPERTY LAYERING_${ns}_${module})
    string(REPLACE ";" "," allowed "${allowed}")
    list(APPEND rules "${module}=${allowed}")
    set(k 0)
    foreach(src ${sources})
      get_source_file_property(alone ${src} SKIP_UNITY_BUILD_INCLUSION)
      if(src MATCHES "^${dir}/${module}/.+\\.cpp$" AND NOT alone)
        math(EXPR batch "${k} / ${batch_size}")
        set_source_files_properties(${src} PROPERTIES UNITY_GROUP ${module}_${batch})
        math(EXPR k "${k} + 1")
      endif()
    endforeach()
  endforeach()
  set_target_properties(${target} PROPERTIES UNITY_BUILD_MODE GROUP)
  if(NOT CMAKE_NM)
    message(WARNING "layering: no nm found; ${target}'s module graph is checked on includes only")
    return()
  endif()
  string(REPLACE ";" "|" rules "${rules}")
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBRARY=${target} "-DRULES=${rules}"
            "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:${target}>,|>" -P ${PROJECT_SOURCE_DIR}/cmake/CheckModuleSymbols.cmake
    COMMENT "layering: ${target}'s modules call only the modules they may depend on"
    VERBATIM)
endfunction()
