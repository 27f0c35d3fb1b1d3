#pragma once
// phri-sim's subcommands besides the trial itself and the block task (blocks_command.hpp): a
// participant's grip calibration session (grip-session) and a whole synthetic study (study).
// Each adds its flags to the app and runs when parsed.

#include <string>

#include "cli/tool.hpp"
#include "trial/grip_session_simulation.hpp"
#include "trial/study_simulation.hpp"

struct GripSessionArgs {
  trial::GripSessionSpec spec;
  std::string output;
};
CLI::App* AddGripSessionCommand(CLI::App& app, GripSessionArgs& a);
int RunGripSession(const cli::Tool& tool, const GripSessionArgs& a);

CLI::App* AddStudyCommand(CLI::App& app, trial::StudySpec& st);
int RunStudy(const cli::Tool& tool, const trial::StudySpec& st);
