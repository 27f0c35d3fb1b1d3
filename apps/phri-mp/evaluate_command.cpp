#include "evaluate_command.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "base/core/number_text.hpp"
#include "base/io/atomic_file.hpp"
#include "phri/assess/wilcoxon.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/mp/intent_evaluation.hpp"
#include "trial/interaction_recording.hpp"

namespace {

phri::HandlePhysics Setting(const std::string& name, double noisy_position) {
  phri::HandlePhysics p;  // base: 3 kg, 10 N s/m, 0.5 N noise, 0.3 N bias, 0.05 mm
  if (name == "heavy") {
    p.mass = 5;
    p.damping = 20;
    p.force_noise = 0.2;
  } else if (name == "noisy") {
    p.position_noise = noisy_position;
  }
  return p;
}

struct Run {
  std::string task, setting;
  std::uint64_t seed;
  phri::IntentEvaluation eval;
};

// A score as it was computed (17 significant digits), for comparisons with the file pipeline.
std::string Exact(double x) { return base::FormatSignificant(x, 17); }

double Mean(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return x.empty() ? 0 : s / static_cast<double>(x.size());
}
double Std(const std::vector<double>& x) {
  const double m = Mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return x.size() > 1 ? std::sqrt(s / static_cast<double>(x.size() - 1)) : 0;
}

}  // namespace

void AddEvaluateOptions(CLI::App& sub, EvaluateArgs& a) {
  sub.add_option("--tasks", a.tasks, "two-targets, obstacle")->delimiter(',')->check(CLI::IsMember({"two-targets", "obstacle"}));
  sub.add_option("--settings", a.settings, "base, heavy (5 kg, 20 N s/m, 0.2 N), noisy (robot position noise)")
      ->delimiter(',')
      ->check(CLI::IsMember({"base", "heavy", "noisy"}));
  sub.add_option("--seeds", a.seeds, "Seeds 1..K")->check(CLI::PositiveNumber)->capture_default_str();
  sub.add_option("--noisy-position", a.noisy_position, "Position noise of the noisy setting, m")->capture_default_str();
  sub.add_option("--train", a.train, "Training trials per label (default: the protocol's)");
  sub.add_option("--test", a.test, "Test trials per label (default: the protocol's)");
  sub.add_option("--robot", a.robot, "Robot URDF (base .. right_hand): adds pHRIP-q, inferred in joint space and scored through FK");
  sub.add_option("--home", a.home, "Robot home joint angles for pHRIP-q, rad")->expected(1, 20)->delimiter(',');
  sub.add_option("--write-trials", a.write_trials,
                 "With --robot: also write pHRIP-q's generated trials as trial files (FOLDER/<task>_<setting>_seed<k>/{train,test}/NNN/trial.json, "
                 "the robot's joints and wrench with the true grip point), for phri-mp train/infer/eval");
  sub.add_option("-o,--output", a.output, "Output folder: intent_trials.csv, intent_cv.csv, intent_summary.md")->required();
}

namespace {

// pHRIP-q's trials of one run as robot recordings: the measured joint angles, the planar forces
// (z = 0) and the true planar path about the home endpoint, on the robot's clock.
void WriteJointTrials(const std::string& folder, const std::string& robot, const phri::IntentEvaluation& e, double rate) {
  for (const auto& [part, trials] : {std::pair<const char*, const std::vector<phri::IntentTrial>*>{"train", &e.joint_train}, {"test", &e.joint_test}})
    for (size_t k = 0; k < trials->size(); ++k) {
      const phri::IntentTrial& t = (*trials)[k];
      trial::InteractionRecording r;
      r.robot_model = robot;
      r.rate = rate;
      const Eigen::Index n = t.positions.rows();
      r.time = Eigen::VectorXd::LinSpaced(n, 0, static_cast<double>(n - 1)) / rate;
      r.joints = t.positions;
      r.force = Eigen::MatrixXd::Zero(n, 3);
      r.force.leftCols(2) = t.forces;
      r.truth = Eigen::MatrixXd::Zero(n, 3);
      r.truth.leftCols(2) = t.truth;
      r.truth.rowwise() += e.joint_origin.transpose();
      char name[32];
      std::snprintf(name, sizeof name, "%03zu", k);
      trial::WriteInteractionRecording((std::filesystem::path(folder) / part / name).string(), r);
    }
}

}  // namespace

int RunEvaluate(const cli::Tool& tool, const EvaluateArgs& a) {
  std::vector<Run> runs;
  phri::RobotModel robot;
  if (!a.robot.empty()) {
    robot = phri::ReadUrdf(a.robot, "base", "right_hand");
    if (static_cast<int>(a.home.size()) != robot.num_joints())
      throw std::invalid_argument("--home needs " + std::to_string(robot.num_joints()) + " joint angles");
  }
  // Every (task, setting, seed) is an independent, deterministic evaluation: they run on all
  // cores, and the results keep the order of the loops.
  struct Job {
    std::string task, setting;
    phri::IntentTask kind;
    phri::IntentEvaluationOptions options;
  };
  std::vector<Job> jobs;
  for (const std::string& task : a.tasks)
    for (const std::string& setting : a.settings)
      for (int seed = 1; seed <= a.seeds; ++seed) {
        phri::IntentEvaluationOptions o;
        o.physics = Setting(setting, a.noisy_position);
        o.seed = static_cast<std::uint64_t>(seed);
        const bool two = task == "two-targets";
        o.train_per_label = a.train > 0 ? a.train : (two ? 45 : 15);
        o.test_per_label = a.test > 0 ? a.test : (two ? 14 : 10);
        if (!a.robot.empty()) {
          o.robot = &robot;
          o.robot_home = Eigen::Map<const Eigen::VectorXd>(a.home.data(), static_cast<Eigen::Index>(a.home.size()));
        }
        jobs.push_back({task, setting, two ? phri::IntentTask::kTwoTargets : phri::IntentTask::kObstacle, o});
      }
  std::vector<phri::IntentEvaluation> results(jobs.size());
  std::vector<std::exception_ptr> errors(jobs.size());
  std::atomic<size_t> next{0};
  std::mutex report;
  auto worker = [&] {
    for (size_t j; (j = next++) < jobs.size();) {
      try {
        results[j] = phri::EvaluateIntent(jobs[j].kind, jobs[j].options);
        const std::lock_guard<std::mutex> lock(report);
        tool.Info("evaluated " + jobs[j].task + " / " + jobs[j].setting + " / seed " + std::to_string(jobs[j].options.seed));
      } catch (...) {
        errors[j] = std::current_exception();
      }
    }
  };
  const unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), static_cast<unsigned>(jobs.size())));
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  for (size_t j = 0; j < jobs.size(); ++j) runs.push_back({jobs[j].task, jobs[j].setting, jobs[j].options.seed, std::move(results[j])});
  std::vector<phri::IntentMethod> methods = {phri::IntentMethod::kPriorMean, phri::IntentMethod::kIp, phri::IntentMethod::kPhripForce,
                                             phri::IntentMethod::kPhripForceTrajectory};
  if (!a.robot.empty()) methods.push_back(phri::IntentMethod::kPhripJointForce);
  methods.push_back(phri::IntentMethod::kIpThesisProtocol);  // labelled: a same-target trial gives phase reference and goal
  methods.push_back(phri::IntentMethod::kPhripForceThesisProtocol);
  if (!a.write_trials.empty()) {
    if (a.robot.empty()) throw std::invalid_argument("--write-trials writes pHRIP-q's trials: give --robot");
    for (const Run& r : runs)
      WriteJointTrials((std::filesystem::path(a.write_trials) / (r.task + "_" + r.setting + "_seed" + std::to_string(r.seed))).string(), a.robot, r.eval,
                       Setting(r.setting, a.noisy_position).rate);
  }
  std::ostringstream trials, cvs, md;
  trials << "task,setting,seed,method,fraction,trial,label,rmse_m,dtw_m,correct_clear,end_error_x_m,end_error_y_m,force_variance,position_variance\n";
  cvs << "task,setting,seed,method,fraction,variance,cv_rmse_m\n";
  for (const Run& r : runs)
    for (const phri::IntentCell& c : r.eval.cells) {
      for (size_t k = 0; k < c.trials.size(); ++k)
        trials << r.task << ',' << r.setting << ',' << r.seed << ',' << phri::to_string(c.method) << ',' << c.fraction << ',' << k << ','
               << c.trials[k].label << ',' << Exact(c.trials[k].rmse) << ',' << Exact(c.trials[k].dtw) << ',' << (c.trials[k].correct_clear ? 1 : 0) << ','
               << Exact(c.trials[k].endpoint_error.x()) << ',' << Exact(c.trials[k].endpoint_error.y()) << ',' << c.force_variance << ',' << c.position_variance
               << '\n';
      for (const auto& [v, e] : c.cv_curve)
        cvs << r.task << ',' << r.setting << ',' << r.seed << ',' << phri::to_string(c.method) << ',' << c.fraction << ',' << v << ',' << e << '\n';
    }
  // Summary: pooled over seeds, per task x setting x method x fraction.
  md << "# Intent inference: IP vs pHRIP on generated handle trials\n\n"
     << "Pooled over seeds 1.." << a.seeds << ". RMSE and DTW of the generated continuation against the true one, mm, mean ± std; "
     << "σ² chosen by cross-validation on the training trials (median over seeds). Obstacle: % of trials on the true side and clear.\n\n";
  std::map<std::string, std::vector<std::string>> verdicts;
  std::vector<double> fractions;
  for (const phri::IntentCell& c : runs.front().eval.cells)
    if (std::find(fractions.begin(), fractions.end(), c.fraction) == fractions.end()) fractions.push_back(c.fraction);
  auto pooled = [&](const std::string& task, const std::string& setting, phri::IntentMethod m, double f) {
    std::vector<phri::IntentScore> out;
    for (const Run& r : runs)
      if (r.task == task && r.setting == setting)
        for (const phri::IntentScore& s : r.eval.Cell(m, f).trials) out.push_back(s);
    return out;
  };
  auto rmse = [](const std::vector<phri::IntentScore>& s) {
    std::vector<double> v;
    for (const auto& x : s) v.push_back(x.rmse);
    return v;
  };
  std::vector<std::string> criteria;
  bool all_pass = true;
  auto verdict = [&](bool ok, const std::string& what) {
    criteria.push_back(std::string(ok ? "PASS" : "FAIL") + " — " + what);
    all_pass = all_pass && ok;
  };
  for (const std::string& task : a.tasks)
    for (const std::string& setting : a.settings) {
      md << "## " << task << ", " << setting << "\n\n| method | ";
      for (double f : fractions) md << static_cast<int>(std::lround(100 * f)) << " % RMSE | DTW | " << (task == "obstacle" ? "side+clear | " : "");
      md << "\n|---|";
      for (size_t i = 0; i < fractions.size(); ++i) md << (task == "obstacle" ? "---|---|---|" : "---|---|");
      md << "\n";
      for (const phri::IntentMethod m : methods) {
        md << "| " << phri::to_string(m) << " | ";
        for (double f : fractions) {
          const auto s = pooled(task, setting, m, f);
          std::vector<double> r, d;
          int ok = 0;
          for (const auto& x : s) {
            r.push_back(1e3 * x.rmse);
            d.push_back(1e3 * x.dtw);
            ok += x.correct_clear;
          }
          char cell[160];
          std::snprintf(cell, sizeof cell, "%.1f ± %.1f | %.0f ± %.0f | ", Mean(r), Std(r), Mean(d), Std(d));
          md << cell;
          if (task == "obstacle") md << static_cast<int>(std::lround(100.0 * ok / std::max<size_t>(s.size(), 1))) << " % | ";
        }
        md << "\n";
      }
      md << "\nEndpoint error ellipses (95 %, mm: mean error; semi-axes) at each fraction:\n\n";
      for (const phri::IntentMethod m : methods) {
        md << "- " << phri::to_string(m) << ": ";
        for (double f : fractions) {
          const phri::ErrorEllipse e = phri::EndpointErrorEllipse(pooled(task, setting, m, f));
          char b[160];
          std::snprintf(b, sizeof b, "%d %% (%.1f, %.1f; %.1f x %.1f)  ", static_cast<int>(std::lround(100 * f)), 1e3 * e.mean.x(), 1e3 * e.mean.y(),
                        1e3 * e.major, 1e3 * e.minor);
          md << b;
        }
        md << "\n";
      }
      md << "\nσ² chosen (seed 1): ";
      for (const Run& r : runs)
        if (r.task == task && r.setting == setting && r.seed == 1)
          for (double f : fractions) {
            char b[160];
            std::snprintf(b, sizeof b, "%d %%: IP %.0e m², pHRIP %.0e N²; ", static_cast<int>(std::lround(100 * f)),
                          r.eval.Cell(phri::IntentMethod::kIp, f).position_variance, r.eval.Cell(phri::IntentMethod::kPhripForce, f).force_variance);
            md << b;
          }
      md << "\n\n";
      // The pass criteria that concern this task and setting.
      for (double f : fractions) {
        const auto ip = rmse(pooled(task, setting, phri::IntentMethod::kIp, f));
        const auto pf = rmse(pooled(task, setting, phri::IntentMethod::kPhripForce, f));
        const auto pft = rmse(pooled(task, setting, phri::IntentMethod::kPhripForceTrajectory, f));
        const auto prior = rmse(pooled(task, setting, phri::IntentMethod::kPriorMean, f));
        const int pct = static_cast<int>(std::lround(100 * f));
        char b[320];
        if (setting == "noisy" && task == "obstacle" && pct == 30) {
          int okf = 0, oki = 0;
          for (const auto& x : pooled(task, setting, phri::IntentMethod::kPhripForce, f)) okf += x.correct_clear;
          for (const auto& x : pooled(task, setting, phri::IntentMethod::kIp, f)) oki += x.correct_clear;
          const double n = static_cast<double>(pf.size()), rf = 100.0 * okf / n, ri = 100.0 * oki / n;
          std::snprintf(b, sizeof b, "noisy, obstacle, 30 %%: pHRIP_F side+clear %.0f %% vs IP %.0f %% (needs >= 90 %% and +15 points)", rf, ri);
          verdict(rf >= 90 && rf >= ri + 15, b);
        }
        if (setting != "noisy") {
          const double ratio = Mean(pft) / Mean(ip);
          std::snprintf(b, sizeof b, "%s, %s, %d %%: pHRIP_FT / IP mean RMSE = %.3f (needs <= 1.05)", setting.c_str(), task.c_str(), pct, ratio);
          verdict(ratio <= 1.05, b);
        }
        for (const auto& [name, v] : {std::pair<const char*, const std::vector<double>*>{"IP", &ip}, {"pHRIP_F", &pf}, {"pHRIP_FT", &pft}}) {
          std::snprintf(b, sizeof b, "%s, %s, %d %%: %s mean RMSE %.2f mm vs prior mean %.2f mm (no worse)", setting.c_str(), task.c_str(), pct, name,
                        1e3 * Mean(*v), 1e3 * Mean(prior));
          verdict(Mean(*v) <= Mean(prior), b);
        }
      }
    }
  // pHRIP (force only) against IP with a noisy robot: paired over every test trial of both tasks.
  if (std::find(a.settings.begin(), a.settings.end(), "noisy") != a.settings.end())
    for (double f : fractions) {
      const int pct = static_cast<int>(std::lround(100 * f));
      if (pct != 20 && pct != 30) continue;
      std::vector<double> ip, pf;
      for (const std::string& task : a.tasks) {
        const auto i = rmse(pooled(task, "noisy", phri::IntentMethod::kIp, f)), p = rmse(pooled(task, "noisy", phri::IntentMethod::kPhripForce, f));
        ip.insert(ip.end(), i.begin(), i.end());
        pf.insert(pf.end(), p.begin(), p.end());
      }
      const phri::WilcoxonResult w = phri::WilcoxonSignedRank(Eigen::Map<const Eigen::VectorXd>(pf.data(), static_cast<Eigen::Index>(pf.size())),
                                                              Eigen::Map<const Eigen::VectorXd>(ip.data(), static_cast<Eigen::Index>(ip.size())));
      char b[320];
      std::snprintf(b, sizeof b, "noisy, all tasks, %d %%: pHRIP_F mean RMSE %.2f mm vs IP %.2f mm, paired Wilcoxon p = %.2g over %zu trials (needs lower, p < 0.01, >= 96 trials)",
                    pct, 1e3 * Mean(pf), 1e3 * Mean(ip), w.p_value, pf.size());
      verdict(Mean(pf) < Mean(ip) && w.p_value < 0.01 && pf.size() >= 96, b);
    }
  md << "## Pass criteria (issue 10)\n\n";
  for (const std::string& c : criteria) md << "- " << c << "\n";
  md << "\nOverall: " << (all_pass ? "all pass" : "not all pass") << ". The generator and protocol were not tuned toward an answer.\n";
  base::WriteTextFilesTogether(a.output, {{"intent_trials.csv", trials.str()}, {"intent_cv.csv", cvs.str()}, {"intent_summary.md", md.str()}});
  int passed = 0;
  for (const auto& s : criteria) passed += s.rfind("PASS", 0) == 0;
  tool.Info(std::to_string(passed) + "/" + std::to_string(criteria.size()) + " pass criteria hold; wrote " + a.output + "/intent_summary.md");
  return cli::kExitOk;
}

void AddCoverageOptions(CLI::App& sub, CoverageArgs& a) {
  phri::CoverageOptions& o = a.options;
  sub.add_option("--task", a.task, "two-targets or obstacle")->check(CLI::IsMember({"two-targets", "obstacle"}))->capture_default_str();
  sub.add_option("--seed", o.seed, "Seed of the generated trials")->capture_default_str();
  sub.add_option("--train", o.train_per_label, "Demonstrations per label")->check(CLI::Range(2, 1000))->capture_default_str();
  sub.add_option("--calibration", o.calibration_per_label, "Calibration trials per label (each method's σ² by coverage)")->check(CLI::Range(1, 1000))->capture_default_str();
  sub.add_option("--test", o.test_per_label, "Test trials per label (the coverage measured)")->check(CLI::Range(1, 10000))->capture_default_str();
  sub.add_option("--fraction", o.fraction, "Observed fraction")->check(CLI::Range(0.05, 0.95))->capture_default_str();
  sub.add_option("--samples", o.samples, "Posterior samples per trial")->check(CLI::Range(10, 100000))->capture_default_str();
  sub.add_option("-o,--output", a.output, "Output folder: intent_coverage.csv and intent_coverage.md")->required();
}

int RunCoverage(const cli::Tool& tool, const CoverageArgs& a) {
  phri::CoverageOptions o = a.options;
  o.task = a.task == "obstacle" ? phri::IntentTask::kObstacle : phri::IntentTask::kTwoTargets;
  const std::vector<phri::CoverageRow> rows = phri::EvaluateBandCoverage(o);
  std::ostringstream csv, md;
  csv << "method,force_variance,position_variance,coverage,points,band_width_m\n";
  md << "# Coverage of pHRIP's 95 % posterior band (" << a.task << ", seed " << o.seed << ")\n\n" << 2 * o.train_per_label << " demonstrations; σ² by coverage on "
     << 2 * o.calibration_per_label << " calibration trials; measured on " << 2 * o.test_per_label << " test trials at " << 100 * o.fraction << " % observed, "
     << o.samples << " posterior samples each.\n\n| method | σ² forces (N²) | σ² positions (m²) | coverage | points | mean band width (mm) |\n|---|---|---|---|---|---|\n";
  for (const phri::CoverageRow& r : rows) {
    csv << phri::to_string(r.method) << ',' << r.force_variance << ',' << r.position_variance << ',' << Exact(r.coverage.coverage) << ',' << r.coverage.points
        << ',' << Exact(r.coverage.width) << '\n';
    char b[200];
    std::snprintf(b, sizeof b, "| %s | %g | %g | %.3f | %d | %.0f |\n", phri::to_string(r.method), r.force_variance, r.position_variance, r.coverage.coverage,
                  r.coverage.points, 1e3 * r.coverage.width);
    md << b;
  }
  base::WriteTextFilesTogether(a.output, {{"intent_coverage.csv", csv.str()}, {"intent_coverage.md", md.str()}});
  std::string summary;
  for (const phri::CoverageRow& r : rows) {
    char b[80];
    std::snprintf(b, sizeof b, "%s%s %.3f", summary.empty() ? "" : ", ", phri::to_string(r.method), r.coverage.coverage);
    summary += b;
  }
  tool.Info("coverage of the 95 % band: " + summary + "; wrote " + a.output + "/intent_coverage.md");
  return cli::kExitOk;
}
