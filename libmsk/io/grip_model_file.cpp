#include "msk/io/grip_model_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "msk/core/error.hpp"

namespace msk {

void CheckGripModel(const GripModel& m, const std::string& file, const std::string& where) {
  auto check = [&](double v, const char* key, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      throw ParseError(file, "\"" + where + key + "\" is " + std::to_string(v) + "; expected a value in [" + std::to_string(lo) + ", " +
                                 std::to_string(hi) + "]");
  };
  check(m.knee_force, "knee_force", -10, 10);
  check(m.knee_activation, "knee_activation", -10, 10);
  // A zero slope makes the inverse (activation from force) divide by zero.
  check(m.slope_low, "slope_low", 1e-9, 1e6);
  check(m.slope_high, "slope_high", 1e-9, 1e6);
}

GripModel ReadGripModel(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ParseError(path, "cannot open grip model");
  nlohmann::json j;
  try {
    f >> j;
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(path, std::string("not a grip model: ") + e.what());
  }
  if (!j.is_object()) throw ParseError(path, "not a grip model: expected a JSON object");
  GripModel m;
  auto number = [&](const char* key) {
    if (!j.contains(key)) throw ParseError(path, std::string("grip model has no \"") + key + "\"");
    const auto& v = j.at(key);
    if (!v.is_number()) throw ParseError(path, std::string("\"") + key + "\" must be a number");
    return v.get<double>();
  };
  m.knee_force = number("knee_force");
  m.knee_activation = number("knee_activation");
  m.slope_low = number("slope_low");
  m.slope_high = number("slope_high");
  CheckGripModel(m, path);
  return m;
}

}  // namespace msk
