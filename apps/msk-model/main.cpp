// msk-model: the model edits a study needs (docs/scaling.md), each a subcommand from one .osim
// to another: info, convert, lock, weld, scale, set-mass, remove-muscles, thesis-arm.

#include <cstdio>

#include "cli/tool.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-model", "Inspect and edit OpenSim models: info, convert, lock, weld, scale, set-mass, remove-muscles, thesis-arm");
  auto& app = tool.app();
  app.require_subcommand(1);
  msk_model::Inputs in;
  auto sub = [&](const char* name, const char* what, bool writes) {
    CLI::App* s = app.add_subcommand(name, what);
    s->add_option("-m,--model", in.model, "Model (.osim)")->required();
    if (writes) s->add_option("-o,--output", in.output, "Edited model (.osim)")->required();
    return s;
  };
  CLI::App* info = sub("info", "Coordinates (motion types, ranges), bodies, muscles, markers, and what the reader skipped", false);
  CLI::App* convert = sub("convert", "Read and write back as an OpenSim 4 document", true);
  CLI::App* lock = sub("lock", "Lock coordinates at values: name=value,... (degrees for rotational coordinates)", true);
  lock->add_option("values", in.items, "name=value")->required()->delimiter(',');
  CLI::App* weld = sub("weld", "Weld joints at the default pose: joint,... (their coordinates leave the model)", true);
  weld->add_option("joints", in.items, "Joints to weld")->required()->delimiter(',');
  CLI::App* scale = sub("scale", "Scale bodies as OpenSim does: body=s or body=sx:sy:sz,...", true);
  scale->add_option("factors", in.items, "body=s or body=sx:sy:sz")->required()->delimiter(',');
  scale->add_flag("--preserve-mass-distribution", in.preserve_mass_distribution, "Keep the masses (else multiplied by sx*sy*sz)");
  scale->add_option("--mass", in.mass, "Total mass after scaling, kg (all masses scaled by one factor)");
  CLI::App* set_mass = sub("set-mass", "Mass properties: body=m[:cx:cy:cz[:Ixx:Iyy:Izz]],... (kg, m, kg m^2)", true);
  set_mass->add_option("values", in.items, "body=m[:cx:cy:cz[:Ixx:Iyy:Izz]]")->required()->delimiter(',');
  CLI::App* remove = sub("remove-muscles", "Remove the named muscles, or all but --keep", true);
  remove->add_option("muscles", in.items, "Muscles to remove")->delimiter(',');
  remove->add_option("--keep", in.keep, "Muscles to keep (all others removed)")->delimiter(',');
  CLI::App* thesis = sub("thesis-arm", "The thesis' 5-DoF experiment model from MoBL-ARMS 4.1 (seed §5.1, §5.3.6, Appendix A)", true);
  thesis->add_option("--humerus", in.humerus, "Humerus length, m (shoulder to elbow joint centre)")->required()->check(CLI::PositiveNumber);
  thesis->add_option("--forearm", in.forearm, "Forearm (ulna) length, m (elbow to wrist joint centre)")->required()->check(CLI::PositiveNumber);
  thesis->add_option("--body-mass", in.body_mass, "Body mass, kg")->required()->check(CLI::PositiveNumber);
  thesis->add_option("--hand-length", in.hand, "Wrist joint centre to third metacarpale, m")->capture_default_str()->check(CLI::PositiveNumber);
  thesis->add_option("--sex", in.sex, "de Leva's table to use")->check(CLI::IsMember({"male", "female"}))->capture_default_str();
  return tool.Run(argc, argv, [&]() {
    if (info->parsed()) {
      std::fputs(msk_model::Info(in).c_str(), stdout);
      return cli::kExitOk;
    }
    tool.Info(convert->parsed()    ? msk_model::Convert(in)
              : lock->parsed()     ? msk_model::Lock(in)
              : weld->parsed()     ? msk_model::Weld(in)
              : scale->parsed()    ? msk_model::Scale(in)
              : set_mass->parsed() ? msk_model::SetMass(in)
              : remove->parsed()   ? msk_model::RemoveMuscles(in)
                                   : msk_model::ThesisArm(in));
    return cli::kExitOk;
  });
}
