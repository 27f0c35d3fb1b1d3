#include "msk/io/external_loads_file.hpp"

#include <catch2/catch.hpp>

#include "msk/core/error.hpp"
#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"

TEST_CASE("external loads: OpenSim's hand load setup reads, resolves its data file and writes back the same") {
  const std::string setup = test::ReferencePath("reference/opensim-4.6/mobl/inputs/hand_load_ExternalLoads.xml");
  const msk::ExternalLoads loads = msk::ReadExternalLoads(setup);
  REQUIRE(loads.forces.size() == 1);
  const msk::ExternalForceSpec& f = loads.forces[0];
  CHECK(f.applied_to_body == "hand");
  CHECK(f.force_expressed_in_body == "ground");
  CHECK(f.point_expressed_in_body == "hand");
  CHECK(f.force_identifier == "hand_force_v");
  CHECK(f.point_identifier == "hand_force_p");
  CHECK(f.torque_identifier == "hand_torque_");
  const msk::Table data = msk::ReadStorage(msk::ResolveExternalLoadsData(setup, loads));
  const auto fc = msk::ExternalLoadColumns(data, f.force_identifier, setup);
  CHECK(data.values(0, fc[1]) == -20);
  const std::string out = test::ScratchDir("external_loads") + "/copy.xml";
  msk::WriteExternalLoads(out, loads);
  const msk::ExternalLoads back = msk::ReadExternalLoads(out);
  REQUIRE(back.forces.size() == 1);
  CHECK(back.datafile == loads.datafile);
  CHECK(back.forces[0].point_expressed_in_body == "hand");
  CHECK(back.forces[0].torque_identifier == "hand_torque_");
  CHECK_THROWS_WITH(msk::ExternalLoadColumns(data, "grf_v", setup), Catch::Contains("no column 'grf_vx'"));
}

TEST_CASE("external loads: malformed setups name the file and line") {
  CHECK_THROWS_WITH(msk::ParseExternalLoads("a.xml", "<OpenSimDocument>\n<ExternalLoads>\n</Oops>"), Catch::Contains("a.xml:") && Catch::Contains("malformed XML"));
  CHECK_THROWS_WITH(msk::ParseExternalLoads("b.xml", "<OpenSimDocument>\n<Model/>\n</OpenSimDocument>"), Catch::Contains("no <ExternalLoads>"));
  CHECK_THROWS_WITH(msk::ParseExternalLoads("c.xml", "<OpenSimDocument><ExternalLoads><objects>\n<ExternalForce name=\"f\">\n"
                                                     "<force_identifier>v</force_identifier></ExternalForce></objects></ExternalLoads></OpenSimDocument>"),
                    Catch::Contains("c.xml:2:") && Catch::Contains("no applied_to_body"));
}
