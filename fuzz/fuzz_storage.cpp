// OpenSim Storage/Motion files (.sto/.mot).
#include "fuzz_input.hpp"
#include "msk/core/error.hpp"
#include "msk/io/storage_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const msk::Table t = msk::ParseStorage("fuzz.sto", fuzz::Text(data, size));
    for (int c = 0; c < t.num_columns(); ++c)
      if (t.num_frames() > 0) (void)t.ValueAt(c, t.time[0]);
  } catch (const msk::ParseError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
