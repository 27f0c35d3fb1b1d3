#include "trial/manifest.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "msk/core/error.hpp"

namespace trial {

std::string TrialManifest::Path(const std::string& relative) const {
  const std::filesystem::path p(relative);
  return p.is_absolute() || directory.empty() ? relative : (std::filesystem::path(directory) / p).string();
}

TrialManifest ReadTrialManifest(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw msk::ParseError(path, "cannot open the trial manifest");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {  // syntax, or a number too large for a double
    throw msk::ParseError(path, std::string("not valid JSON: ") + e.what());
  }
  TrialManifest m;
  m.directory = std::filesystem::path(path).parent_path().string();
  auto need = [&](const nlohmann::json& obj, const char* section, const char* key) -> const nlohmann::json& {
    if (!obj.contains(key)) throw msk::ParseError(path, std::string("missing \"") + section + "." + key + "\"");
    return obj.at(key);
  };
  try {
    const auto& models = need(j, "", "models");
    m.arm_model = models.value("arm", "");
    m.robot_model = need(models, "models", "robot").get<std::string>();
    m.handle = need(models, "models", "handle").get<std::string>();
    m.base_link = models.value("base_link", m.base_link);
    m.tip_link = models.value("tip_link", m.tip_link);
    const auto& files = need(j, "", "files");
    m.markers = files.value("markers", "");
    m.robot_joints = need(files, "files", "robot_joints").get<std::string>();
    m.wrench = need(files, "files", "wrench").get<std::string>();
    m.emg = files.value("emg", "");
    m.grip = files.value("grip", "");
    if (j.contains("rates")) {
      const auto& r = j.at("rates");
      m.marker_rate = r.value("markers", m.marker_rate);
      m.robot_rate = r.value("robot", m.robot_rate);
      m.wrench_rate = r.value("wrench", m.wrench_rate);
      m.emg_rate = r.value("emg", m.emg_rate);
    }
    // A placement: x y z (m) roll pitch yaw (rad), as trial/placement.hpp takes it.
    auto placement = [&](const nlohmann::json& v, const char* key, std::array<double, 6>& out) {
      if (!v.is_array() || v.size() != 6) throw msk::ParseError(path, std::string("\"") + key + "\" needs 6 numbers: x y z roll pitch yaw");
      for (size_t k = 0; k < 6; ++k) {
        out[k] = v.at(k).get<double>();
        // Metres and radians of a lab: a placement of 1e308 stalls the IK and the hand load.
        if (!(std::abs(out[k]) <= 100.0))
          throw msk::ParseError(path, std::string("\"") + key + "\"[" + std::to_string(k) + "] is " + std::to_string(out[k]) +
                                          "; expected a finite value within ±100 (m or rad)");
      }
    };
    placement(need(j, "", "robot_in_ground"), "robot_in_ground", m.robot_in_ground);
    m.hand_body = j.value("hand_body", m.hand_body);
    if (j.contains("hand_in_sensor")) {
      placement(j.at("hand_in_sensor"), "hand_in_sensor", m.hand_in_sensor);
      m.has_hand_in_sensor = true;
    }
    auto rate = [&](double v, const char* key) {
      if (!(v > 0 && v <= 1e6)) throw msk::ParseError(path, std::string("\"rates.") + key + "\" is " + std::to_string(v) + "; expected (0, 1e6] Hz");
    };
    rate(m.marker_rate, "markers");
    rate(m.robot_rate, "robot");
    rate(m.wrench_rate, "wrench");
    rate(m.emg_rate, "emg");
    if (j.contains("conditions")) {
      const auto& c = j.at("conditions");
      if (!c.is_object()) throw msk::ParseError(path, "\"conditions\" must be an object {participant, distance_m, width_m}");
      m.participant = c.value("participant", "");
      m.distance = c.value("distance_m", -1.0);
      m.width = c.value("width_m", -1.0);
      for (const auto& [key, v] : {std::pair{"distance_m", m.distance}, {"width_m", m.width}})
        if (c.contains(key) && !(v > 0 && v <= 10)) throw msk::ParseError(path, std::string("\"conditions.") + key + "\" must be in (0, 10] m");
    }
    // The participant's grip calibration (msk-emg session's grip_model.json), if the trial names it.
    if (j.contains("grip_calibration")) {
      if (!j.at("grip_calibration").is_string()) throw msk::ParseError(path, "\"grip_calibration\" must be a file name");
      m.grip_calibration = j.at("grip_calibration").get<std::string>();
    }
    if (j.contains("arm_edits")) {
      const auto& e = j.at("arm_edits");
      if (e.contains("locked"))
        for (const auto& [k, v] : e.at("locked").items()) {
          m.locked[k] = v.get<double>();
          if (!(std::abs(m.locked[k]) <= 1e3)) throw msk::ParseError(path, "\"arm_edits.locked." + k + "\" must be a finite coordinate value");
        }
      m.placeholder_mass_properties = e.value("placeholder_mass_properties", m.placeholder_mass_properties);
    }
    if (j.contains("movement")) {
      const auto& mv = j.at("movement");
      if (!mv.is_object() || !mv.contains("start_s") || !mv.contains("end_s"))
        throw msk::ParseError(path, "\"movement\" must be {\"start_s\": t0, \"end_s\": t1} on the robot clock");
      m.movement_start = mv.at("start_s").get<double>();
      m.movement_end = mv.at("end_s").get<double>();
      if (!(m.movement_end > m.movement_start) || !(std::abs(m.movement_start) <= 1e9) || !(std::abs(m.movement_end) <= 1e9))
        throw msk::ParseError(path, "\"movement\" needs finite times with end_s after start_s");
      m.has_movement = true;
    }
    if (j.contains("truth")) {
      for (const auto& [k, v] : j.at("truth").items()) {
        if (v.is_string()) m.truth[k] = v.get<std::string>();
        else if (v.is_number()) m.truth_values[k] = v.get<double>();
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw msk::ParseError(path, std::string("malformed manifest: ") + e.what());
  }
  return m;
}

void WriteTrialManifest(std::ostream& out, const TrialManifest& m) {
  nlohmann::json j;
  j["models"] = {{"arm", m.arm_model}, {"robot", m.robot_model}, {"handle", m.handle}, {"base_link", m.base_link}, {"tip_link", m.tip_link}};
  j["files"] = {{"markers", m.markers}, {"robot_joints", m.robot_joints}, {"wrench", m.wrench}, {"emg", m.emg}, {"grip", m.grip}};
  j["rates"] = {{"markers", m.marker_rate}, {"robot", m.robot_rate}, {"wrench", m.wrench_rate}, {"emg", m.emg_rate}};
  j["robot_in_ground"] = m.robot_in_ground;
  j["hand_body"] = m.hand_body;
  if (m.has_hand_in_sensor) j["hand_in_sensor"] = m.hand_in_sensor;
  if (m.has_movement) j["movement"] = {{"start_s", m.movement_start}, {"end_s", m.movement_end}};
  if (!m.grip_calibration.empty()) j["grip_calibration"] = m.grip_calibration;
  nlohmann::json conditions = nlohmann::json::object();
  if (!m.participant.empty()) conditions["participant"] = m.participant;
  if (m.distance > 0) conditions["distance_m"] = m.distance;
  if (m.width > 0) conditions["width_m"] = m.width;
  if (!conditions.empty()) j["conditions"] = conditions;
  nlohmann::json locked = nlohmann::json::object();
  for (const auto& [k, v] : m.locked) locked[k] = v;
  j["arm_edits"] = {{"locked", locked}, {"placeholder_mass_properties", m.placeholder_mass_properties}};
  nlohmann::json truth;
  for (const auto& [k, v] : m.truth) truth[k] = v;
  for (const auto& [k, v] : m.truth_values) truth[k] = v;
  j["truth"] = truth;
  out << j.dump(2) << "\n";
}

}  // namespace trial
