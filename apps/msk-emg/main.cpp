// msk-emg: sEMG processing and the grip-strength model (docs/requirements.md §7, thesis §5.3.4–5.5.1).

#include "cli/tool.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-emg", "sEMG envelopes, RMS intensity, normalisation, fatigue spectra, statistics and the grip-strength model");
  msk_emg::Inputs in;
  auto& app = tool.app();
  app.require_subcommand(1);
  auto add_emg = [&](CLI::App* s, std::vector<std::string>& emg, std::vector<std::string>& channels) {
    s->add_option("--emg", emg, "Raw sEMG (CSV with a t or time column, or .sto/.mot); several files are one participant's trials")
        ->required()
        ->expected(1, 1000);
    s->add_option("--channels", channels, "Channels to use (default: all)")->delimiter(',');
  };
  CLI::App* butter = app.add_subcommand("butter", "Butterworth filter coefficients (CSV: index, b, a)");
  butter->add_option("--order", in.order, "Filter order")->capture_default_str();
  butter->add_option("--band", in.band, "low, high, bandpass or bandstop")->capture_default_str();
  butter->add_option("--cutoff", in.cutoff, "Cutoff (or lower band edge), Hz")->capture_default_str();
  butter->add_option("--cutoff-high", in.cutoff_high, "Upper band edge, Hz (bandpass, bandstop)");
  butter->add_option("--fs", in.fs, "Sampling rate, Hz")->capture_default_str();
  butter->add_option("-o,--output", in.output, "Output CSV")->required();

  CLI::App* process = app.add_subcommand("process", "Rectify, envelope (zero-phase low-pass), trim, sliding RMS and range normalisation");
  msk::EmgProcessOptions& po = in.process;
  add_emg(process, po.emg, po.channels);
  process->add_option("--order", po.order, "Envelope low-pass order")->capture_default_str();
  process->add_option("--lowpass", po.cutoff, "Envelope low-pass cutoff, Hz")->capture_default_str();
  process->add_option("--trim", po.trim, "Seconds dropped at each end of the trimmed envelope")->capture_default_str();
  process->add_option("--rms-window", po.rms_window, "RMS window, s")->capture_default_str();
  process->add_option("--rms-hop", po.rms_hop, "RMS window spacing, s")->capture_default_str();
  process->add_option("--rest", po.rest_from, "Start of the relaxed hold used for the minimum, s")->capture_default_str();
  process->add_option("--rest-end", po.rest_to, "End of the relaxed hold, s")->capture_default_str();
  process->add_option("-o,--output", po.output, "Output folder")->required();

  CLI::App* fatigue = app.add_subcommand("fatigue", "Welch PSD and FFT per part of each trial, mean/peak frequency, ANOVA first vs last");
  msk::EmgFatigueOptions& fo = in.fatigue;
  add_emg(fatigue, fo.emg, fo.channels);
  fatigue->add_option("--segment", fo.segment, "Welch segment length, samples")->capture_default_str();
  fatigue->add_option("--overlap", fo.overlap, "Welch overlap, samples")->capture_default_str();
  fatigue->add_option("--parts", fo.parts, "Parts per trial")->capture_default_str();
  fatigue->add_option("--smooth-sigma", fo.smooth_sigma, "Gaussian smoothing sigma, bins")->capture_default_str();
  fatigue->add_option("--smooth-window", fo.smooth_window, "MATLAB-style Gaussian window, bins")->capture_default_str();
  fatigue->add_option("-o,--output", fo.output, "Output folder")->required();

  CLI::App* stats = app.add_subcommand("stats", "One-way ANOVA and Pearson/Spearman correlations over CSV columns");
  stats->add_option("--input", in.input, "Numeric CSV")->required();
  stats->add_option("--anova", in.anova, "Columns that are the groups")->delimiter(',');
  stats->add_option("--correlate", in.correlate, "Column pairs x:y")->delimiter(',');
  stats->add_option("-o,--output", in.output, "Output CSV (test, quantity, value)")->required();

  CLI::App* fit = app.add_subcommand("fit-grip", "Fit the two-element grip model on isometric samples, validate on exercise samples");
  fit->add_option("--samples", in.samples, "CSV: participant, kind (0 isometric, 1 exercise), activation, force (normalised)")->required();
  fit->add_option("--knee-force", in.knee_force, "Normalised force where slow fibres saturate")->capture_default_str();
  fit->add_option("--outlier-sd", in.outlier_sd, "Outlier rule: RMSE above the others' mean by this many SDs")->capture_default_str();
  fit->add_option("-o,--output", in.output, "Grip model (.json)")->required();

  CLI::App* apply = app.add_subcommand("apply-grip", "Grip force trace -> FDP/EDC activation .sto for msk-so --fix-activations");
  msk::GripApplyOptions& ao = in.apply;
  apply->add_option("--model", ao.model, "Grip model from fit-grip (.json)")->required();
  apply->add_option("--force", ao.force, "Grip force (CSV or .sto: time + one force column, N)")->required();
  apply->add_option("--channels", ao.channels, "The force column, if the file has several")->delimiter(',');
  apply->add_option("--force-range", ao.force_range, "The participant's min and max grip force, N")->expected(2)->required();
  apply->add_option("--muscles", ao.muscles, "Muscles that receive the activation")->delimiter(',')->capture_default_str();
  apply->add_option("-o,--output", ao.output, "Activation .sto")->required();

  CLI::App* session = app.add_subcommand("session", "A grip calibration session end to end: envelopes, normalisation, the grip model with outlier "
                                                    "trials, validation, FDP-vs-EDC statistics and fatigue (thesis §5.3.4–5.5.1)");
  session->add_option("--manifest", in.manifest, "session.json (phri-sim grip-session writes one; docs/grip_study.md)")->required();
  session->add_option("--outlier-sd", in.outlier_sd, "Outlier trials: log RMSE above the others' mean by this many SDs")->capture_default_str();
  session->add_option("--range-top", in.range_top,
                      "Top of the normalisation range: hold (the strongest trial's hold median) or loudest (the loudest window, as the thesis; "
                      "biased high)")
      ->check(CLI::IsMember({"hold", "loudest"}))
      ->capture_default_str();
  session->add_option("-o,--output", in.output, "Output folder (grip_model.json, tables, report.md)")->required();

  CLI::App* cohort = app.add_subcommand("cohort", "Pool participants' calibrations (msk-emg session folders): cohort grip model with outlier "
                                                  "participants, exercise RMSE, FDP-vs-EDC ANOVA, Table 5.4, fatigue ANOVA");
  cohort->add_option("--sessions", in.sessions, "Folders msk-emg session wrote, one per participant")->required()->expected(1, 10000);
  cohort->add_option("--outlier-sd", in.outlier_sd, "Outlier participants: RMSE above the others' mean by this many SDs")->capture_default_str();
  cohort->add_option("-o,--output", in.output, "Output folder (cohort.json, cohort_statistics.csv, cohort_report.md)")->required();

  return tool.Run(argc, argv, [&]() {
    std::string summary;
    if (session->parsed()) {
      const int code = msk_emg::RunSession(in, summary);
      if (code == 0) tool.Info(summary);
      else tool.Warn(summary);
      return code == 0 ? cli::kExitOk : cli::kExitFailure;
    }
    if (cohort->parsed()) {
      tool.Info(msk_emg::RunCohort(in));
      return cli::kExitOk;
    }
    if (butter->parsed()) summary = msk_emg::RunButter(in);
    else if (process->parsed()) summary = msk_emg::RunProcess(in);
    else if (fatigue->parsed()) summary = msk_emg::RunFatigue(in);
    else if (stats->parsed()) summary = msk_emg::RunStats(in);
    else if (fit->parsed()) summary = msk_emg::RunFitGrip(in);
    else summary = msk_emg::RunApplyGrip(in);
    tool.Info(summary);
    return cli::kExitOk;
  });
}
