// msk-emg's subcommands and their flags, bound to msk_emg::Inputs.
#include "commands.hpp"

namespace msk_emg {

Commands AddCommands(CLI::App& app, Inputs& in) {
  Commands c;
  app.require_subcommand(1);
  auto add_emg = [&](CLI::App* s, std::vector<std::string>& emg, std::vector<std::string>& channels) {
    s->add_option("--emg", emg, "Raw sEMG (CSV with a t or time column, or .sto/.mot); several files are one participant's trials")
        ->required()
        ->expected(1, 1000);
    s->add_option("--channels", channels, "Channels to use (default: all)")->delimiter(',');
  };
  c.butter = app.add_subcommand("butter", "Butterworth filter coefficients (CSV: index, b, a)");
  c.butter->add_option("--order", in.order, "Filter order")->capture_default_str();
  c.butter->add_option("--band", in.band, "low, high, bandpass or bandstop")->capture_default_str();
  c.butter->add_option("--cutoff", in.cutoff, "Cutoff (or lower band edge), Hz")->capture_default_str();
  c.butter->add_option("--cutoff-high", in.cutoff_high, "Upper band edge, Hz (bandpass, bandstop)");
  c.butter->add_option("--fs", in.fs, "Sampling rate, Hz")->capture_default_str();
  c.butter->add_option("-o,--output", in.output, "Output CSV")->required();

  c.process = app.add_subcommand("process", "Rectify, envelope (zero-phase low-pass), trim, sliding RMS and range normalisation");
  msk::EmgProcessOptions& po = in.process;
  add_emg(c.process, po.emg, po.channels);
  c.process->add_option("--order", po.order, "Envelope low-pass order")->capture_default_str();
  c.process->add_option("--lowpass", po.cutoff, "Envelope low-pass cutoff, Hz")->capture_default_str();
  c.process->add_option("--trim", po.trim, "Seconds dropped at each end of the trimmed envelope")->capture_default_str();
  c.process->add_option("--rms-window", po.rms_window, "RMS window, s")->capture_default_str();
  c.process->add_option("--rms-hop", po.rms_hop, "RMS window spacing, s")->capture_default_str();
  c.process->add_option("--rest", po.rest_from, "Start of the relaxed hold used for the minimum, s")->capture_default_str();
  c.process->add_option("--rest-end", po.rest_to, "End of the relaxed hold, s")->capture_default_str();
  c.process->add_option("-o,--output", po.output, "Output folder")->required();

  c.fatigue = app.add_subcommand("fatigue", "Welch PSD and FFT per part of each trial, mean/peak frequency, ANOVA first vs last");
  msk::EmgFatigueOptions& fo = in.fatigue;
  add_emg(c.fatigue, fo.emg, fo.channels);
  c.fatigue->add_option("--segment", fo.segment, "Welch segment length, samples")->capture_default_str();
  c.fatigue->add_option("--overlap", fo.overlap, "Welch overlap, samples")->capture_default_str();
  c.fatigue->add_option("--parts", fo.parts, "Parts per trial")->capture_default_str();
  c.fatigue->add_option("--smooth-sigma", fo.smooth_sigma, "Gaussian smoothing sigma, bins")->capture_default_str();
  c.fatigue->add_option("--smooth-window", fo.smooth_window, "MATLAB-style Gaussian window, bins")->capture_default_str();
  c.fatigue->add_option("-o,--output", fo.output, "Output folder")->required();

  c.stats = app.add_subcommand("stats", "One-way ANOVA and Pearson/Spearman correlations over CSV columns");
  c.stats->add_option("--input", in.input, "Numeric CSV")->required();
  c.stats->add_option("--anova", in.anova, "Columns that are the groups")->delimiter(',');
  c.stats->add_option("--correlate", in.correlate, "Column pairs x:y")->delimiter(',');
  c.stats->add_option("-o,--output", in.output, "Output CSV (test, quantity, value)")->required();

  c.fit = app.add_subcommand("fit-grip", "Fit the two-element grip model on isometric samples, validate on exercise samples");
  c.fit->add_option("--samples", in.samples, "CSV: participant, kind (0 isometric, 1 exercise), activation, force (normalised)")->required();
  c.fit->add_option("--knee-force", in.knee_force, "Normalised force where slow fibres saturate")->capture_default_str();
  c.fit->add_option("--outlier-sd", in.outlier_sd, "Outlier rule: RMSE above the others' mean by this many SDs")->capture_default_str();
  c.fit->add_option("-o,--output", in.output, "Grip model (.json)")->required();

  c.apply = app.add_subcommand("apply-grip", "Grip force trace -> FDP/EDC activation .sto for msk-so --fix-activations");
  msk::GripApplyOptions& ao = in.apply;
  c.apply->add_option("--model", ao.model, "Grip model from fit-grip (.json)")->required();
  c.apply->add_option("--force", ao.force, "Grip force (CSV or .sto: time + one force column, N)")->required();
  c.apply->add_option("--channels", ao.channels, "The force column, if the file has several")->delimiter(',');
  c.apply->add_option("--force-range", ao.force_range, "The participant's min and max grip force, N")->expected(2)->required();
  c.apply->add_option("--muscles", ao.muscles, "Muscles that receive the activation")->delimiter(',')->capture_default_str();
  c.apply->add_option("-o,--output", ao.output, "Activation .sto")->required();

  c.session = app.add_subcommand("session", "A grip calibration session end to end: envelopes, normalisation, the grip model with outlier "
                                                    "trials, validation, FDP-vs-EDC statistics and fatigue (thesis §5.3.4–5.5.1)");
  c.session->add_option("--manifest", in.manifest, "session.json (phri-sim grip-session writes one; docs/grip_study.md)")->required();
  c.session->add_option("--outlier-sd", in.outlier_sd, "Outlier trials: log RMSE above the others' mean by this many SDs")->capture_default_str();
  c.session->add_option("--range-top", in.range_top,
                      "Top of the normalisation range: hold (the strongest trial's hold median) or loudest (the loudest window, as the thesis; "
                      "biased high)")
      ->check(CLI::IsMember({"hold", "loudest"}))
      ->capture_default_str();
  c.session->add_option("-o,--output", in.output, "Output folder (grip_model.json, tables, report.md)")->required();

  c.cohort = app.add_subcommand("cohort", "Pool participants' calibrations (msk-emg session folders): cohort grip model with outlier "
                                                  "participants, exercise RMSE, FDP-vs-EDC ANOVA, Table 5.4, fatigue ANOVA");
  c.cohort->add_option("--sessions", in.sessions, "Folders msk-emg session wrote, one per participant")->required()->expected(1, 10000);
  c.cohort->add_option("--outlier-sd", in.outlier_sd, "Outlier participants: RMSE above the others' mean by this many SDs")->capture_default_str();
  c.cohort->add_option("-o,--output", in.output, "Output folder (cohort.json, cohort_statistics.csv, cohort_report.md)")->required();
  return c;
}

}  // namespace msk_emg
