// The JSON files: handle descriptions, pHRIP models, grip models and trial manifests. The first
// byte picks the reader.
#include "trial/manifest.hpp"
#include "fuzz_input.hpp"
#include "msk/io/grip_model_file.hpp"
#include "phri/core/error.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/phrip_model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string path = fuzz::File(data + 1, size - 1, ".json");
  try {
    switch (data[0] % 4) {
      case 0: (void)phri::ReadHandle(path); break;
      case 1: (void)phri::ReadPhripModel(path); break;
      case 2: (void)msk::ReadGripModel(path); break;
      default: (void)trial::ReadTrialManifest(path); break;
    }
  } catch (const phri::ParseError&) {  // msk::ParseError too: one type (base/core/error.hpp)
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
