#pragma once
/// @file
/// OpenSim Storage and Motion files (.sto, .mot): a header ending in `endheader`, a tab-
/// separated label row starting with `time`, then one row per frame. Reads the OpenSim 4
/// header (version=1, nRows=, nColumns=, inDegrees=) and the OpenSim 3 one (nRows=/
/// nColumns= or `datarows N` / `datacolumns N` / `range a b`).

#include <ostream>
#include <string>

#include "base/io/table.hpp"

namespace base {

/// Reads a .sto/.mot file. Throws ParseError naming the line (and column) for an empty or
/// binary file, a header without `endheader`, a missing or wrong label row, a row with the
/// wrong number of columns, a non-numeric cell, or row/column counts that disagree with
/// nRows/nColumns.
Table ReadStorage(const std::string& path);
/// Parses the text of a .sto/.mot file; `name` is used in error messages.
Table ParseStorage(const std::string& name, std::string content);

/// Writes an OpenSim 4 Storage file (atomically, see atomic_file.hpp). Values are printed
/// with `significant_digits` digits; the default 17 survives a read back exactly.
void WriteStorage(const std::string& path, const Table& table, int significant_digits = 17);
/// The same text to a stream (to stage several outputs that must appear together).
void WriteStorage(std::ostream& out, const Table& table, int significant_digits = 17);

}  // namespace base
