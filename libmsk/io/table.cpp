#include "msk/io/table.hpp"

#include <stdexcept>

namespace msk {

int Table::FindColumn(const std::string& label) const {
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == label) return static_cast<int>(i);
  return -1;
}

int Table::GetColumn(const std::string& label) const {
  const int i = FindColumn(label);
  if (i >= 0) return i;
  std::string all;
  for (const auto& l : labels) all += (all.empty() ? "" : ", ") + l;
  throw std::invalid_argument("no column '" + label + "'; columns are: " + all);
}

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
