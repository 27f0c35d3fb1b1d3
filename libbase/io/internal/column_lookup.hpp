#pragma once
// Column lookup by label shared by the table types of io/ (Table, CsvTable).

#include <stdexcept>
#include <string>
#include <vector>

namespace base::internal {

inline int FindLabel(const std::vector<std::string>& labels, const std::string& label) {
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == label) return static_cast<int>(i);
  return -1;
}

/// Index of `label`; throws std::invalid_argument listing the labels when absent.
inline int GetLabel(const std::vector<std::string>& labels, const std::string& label) {
  const int i = FindLabel(labels, label);
  if (i >= 0) return i;
  std::string all;
  for (const auto& l : labels) all += (all.empty() ? "" : ", ") + l;
  throw std::invalid_argument("no column '" + label + "'; columns are: " + all);
}

}  // namespace base::internal
