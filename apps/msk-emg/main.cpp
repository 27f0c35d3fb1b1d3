// msk-emg: sEMG processing and the grip-strength model (docs/requirements.md §7, thesis §5.3.4–5.5.1).

#include "cli/tool.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-emg", "sEMG envelopes, RMS intensity, normalisation, fatigue spectra, statistics and the grip-strength model");
  msk_emg::Inputs in;
  const msk_emg::Commands c = msk_emg::AddCommands(tool.app(), in);

  return tool.Run(argc, argv, [&]() {
    std::string summary;
    if (c.session->parsed()) {
      const int code = msk_emg::RunSession(in, summary);
      if (code == 0) tool.Info(summary);
      else tool.Warn(summary);
      return code == 0 ? cli::kExitOk : cli::kExitFailure;
    }
    if (c.cohort->parsed()) {
      tool.Info(msk_emg::RunCohort(in));
      return cli::kExitOk;
    }
    if (c.butter->parsed()) summary = msk_emg::RunButter(in);
    else if (c.process->parsed()) summary = msk_emg::RunProcess(in);
    else if (c.fatigue->parsed()) summary = msk_emg::RunFatigue(in);
    else if (c.stats->parsed()) summary = msk_emg::RunStats(in);
    else if (c.fit->parsed()) summary = msk_emg::RunFitGrip(in);
    else summary = msk_emg::RunApplyGrip(in);
    tool.Info(summary);
    return cli::kExitOk;
  });
}
