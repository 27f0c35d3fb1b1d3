#pragma once
/// @file
/// msk's names for the CSV tables of libbase (base/io/csv_file.hpp).

#include "base/io/csv_file.hpp"

namespace msk {

using base::CsvMissing;
using base::CsvTable;
using base::CsvTableFromRows;
using base::ParseCsv;
using base::ReadCsv;
using base::WriteCsv;

}  // namespace msk
