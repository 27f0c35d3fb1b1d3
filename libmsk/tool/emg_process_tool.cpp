// msk-emg process (msk/tool/emg_tools.hpp).

#include <cmath>
#include <filesystem>

#include "msk/tool/emg_tools.hpp"
#include "msk/core/error.hpp"
#include "msk/emg/envelope.hpp"
#include "msk/emg/normalisation.hpp"
#include <sstream>
#include "msk/io/emg_recording_file.hpp"

namespace msk {
namespace {

void Stage(ToolRun& run, const std::string& path, const CsvTable& t) {
  std::ostringstream o;
  WriteCsv(o, t);
  run.outputs.emplace_back(path, o.str());
}

}  // namespace

ToolRun RunEmgProcess(const EmgProcessOptions& in) {
  ToolRun out;
  std::vector<EmgRecording> recs;
  for (const std::string& f : in.emg) recs.push_back(ReadEmgRecording(f, in.channels));
  const std::vector<std::string>& channels = recs.front().channels;
  std::vector<std::vector<RmsTrace>> traces(channels.size());
  EnvelopeSettings env;
  env.order = in.order;
  env.cutoff_hz = in.cutoff;
  for (const EmgRecording& r : recs) {
    if (r.channels != channels) throw ParseError(r.file, "has other channels than " + recs.front().file);
    const int n = static_cast<int>(r.time.size());
    const SampleRange keep = TrimEnds(n, r.fs, in.trim);
    const int window = static_cast<int>(std::lround(in.rms_window * r.fs)), hop = static_cast<int>(std::lround(in.rms_hop * r.fs));
    std::vector<std::string> labels{"t"};
    std::vector<Eigen::VectorXd> rect{r.time}, envelope{r.time};
    std::vector<Eigen::VectorXd> trimmed{Eigen::VectorXd::LinSpaced(keep.count, keep.first, keep.first + keep.count - 1),
                                         r.time.segment(keep.first, keep.count)};
    std::vector<std::string> rms_labels{"window", "start_sample", "stop_sample_exclusive", "t_start_s", "t_end_s", "t_center_s"};
    std::vector<Eigen::VectorXd> rms_cols;
    for (size_t c = 0; c < channels.size(); ++c) {
      const Eigen::VectorXd x = r.values.col(static_cast<Eigen::Index>(c));
      labels.push_back(channels[c]);
      rect.push_back(Rectify(x));
      try {
        envelope.push_back(LinearEnvelope(x, r.fs, env));
      } catch (const std::invalid_argument& e) {
        throw ParseError(r.file, std::string("channel ") + channels[c] + ": " + e.what());
      }
      trimmed.push_back(envelope.back().segment(keep.first, keep.count));
      const RmsWindows w = SlidingRms(x, window, hop);
      if (rms_cols.empty()) {
        const Eigen::VectorXd start = w.start.cast<double>();
        rms_cols = {Eigen::VectorXd::LinSpaced(w.rms.size(), 0, static_cast<double>(w.rms.size() - 1)), start,
                    (start.array() + window).matrix(), start / r.fs, (start.array() + window).matrix() / r.fs,
                    (start.array() + window / 2.0).matrix() / r.fs};
      }
      rms_labels.push_back("rms_" + channels[c]);
      rms_cols.push_back(w.rms);
      // Window times as the rest interval sees them: first sample to one past the last.
      traces[c].push_back({rms_cols[3], rms_cols[4], w.rms});
    }
    std::vector<std::string> trimmed_labels{"sample"};
    trimmed_labels.insert(trimmed_labels.end(), labels.begin(), labels.end());
    Stage(out, StemPath(in.output, r.stem, "_rectified.csv"), CsvColumns(labels, rect));
    Stage(out, StemPath(in.output, r.stem, "_envelope.csv"), CsvColumns(labels, envelope));
    Stage(out, StemPath(in.output, r.stem, "_envelope_trimmed.csv"), CsvColumns(trimmed_labels, trimmed));
    Stage(out, StemPath(in.output, r.stem, "_rms.csv"), CsvColumns(rms_labels, rms_cols));
  }
  // Range normalisation over this participant's trials (thesis §5.3.4).
  Eigen::VectorXd lo(channels.size()), hi(channels.size());
  for (size_t c = 0; c < channels.size(); ++c) {
    const IntensityRange range = IntensityRangeOf(traces[c], in.rest_from, in.rest_to);
    lo[static_cast<Eigen::Index>(c)] = range.min;
    hi[static_cast<Eigen::Index>(c)] = range.max;
  }
  for (size_t k = 0; k < recs.size(); ++k) {
    std::vector<std::string> labels{"t_center_s"};
    std::vector<Eigen::VectorXd> cols{(traces[0][k].start + traces[0][k].end) / 2};
    for (size_t c = 0; c < channels.size(); ++c) {
      labels.push_back(channels[c]);
      const auto i = static_cast<Eigen::Index>(c);
      cols.push_back(((traces[c][k].rms.array() - lo[i]) / (hi[i] - lo[i])).matrix());
    }
    Stage(out, StemPath(in.output, recs[k].stem, "_rms_normalised.csv"), CsvColumns(labels, cols));
  }
  CsvTable ranges = CsvColumns({"channel_index", "rest_min_rms", "max_rms"},
                                 {Eigen::VectorXd::LinSpaced(lo.size(), 0, static_cast<double>(lo.size() - 1)), lo, hi});
  Stage(out, (std::filesystem::path(in.output) / "normalisation_ranges.csv").string(), ranges);
  std::string names;
  for (size_t c = 0; c < channels.size(); ++c) names += (c ? ", " : "") + std::to_string(c) + "=" + channels[c];
  out.summary = std::to_string(recs.size()) + " trial(s) at " + std::to_string(recs.front().fs) + " Hz, channels " + names + ": " +
                std::to_string(out.outputs.size()) + " files in " + in.output;
  return out;
}

}  // namespace msk
