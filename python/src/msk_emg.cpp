// EMG processing, its statistics and the grip-strength model (thesis ch. 5) on NumPy vectors.

#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "msk/emg/grip_cohort.hpp"
#include "msk/io/grip_session_file.hpp"
#include "msk_bindings.hpp"
#include "msk/emg/butterworth.hpp"
#include "msk/emg/envelope.hpp"
#include "msk/emg/fft.hpp"
#include "msk/emg/normalisation.hpp"
#include "msk/emg/grip_model.hpp"
#include "msk/emg/linear_filter.hpp"
#include "msk/emg/spectrum.hpp"
#include "msk/emg/statistics.hpp"
#include "msk/io/grip_model_file.hpp"

namespace bindings {
namespace {

// Samples from three equal-length vectors (participant ids, normalised FDP activation, normalised force).
std::vector<msk::GripSample> Samples(const Eigen::VectorXi& participant, const Eigen::VectorXd& activation, const Eigen::VectorXd& force) {
  if (participant.size() != activation.size() || activation.size() != force.size())
    throw std::invalid_argument("participant, activation and force must have the same length");
  std::vector<msk::GripSample> s(static_cast<size_t>(force.size()));
  for (Eigen::Index i = 0; i < force.size(); ++i) s[static_cast<size_t>(i)] = {participant[i], activation[i], force[i]};
  return s;
}

py::list Errors(const std::vector<msk::ParticipantError>& errors) {
  py::list out;
  for (const auto& e : errors) out.append(py::dict(py::arg("participant") = e.participant, py::arg("samples") = e.samples, py::arg("rmse") = e.rmse));
  return out;
}

}  // namespace

void BindEmg(py::module_& m) {
  m.def("rectify", &msk::Rectify, py::arg("x"), "|x|");
  m.def(
      "linear_envelope", [](const Eigen::VectorXd& x, double fs, int order, double cutoff_hz) { return msk::LinearEnvelope(x, fs, {order, cutoff_hz}); },
      py::arg("x"), py::arg("fs"), py::arg("order") = 4, py::arg("cutoff_hz") = 4.0,
      "The linear envelope: a zero-phase Butterworth low-pass (order, cutoff) of the rectified signal sampled at fs Hz.");
  m.def(
      "trim_ends",
      [](int num_samples, double fs, double seconds) {
        const msk::SampleRange r = msk::TrimEnds(num_samples, fs, seconds);
        return py::make_tuple(r.first, r.count);
      },
      py::arg("num_samples"), py::arg("fs"), py::arg("seconds"), "(first, count): the samples left after dropping `seconds` at both ends.");
  m.def(
      "sliding_rms",
      [](const Eigen::VectorXd& x, int window, int hop) {
        const msk::RmsWindows r = msk::SlidingRms(x, window, hop);
        return py::make_tuple(r.start, r.rms);
      },
      py::arg("x"), py::arg("window"), py::arg("hop"), "(first sample of each window, its RMS) over windows of `window` samples every `hop`.");
  m.def(
      "intensity_range",
      [](const std::vector<std::tuple<Eigen::VectorXd, Eigen::VectorXd, Eigen::VectorXd>>& trials, double rest_from, double rest_to) {
        std::vector<msk::RmsTrace> traces;
        for (const auto& [start, end, rms] : trials) traces.push_back({start, end, rms});
        const msk::IntensityRange r = msk::IntensityRangeOf(traces, rest_from, rest_to);
        return py::make_tuple(r.min, r.max);
      },
      py::arg("trials"), py::arg("rest_from") = 0.5, py::arg("rest_to") = 3.0,
      "msk-emg process's range normalisation: (min, max) over a participant's trials, each (window start s, window end s, RMS); "
      "the minimum from the relaxed hold [rest_from, rest_to], the maximum over everything. Normalise as (x − min)/(max − min).");
  m.def("real_dft", &msk::RealDft, py::arg("x"), "The DFT of a real signal, bins 0…n/2 (numpy.fft.rfft's).");
  m.def("real_dft_frequencies", &msk::RealDftFrequencies, py::arg("n"), py::arg("fs"), "Their frequencies, Hz (numpy.fft.rfftfreq's).");
  m.def("gaussian_smooth", &msk::GaussianSmooth, py::arg("x"), py::arg("sigma"), py::arg("truncate") = 4.0,
        "scipy.ndimage.gaussian_filter1d's smoothing (sigma in samples, reflected ends).");
  m.def("windowed_gaussian_smooth", &msk::WindowedGaussianSmooth, py::arg("x"), py::arg("window"), "MATLAB smoothdata(…, 'gaussian', window)'s.");
  m.def("mean_frequency", &msk::MeanFrequency, py::arg("f"), py::arg("S"), "Σ f S / Σ S of a spectrum.");
  m.def("peak_frequency", &msk::PeakFrequency, py::arg("f"), py::arg("S"), "The frequency of a spectrum's maximum.");
  m.def(
      "split_evenly",
      [](int n, int parts) {
        const msk::Split s = msk::SplitEvenly(n, parts);
        return py::make_tuple(s.start, s.length);
      },
      py::arg("n"), py::arg("parts"), "msk-emg fatigue's parts of a trial: (start, length) of `parts` near-equal runs of n samples.");
  m.def(
      "butterworth",
      [](int order, const std::string& band, double fs, double cutoff_low, double cutoff_high) {
        const msk::TransferFunction tf = msk::DesignButterworth(order, msk::ParseFilterBand(band), fs, cutoff_low, cutoff_high);
        return py::make_tuple(tf.b, tf.a);
      },
      py::arg("order"), py::arg("band"), py::arg("fs"), py::arg("cutoff_low"), py::arg("cutoff_high") = 0.0,
      "Butterworth design (b, a) as scipy.signal.butter(order, ..., fs=fs) gives it.");
  m.def(
      "filtfilt", [](const Eigen::VectorXd& b, const Eigen::VectorXd& a, const Eigen::VectorXd& x, int pad) { return msk::FiltFilt({b, a}, x, pad); },
      py::arg("b"), py::arg("a"), py::arg("x"), py::arg("pad") = -1, "Zero-phase filtering with odd padding (scipy.signal.filtfilt's default).");
  m.def(
      "welch_psd",
      [](const Eigen::VectorXd& x, double fs, int segment_length, int overlap) {
        const msk::PowerSpectrum s = msk::WelchPsd(x, fs, {segment_length, overlap});
        return py::make_tuple(s.frequency, s.density);
      },
      py::arg("x"), py::arg("fs"), py::arg("segment_length") = 256, py::arg("overlap") = 128, "Welch's power spectral density: (frequency Hz, density).");
  m.def(
      "pearson", [](const Eigen::VectorXd& x, const Eigen::VectorXd& y) { const auto c = msk::Pearson(x, y); return py::make_tuple(c.r, c.p); },
      py::arg("x"), py::arg("y"), "Pearson's r and its two-sided p.");
  m.def(
      "spearman", [](const Eigen::VectorXd& x, const Eigen::VectorXd& y) { const auto c = msk::Spearman(x, y); return py::make_tuple(c.r, c.p); },
      py::arg("x"), py::arg("y"), "Spearman's ρ and its two-sided p.");
  m.def(
      "one_way_anova",
      [](const std::vector<Eigen::VectorXd>& groups) {
        const msk::Anova a = msk::OneWayAnova(groups);
        return py::dict(py::arg("F") = a.F, py::arg("p") = a.p, py::arg("df_between") = a.df_between, py::arg("df_within") = a.df_within);
      },
      py::arg("groups"), "One-way ANOVA of two or more groups.");

  py::class_<msk::GripModel>(m, "GripModel", "Woods–Bigland-Ritchie two-slope grip model: normalised force from normalised FDP activation.")
      .def(py::init([](double knee_force, double knee_activation, double slope_low, double slope_high) {
             msk::GripModel g;
             g.knee_force = knee_force;
             g.knee_activation = knee_activation;
             g.slope_low = slope_low;
             g.slope_high = slope_high;
             return g;
           }),
           py::arg("knee_force") = 0.3, py::arg("knee_activation") = 0.5, py::arg("slope_low") = 1.0, py::arg("slope_high") = 1.0)
      .def_readwrite("knee_force", &msk::GripModel::knee_force)
      .def_readwrite("knee_activation", &msk::GripModel::knee_activation)
      .def_readwrite("slope_low", &msk::GripModel::slope_low)
      .def_readwrite("slope_high", &msk::GripModel::slope_high)
      .def("force", &msk::GripModel::Force, py::arg("activation"))
      .def("activation", &msk::GripModel::Activation, py::arg("force"), "The inverse, clamped to [0, 1].");
  m.def("read_grip_model", &msk::ReadGripModel, py::arg("path"), "Reads a grip model (JSON, as msk-emg fit-grip writes it).");
  m.def(
      "fit_grip_model",
      [](const Eigen::VectorXi& participant, const Eigen::VectorXd& activation, const Eigen::VectorXd& force, double knee_force, double outlier_sd,
         bool remove_outliers) {
        msk::GripFitOptions o;
        o.knee_force = knee_force;
        o.outlier_sd = outlier_sd;
        o.remove_outliers = remove_outliers;
        const msk::GripFit fit = msk::FitGripModel(Samples(participant, activation, force), o);
        return py::dict(py::arg("model") = fit.model, py::arg("rmse") = fit.rmse, py::arg("participants") = Errors(fit.participants),
                        py::arg("outliers") = fit.outliers, py::arg("mean_rmse") = fit.mean_rmse, py::arg("sd_rmse") = fit.sd_rmse);
      },
      py::arg("participant"), py::arg("activation"), py::arg("force"), py::arg("knee_force") = 0.3, py::arg("outlier_sd") = 3.0,
      py::arg("remove_outliers") = true, "Fits the grip model (msk-emg fit-grip) with outlier rejection of participants.");
  m.def(
      "grip_errors",
      [](const msk::GripModel& g, const Eigen::VectorXi& participant, const Eigen::VectorXd& activation, const Eigen::VectorXd& force) {
        return Errors(msk::GripErrors(g, Samples(participant, activation, force)));
      },
      py::arg("model"), py::arg("participant"), py::arg("activation"), py::arg("force"), "RMSE of the model per participant.");
  m.def(
      "calibrate_grip",
      [](const std::string& manifest, const std::string& output, double outlier_sd, const std::string& range_top) {
        if (range_top != "hold" && range_top != "loudest") throw std::invalid_argument("range_top must be 'hold' or 'loudest', not '" + range_top + "'");
        msk::GripCalibrationOptions o;
        o.fit.outlier_sd = outlier_sd;
        o.range_top = range_top == "loudest" ? msk::RangeTop::kLoudestWindow : msk::RangeTop::kStrongestHold;
        msk::GripSession session;
        msk::GripCalibration c;
        {
          py::gil_scoped_release release;
          session = msk::ReadGripSession(manifest);
          c = msk::CalibrateGrip(session, o);
          if (!output.empty()) {
            std::filesystem::create_directories(output);
            msk::StagedOutputs out;
            msk::StageGripCalibration(out, output, session, c, o);
            out.Commit();
          }
        }
        py::list trials;
        for (const auto& t : c.trials)
          trials.append(py::dict(py::arg("name") = t.name, py::arg("kind") = msk::ToString(t.kind), py::arg("level") = t.level, py::arg("used") = t.used,
                                 py::arg("outlier") = t.outlier, py::arg("problem") = t.problem, py::arg("rmse") = t.rmse, py::arg("peak_fdp") = t.peak_fdp,
                                 py::arg("peak_force_N") = t.peak_force_newton));
        auto range = [](const msk::IntensityRange& r) { return py::make_tuple(r.min, r.max); };
        return py::dict(py::arg("participant") = c.participant, py::arg("model") = c.fit.model, py::arg("fdp_range") = range(c.fdp),
                        py::arg("edc_range") = range(c.edc), py::arg("force_range") = range(c.force), py::arg("trials") = trials,
                        py::arg("outliers") = c.fit.outliers, py::arg("fit_rmse") = c.fit.mean_rmse, py::arg("validation_rmse") = c.validation_rmse,
                        py::arg("validation_sd") = c.validation_sd, py::arg("fdp_vs_edc_p") = c.peaks.fdp_vs_edc.p,
                        py::arg("fatigue_welch_p") = py::make_tuple(c.fatigue.welch[0].p, c.fatigue.welch[1].p),
                        py::arg("fatigue_fft_p") = py::make_tuple(c.fatigue.fft[0].p, c.fatigue.fft[1].p), py::arg("warnings") = c.warnings);
      },
      py::arg("manifest"), py::arg("output") = "", py::arg("outlier_sd") = 3.0, py::arg("range_top") = "hold",
      "msk-emg session: a grip calibration session (session.json) end to end; writes what the tool writes into `output` when given. "
      "Trials that cannot be used are listed with their problem, not raised.");
  m.def(
      "pool_grip_calibrations",
      [](const std::vector<std::string>& sessions, const std::string& output, double outlier_sd) {
        msk::GripCohort c;
        {
          py::gil_scoped_release release;
          std::vector<msk::GripCalibration> members;
          for (const std::string& dir : sessions) members.push_back(msk::ReadGripCalibrationFolder(dir));
          msk::GripFitOptions fit;
          fit.outlier_sd = outlier_sd;
          c = msk::PoolGripCalibrations(members, fit);
          if (!output.empty()) {
            std::filesystem::create_directories(output);
            msk::StagedOutputs out;
            msk::StageGripCohort(out, output, c);
            out.Commit();
          }
        }
        return py::dict(py::arg("participants") = c.participants, py::arg("model") = c.fit.model, py::arg("outliers") = c.fit.outliers,
                        py::arg("validation_rmse") = c.validation_rmse, py::arg("validation_sd") = c.validation_sd,
                        py::arg("fdp_vs_edc_p") = c.peaks.fdp_vs_edc.p, py::arg("fatigue_welch_p") = py::make_tuple(c.fatigue.welch[0].p, c.fatigue.welch[1].p),
                        py::arg("fatigue_df_within") = c.fatigue.welch[0].df_within);
      },
      py::arg("sessions"), py::arg("output") = "", py::arg("outlier_sd") = 3.0,
      "msk-emg cohort: the participants' calibrations (folders calibrate_grip wrote) pooled: cohort grip model, exercise RMSE, "
      "FDP-vs-EDC ANOVA, Table 5.4 and the fatigue ANOVA; writes what the tool writes into `output` when given.");
}

}  // namespace bindings
