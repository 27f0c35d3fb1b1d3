#include "msk/io/table.hpp"

#include <stdexcept>

#include "io/internal/column_lookup.hpp"

namespace msk {

int Table::FindColumn(const std::string& label) const { return internal::FindLabel(labels, label); }

int Table::GetColumn(const std::string& label) const { return internal::GetLabel(labels, label); }

std::string Table::GetMetadata(const std::string& key, const std::string& fallback) const {
  for (const auto& [k, v] : metadata)
    if (k == key) return v;
  return fallback;
}

void Table::SetMetadata(const std::string& key, const std::string& value) {
  for (auto& [k, v] : metadata)
    if (k == key) {
      v = value;
      return;
    }
  metadata.emplace_back(key, value);
}

}  // namespace msk
