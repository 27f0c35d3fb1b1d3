#include "msk/id/external_load_spec.hpp"

#include "msk/core/error.hpp"

namespace msk {

std::vector<int> ExternalLoadColumns(const Table& data, const std::string& identifier, const std::string& file) {
  std::vector<int> cols;
  for (const char* axis : {"x", "y", "z"}) {
    const int c = data.FindColumn(identifier + axis);
    if (c < 0) throw ParseError(file, 0, 0, "no column '" + identifier + axis + "' for the external load identifier '" + identifier + "'");
    cols.push_back(c);
  }
  return cols;
}

}  // namespace msk
