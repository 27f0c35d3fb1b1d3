# The link-level layering check (cmake/CheckModuleSymbols.cmake) on two modules built here: module
# a calls a function of module b through a declaration of its own, which the configure-time
# include check cannot see. With a allowed only itself the check must stop the build and name the
# call; with a allowed b it must pass. One object is named as a unity batch, one as a lone file.
#
#   cmake -DCXX=<compiler> -DNM=<nm> -DWORK=<scratch folder> -DCHECK=<CheckModuleSymbols.cmake> -P layering_link_check_test.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/src ${WORK}/lib.dir/Unity ${WORK}/lib.dir/b/inner)
file(WRITE ${WORK}/src/a.cpp "namespace t { int Helper(int); int Caller() { return Helper(2); } }\n")
file(WRITE ${WORK}/src/b.cpp "namespace t { int Helper(int x) { return x + 1; } }\n")
set(a_obj ${WORK}/lib.dir/Unity/unity_a_0_cxx.cxx.o)
set(b_obj ${WORK}/lib.dir/b/inner/b.cpp.o)
foreach(pair "a.cpp|${a_obj}" "b.cpp|${b_obj}")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 src)
  list(GET pair 1 obj)
  execute_process(COMMAND ${CXX} -c ${WORK}/src/${src} -o ${obj} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "could not compile ${src}")
  endif()
endforeach()

function(run_check rules out_rc out_text)
  execute_process(COMMAND ${CMAKE_COMMAND} -DNM=${NM} -DLIBRARY=probe "-DRULES=${rules}" "-DOBJECTS=${a_obj}|${b_obj}" -P ${CHECK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${out_rc} ${rc} PARENT_SCOPE)
  set(${out_text} "${out}${err}" PARENT_SCOPE)
endfunction()

run_check("a=|b=" rc text)
if(rc EQUAL 0)
  message(FATAL_ERROR "the check passed a call from a into b, which a may not use:\n${text}")
endif()
if(NOT text MATCHES "a -> b: t::Helper\\(int\\)")
  message(FATAL_ERROR "the check failed without naming the call a -> b: t::Helper(int):\n${text}")
endif()
run_check("a=b|b=" rc text)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the check stopped an allowed call:\n${text}")
endif()
message(STATUS "layering link check: the forbidden call stopped and named, the allowed one passed")
