#include "base/io/table.hpp"

#include <algorithm>
#include <stdexcept>

#include "io/internal/column_lookup.hpp"

namespace base {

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

double Table::ValueAt(int column, double t) const {
  const Eigen::Index n = time.size();
  // The last frame at or before t (or the first), by bisection: time does not decrease.
  const double* first = time.data();
  Eigen::Index k = std::max<Eigen::Index>(0, std::upper_bound(first, first + n, t) - first - 1);
  if (k + 1 >= n || !(time[k + 1] > time[k])) return values(k, column);
  const double w = std::clamp((t - time[k]) / (time[k + 1] - time[k]), 0.0, 1.0);
  return values(k, column) + w * (values(k + 1, column) - values(k, column));
}

}  // namespace base
