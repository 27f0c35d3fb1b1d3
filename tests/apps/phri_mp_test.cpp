// phri-mp dmp reruns every case of tests/reference/lai-dmp/cases from the command line.

#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "phri/io/matrix_csv.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"
#include "support/worst.hpp"

TEST_CASE("phri-mp dmp: every lai-dmp case from the command line, outputs within 1e-9 relative") {
  const std::string lai = test::ReferencePath("reference/lai-dmp");
  for (const char* c : {"a_example_p5", "b_p20", "b_p50", "c_K130", "d_tau05_rbf20_w05", "e_tau05_learn_only"}) {
    INFO(c);
    const std::string dir = lai + "/cases/" + c;
    std::ifstream f(dir + "/inputs.json");
    const nlohmann::json in = nlohmann::json::parse(f);
    const auto& le = in["learning"]["effective"];
    std::string flags = " --learner lai --K " + std::to_string(le["K"].get<double>()) + " --alpha " + std::to_string(le["alpha"].get<double>()) +
                        " --basis " + std::to_string(le["numrbf"].get<int>()) + " --width " + std::to_string(le["width"].get<double>()) +
                        " --rate " + std::to_string(le["datafreq"].get<double>());
    if (in["learning"]["init_options_passed"].contains("tauval"))
      flags += " --tau " + std::to_string(in["learning"]["init_options_passed"]["tauval"].get<double>());
    if (in["generation"]["run_options_passed"].contains("tauval"))
      flags += " --generation-tau " + std::to_string(in["generation"]["run_options_passed"]["tauval"].get<double>());
    const std::string out = test::ScratchDir(std::string("phri_mp_") + c);
    const auto r = test::RunTool("phri-mp", "dmp --learn " + lai + "/learn_pos.csv --observation " + dir + "/obs_pos.csv --reference " + dir +
                                                "/ref_pos.csv" + flags + " -o " + out);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    double worst = 0;
    for (const char* name : {"weights.csv", "run_forcing.csv", "gen_pos.csv", "gen_vel.csv", "gen_accel.csv"}) {
      const Eigen::MatrixXd a = phri::ReadMatrixCsv(out + "/" + name), b = phri::ReadMatrixCsv(dir + "/" + name);
      REQUIRE(a.rows() == b.rows());
      worst = test::Worst(worst, ((a - b).array().abs() / b.array().abs().max(1.0)).maxCoeff());
    }
    INFO("worst " << worst);
    CHECK(worst < 1e-9);
  }
}
