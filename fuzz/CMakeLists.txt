# libFuzzer harnesses for every reader (MSK_FUZZ=ON with clang; scripts/fuzz.sh builds and runs
# them). The libraries are built with coverage, ASan and UBSan instrumentation by the top-level
# options; each harness links the fuzzer's main.
set(MSK_FUZZ_TARGETS fuzz_trc fuzz_storage fuzz_csv fuzz_osim fuzz_setup fuzz_urdf fuzz_json fuzz_vtp)
foreach(name ${MSK_FUZZ_TARGETS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE msk::msk phri::phri)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_json PRIVATE trial::trial)  # the trial manifest's reader
add_custom_target(msk_fuzzers DEPENDS ${MSK_FUZZ_TARGETS})
