// The study generator (study_simulation.hpp). Every draw comes from one generator seeded by the
// study's seed, participant after participant, so the same seed writes the same study; each
// trial has its own noise seed.
#include "trial/study_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "base/core/number_text.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/scale/thesis_arm.hpp"
#include "trial/grip_session_simulation.hpp"
#include "trial/simulation.hpp"

namespace trial {
namespace {
namespace fs = std::filesystem;

double Clipped(std::mt19937_64& rng, double mean, double sd, double lo, double hi) {
  std::normal_distribution<double> n(mean, sd);
  return std::clamp(n(rng), lo, hi);
}

std::string Id(int k) {
  std::ostringstream s;
  s << 'P' << std::setw(2) << std::setfill('0') << k;
  return s.str();
}

// Folder names of a condition: D120_W01875_r1 (mm and hundredths of a mm), d045_r1.
std::string FittsName(double d, double w, int r) {
  std::ostringstream s;
  s << "D" << std::lround(d * 1000) << "_W" << std::setw(5) << std::setfill('0') << std::lround(w * 1e5) << "_r" << r;
  return s.str();
}
std::string IntentName(double direction, int r) {
  std::ostringstream s;
  s << "d" << std::setw(3) << std::setfill('0') << std::lround(direction) << "_r" << r;
  return s.str();
}

std::string Num(double v) { return base::FormatSignificant(v, 10); }

}  // namespace

std::string SimulateStudy(const StudySpec& spec, const std::function<void(int, int)>& progress) {
  if (spec.participants < 1 || spec.participants > 99) throw std::invalid_argument("a study has 1 to 99 participants");
  if (spec.repetitions < 1 || spec.intent_reaches < 2) throw std::invalid_argument("at least 1 repetition and 2 intent reaches per target");
  if (spec.distances.empty() || spec.widths.empty()) throw std::invalid_argument("at least one Fitts distance and width");
  const msk::Model mobl = msk::ReadOsim(spec.mobl_model);
  const fs::path root = fs::absolute(spec.output);  // the manifests name their models by absolute path
  fs::create_directories(root);
  std::mt19937_64 rng(spec.seed);
  std::vector<StudyParticipant> people;
  for (int k = 1; k <= spec.participants; ++k) {
    StudyParticipant p;
    p.id = Id(k);
    p.sex = std::uniform_real_distribution<double>(0, 1)(rng) < 0.5 ? "male" : "female";
    p.body_mass = Clipped(rng, 72, 10, 50, 100);
    p.humerus = Clipped(rng, 0.31, 0.02, 0.25, 0.37);
    p.forearm = Clipped(rng, 0.27, 0.015, 0.225, 0.315);
    p.fitts_a = Clipped(rng, 0.894, 0.25, 0.3, 1.4);
    p.fitts_b = Clipped(rng, 0.155, 0.05, 0.05, 0.4);
    people.push_back(p);
  }
  const int per_person = static_cast<int>(spec.distances.size() * spec.widths.size()) * spec.repetitions +
                         static_cast<int>(spec.intent_directions.size()) * spec.intent_reaches;
  const int total = per_person * spec.participants;
  int done = 0;
  std::ostringstream yaml;
  yaml << "# A synthetic study written by phri-sim study (seed " << spec.seed << "); docs/study.md.\n"
       << "# Paths are relative to this file. Each participant's truth is in <id>/truth.json; the\n"
       << "# workflow (workflow/Snakefile) reads only what a lab would have.\n"
       << "study: synthetic\nseed: " << spec.seed << "\n"
       << "models:\n  mobl: " << fs::absolute(spec.mobl_model).string() << "\n  robot: " << fs::absolute(spec.robot_model).string()
       << "\n  handle: " << fs::absolute(spec.handle).string() << "\n"
       << "conditions:\n  fitts_distances_m: [";
  for (std::size_t i = 0; i < spec.distances.size(); ++i) yaml << (i ? ", " : "") << Num(spec.distances[i]);
  yaml << "]\n  fitts_widths_m: [";
  for (std::size_t i = 0; i < spec.widths.size(); ++i) yaml << (i ? ", " : "") << Num(spec.widths[i]);
  yaml << "]\n  fitts_repetitions: " << spec.repetitions << "\n  fitts_direction_deg: " << Num(spec.fitts_direction) << "\n  intent_directions_deg: [";
  for (std::size_t i = 0; i < spec.intent_directions.size(); ++i) yaml << (i ? ", " : "") << Num(spec.intent_directions[i]);
  yaml << "]\n  intent_distance_m: " << Num(spec.intent_distance) << "\nparticipants:\n";
  for (std::size_t pi = 0; pi < people.size(); ++pi) {
    const StudyParticipant& p = people[pi];
    const fs::path dir = root / p.id;
    fs::create_directories(dir);
    // The participant's own arm, made as msk-model thesis-arm makes it.
    msk::ThesisArmInputs arm_in;
    arm_in.humerus_length = p.humerus;
    arm_in.forearm_length = p.forearm;
    arm_in.body_mass = p.body_mass;
    arm_in.sex = p.sex == "male" ? msk::Sex::kMale : msk::Sex::kFemale;
    msk::WriteOsim(msk::MakeThesisArm(mobl, arm_in).model, (dir / "arm.osim").string());
    // The grip calibration session; its truth.json also sets the trials' sEMG.
    GripSessionSpec g;
    g.participant = p.id;
    g.seed = spec.seed * 1000u + static_cast<unsigned>(pi) + 1;
    WriteGripSession(SimulateGripSession(g), (dir / "grip_session").string());
    nlohmann::json truth = {{"id", p.id}, {"sex", p.sex}, {"body_mass_kg", p.body_mass}, {"humerus_m", p.humerus}, {"forearm_m", p.forearm},
                            {"fitts_a_s", p.fitts_a}, {"fitts_b_s_per_bit", p.fitts_b}, {"grip", "grip_session/truth.json"},
                            {"simulation_model", "arm.osim"}};
    msk::WriteFileAtomically((dir / "truth.json").string(), [&](std::ostream& o) { o << truth.dump(2) << "\n"; });
    TrialSpec base;
    base.arm_model = (dir / "arm.osim").string();
    base.robot_model = spec.robot_model;
    base.handle = spec.handle;
    base.marker_noise = spec.marker_noise;
    base.fitts_a = p.fitts_a;
    base.fitts_b = p.fitts_b;
    base.participant = (dir / "grip_session" / "truth.json").string();
    base.participant_id = p.id;
    base.arm_edits = TrialArmEdits{};  // the thesis arm is already the experiment model (as the demo runs it)
    std::vector<std::string> fitts, intent_train, intent_test;
    unsigned trial_seed = spec.seed * 100000u + static_cast<unsigned>(pi) * 1000u;
    for (double d : spec.distances)
      for (double w : spec.widths)
        for (int r = 1; r <= spec.repetitions; ++r) {
          TrialSpec t = base;
          t.distance = d;
          t.width = w;
          t.direction = spec.fitts_direction;
          t.seed = ++trial_seed;
          const std::string rel = "fitts/" + FittsName(d, w, r);
          t.output = (dir / rel).string();
          SimulateTrial(t);
          fitts.push_back(p.id + "/" + rel + "/trial.json");
          if (progress) progress(++done, total);
        }
    for (double direction : spec.intent_directions)
      for (int r = 1; r <= spec.intent_reaches; ++r) {
        TrialSpec t = base;
        t.distance = spec.intent_distance;
        t.direction = direction;
        t.seed = ++trial_seed;
        const std::string rel = "intent/" + IntentName(direction, r);
        t.output = (dir / rel).string();
        SimulateTrial(t);
        (r < spec.intent_reaches ? intent_train : intent_test).push_back(p.id + "/" + rel + "/trial.json");
        if (progress) progress(++done, total);
      }
    auto list = [&](const char* key, const std::vector<std::string>& v) {
      yaml << "      " << key << ":\n";
      for (const std::string& s : v) yaml << "        - " << s << "\n";
    };
    yaml << "  - id: " << p.id << "\n    sex: " << p.sex << "\n    body_mass_kg: " << Num(p.body_mass) << "\n    humerus_m: " << Num(p.humerus)
         << "\n    forearm_m: " << Num(p.forearm) << "\n    sessions:\n      grip: " << p.id << "/grip_session/session.json\n    trials:\n";
    list("fitts", fitts);
    list("intent_train", intent_train);
    list("intent_test", intent_test);
  }
  msk::WriteFileAtomically((root / "study.yaml").string(), [&](std::ostream& o) { o << yaml.str(); });
  return std::to_string(spec.participants) + " participants, " + std::to_string(total) + " trials and " + std::to_string(spec.participants) +
         " grip sessions in " + (root / "study.yaml").string();
}

}  // namespace trial
