# Google Benchmark programs: per-call cost of the core algorithms. Run them with
# `ctest -L benchmark` or directly; scripts/bench_opensim.py times OpenSim on the same inputs.
foreach(name bench_model bench_robot bench_motion bench_assess bench_phrip)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE msk::msk phri::phri benchmark::benchmark msk_warnings)
  target_compile_definitions(${name} PRIVATE MSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME "benchmark: ${name}" COMMAND ${name} --benchmark_min_time=0.2)
  set_tests_properties("benchmark: ${name}" PROPERTIES LABELS "benchmark" TIMEOUT 1800)
endforeach()
# msk-view's export (libview).
add_executable(bench_view bench_view.cpp)
target_link_libraries(bench_view PRIVATE view::view benchmark::benchmark msk_warnings)
target_compile_definitions(bench_view PRIVATE MSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME "benchmark: bench_view" COMMAND bench_view --benchmark_min_time=0.2)
set_tests_properties("benchmark: bench_view" PROPERTIES LABELS "benchmark" TIMEOUT 1800)
# The Python package's calling overhead against bench_motion and msk-ma (python/, issue 25).
if(TARGET _msk AND MSK_BUILD_APPS)
  add_test(NAME "benchmark: python calling overhead" COMMAND ${MSK_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.py --build ${PROJECT_BINARY_DIR})
  set_tests_properties("benchmark: python calling overhead" PROPERTIES LABELS "benchmark" TIMEOUT 1800 ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
