// OpenSim setup files: ExternalLoads, IK, ID and AnalyzeTool/StaticOptimization setups. The
// first byte picks the reader, the rest is the document.
#include "fuzz_input.hpp"
#include "msk/core/error.hpp"
#include "msk/io/external_loads_file.hpp"
#include "msk/io/id_setup_file.hpp"
#include "msk/io/ik_setup_file.hpp"
#include "msk/io/so_setup_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string text = fuzz::Text(data + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0: (void)msk::ParseExternalLoads("fuzz.xml", text); break;
      case 1: (void)msk::ReadIkSetup(fuzz::File(data + 1, size - 1, ".xml")); break;
      case 2: (void)msk::ReadIdSetup(fuzz::File(data + 1, size - 1, ".xml")); break;
      default: (void)msk::ReadSoSetup(fuzz::File(data + 1, size - 1, ".xml")); break;
    }
  } catch (const msk::ParseError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
