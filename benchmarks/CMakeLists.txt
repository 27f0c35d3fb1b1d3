# Google Benchmark programs: per-call cost of the core algorithms. Run them with
# `ctest -L benchmark` or directly; scripts/bench_opensim.py times OpenSim on the same inputs.
foreach(name bench_model bench_robot bench_motion bench_assess bench_phrip)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE msk::msk phri::phri benchmark::benchmark msk_warnings)
  target_compile_definitions(${name} PRIVATE MSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME "benchmark: ${name}" COMMAND ${name} --benchmark_min_time=0.2)
  set_tests_properties("benchmark: ${name}" PROPERTIES LABELS "benchmark" TIMEOUT 1800)
endforeach()
