#pragma once
// The subcommands of msk-model, one function each; main.cpp holds the flags. Each reads the
// model, edits it with libmsk, and writes the .osim (msk::WriteOsim); `info` prints instead.

#include <string>
#include <vector>

namespace msk_model {

struct Inputs {
  std::string model, output, sex = "male";
  std::vector<std::string> items;  ///< name=value[,…] items of lock / scale / set-mass, names of weld / remove-muscles
  std::vector<std::string> keep;   ///< remove-muscles --keep
  bool preserve_mass_distribution = false;
  double mass = -1, humerus = 0, forearm = 0, hand = 0.08, body_mass = 0;
};

/// Each returns a one-line summary for the log (info: the report for stdout).
std::string Info(const Inputs& in);
std::string Convert(const Inputs& in);
std::string Lock(const Inputs& in);
std::string Weld(const Inputs& in);
std::string Scale(const Inputs& in);
std::string SetMass(const Inputs& in);
std::string RemoveMuscles(const Inputs& in);
std::string ThesisArm(const Inputs& in);

}  // namespace msk_model
