// Numeric CSV tables: libmsk's reader and libphri's matrix reader.
#include "fuzz_input.hpp"
#include "msk/core/error.hpp"
#include "msk/io/csv_file.hpp"
#include "phri/core/error.hpp"
#include "phri/io/matrix_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)msk::ParseCsv("fuzz.csv", fuzz::Text(data, size), size % 2 ? msk::CsvMissing::kAllowed : msk::CsvMissing::kRefused);
  } catch (const msk::ParseError&) {
  }
  try {
    (void)phri::ReadMatrixCsv(fuzz::File(data, size, ".csv"));
  } catch (const phri::ParseError&) {
  }
  return 0;
}
