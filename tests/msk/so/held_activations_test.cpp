#include "msk/so/held_activations.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "msk/core/error.hpp"

TEST_CASE("held activations: a table is interpolated linearly, other actuators stay free, gaps in time are errors") {
  msk::Table t;
  t.labels = {"BRA", "TRIlong"};
  t.time.resize(2);
  t.time << 0.0, 1.0;
  t.values.resize(2, 2);
  t.values << 0.2, 0.0, 0.6, 0.5;
  const std::vector<std::string> actuators = {"TRIlong", "BIClong", "BRA"};
  const msk::HeldActivations h(t, actuators, "held.sto");
  const Eigen::VectorXd a = h.At(0.25);
  CHECK(a[2] == Approx(0.3).margin(1e-15));   // BRA: 0.2 + 0.25 (0.6 - 0.2)
  CHECK(a[0] == Approx(0.125).margin(1e-15)); // TRIlong
  CHECK(std::isnan(a[1]));                    // BIClong free
  CHECK_THROWS_AS(h.At(1.5), msk::ParseError);
  t.labels[1] = "NOPE";
  CHECK_THROWS_WITH(msk::HeldActivations(t, actuators, "held.sto"), Catch::Contains("'NOPE' is not a muscle"));
  t.labels[1] = "TRIlong";
  t.values(1, 1) = 1.5;
  CHECK_THROWS_WITH(msk::HeldActivations(t, actuators, "held.sto"), Catch::Contains("outside [0, 1]"));
}

TEST_CASE("held activations: one value for named actuators, the rest free, at every time") {
  const auto h = msk::HeldActivations::Constant({"FDPL", "BIClong", "EDCI"}, {"FDPL", "EDCI", "FDPR"}, 0.33);
  CHECK_FALSE(h.empty());
  for (const double t : {-5.0, 0.0, 100.0}) {
    const Eigen::VectorXd a = h.At(t);
    CHECK(a[0] == 0.33);
    CHECK(std::isnan(a[1]));
    CHECK(a[2] == 0.33);
  }
  CHECK(msk::HeldActivations().empty());
}
