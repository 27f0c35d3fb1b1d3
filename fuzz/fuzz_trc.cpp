// TRC marker files: parse, then use what was read as IK would (unit conversion, positions).
#include "fuzz_input.hpp"
#include "msk/core/error.hpp"
#include "msk/io/trc_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    msk::MarkerTable m = msk::ParseTrc("fuzz.trc", fuzz::Text(data, size));
    m.ConvertUnits(msk::LengthUnit::kMetre);
    for (int f = 0; f < m.num_frames(); ++f)
      for (int k = 0; k < m.num_markers(); ++k) (void)m.position(f, k);
  } catch (const msk::ParseError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
