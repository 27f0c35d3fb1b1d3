// The JSON files: handle descriptions and pHRIP models. The first byte picks the reader.
#include "fuzz_input.hpp"
#include "phri/core/error.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/phrip_model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string path = fuzz::File(data + 1, size - 1, ".json");
  try {
    if (data[0] % 2 == 0) (void)phri::ReadHandle(path);
    else (void)phri::ReadPhripModel(path);
  } catch (const phri::ParseError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
