// msk-view: a trial as one animated glTF 2.0 file (.glb) and, with --html, a self-contained
// page that plays it in any browser (libview; docs/viewer.md).

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "cli/tool.hpp"
#include "msk/core/error.hpp"
#include "view/trial_export.hpp"
#include "view/viewer_page.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-view", "An animated glTF 2.0 (.glb) of a motion: bones, muscles coloured by activation, markers, loads and the robot");
  view::ExportInputs in;
  std::string output, html, trial, analysis, three_dir;
  std::vector<double> placement;
  auto& app = tool.app();
  tool.AddModel(in.model, false);
  tool.AddCoordinates(in.coordinates, false);
  tool.AddMarkers(in.markers, false);
  tool.AddExternalLoads(in.external_loads);
  tool.AddOutput(output, "Animated scene (.glb)");
  app.add_option("--activations", in.activations, "Muscle activations (.sto, columns by muscle name; msk-so's StaticOptimization_activation.sto)");
  app.add_option("--robot", in.robot, "Robot description (.urdf); its meshes are found from package:// names beside it");
  app.add_option("--robot-joints", in.robot_joints, "Robot joint angles (.sto, columns by joint name)");
  app.add_option("--robot-in-ground", placement, "The robot's root frame in the model's ground: x y z (m) roll pitch yaw (rad)")->expected(6);
  app.add_option("--handle", in.handle, "Handle description (.json) drawn on the robot's tip link");
  app.add_option("--tip-link", in.tip_link, "The robot link the handle is on")->capture_default_str();
  app.add_option("--trial", trial, "A coupled trial's manifest (trial.json): model, markers, robot, handle and placement from it");
  app.add_option("--analysis", analysis, "msk-trial's output folder for --trial: ik.mot, activations and hand load from it");
  app.add_option("--geometry", in.geometry_dirs, "Folder(s) to look for the model's mesh files in (after the model's own folder and Geometry/)");
  app.add_option("--rate", in.rate, "Resample to this many frames per second (default: the motion's frames)")->check(CLI::PositiveNumber);
  app.add_option("--html", html, "Also write a self-contained page (three.js inlined) that plays the .glb");
  app.add_option("--three-dir", three_dir, "Folder of three.js r111 (three.min.js, examples/js/…); default: $MSK_THREE_DIR, then Debian's libjs-three");
  app.add_option("--muscle-radius", in.scene.muscle_radius, "Radius of the muscle tubes (m)")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--newtons-per-metre", in.scene.newtons_per_metre, "Load arrow length scale (N per m; default: the largest load drawn 0.25 m long)")
      ->check(CLI::PositiveNumber);
  return tool.Run(argc, argv, [&]() {
    if (!trial.empty()) {
      if (analysis.empty()) throw std::invalid_argument("--trial needs --analysis (msk-trial's output folder)");
      view::ExportInputs from = view::InputsFromTrial(trial, analysis);
      // Flags given alongside --trial override what the trial names.
      auto keep = [](std::string& mine, const std::string& theirs) { if (mine.empty()) mine = theirs; };
      keep(in.model, from.model);
      keep(in.coordinates, from.coordinates);
      keep(in.activations, from.activations);
      keep(in.markers, from.markers);
      keep(in.external_loads, from.external_loads);
      keep(in.robot, from.robot);
      keep(in.robot_joints, from.robot_joints);
      keep(in.handle, from.handle);
      if (placement.empty()) in.robot_in_ground = from.robot_in_ground;
      in.tip_link = from.tip_link;
    }
    if (in.model.empty() || in.coordinates.empty()) throw std::invalid_argument("give --model and --coordinates, or --trial and --analysis");
    if (!placement.empty()) std::copy(placement.begin(), placement.end(), in.robot_in_ground.begin());
    if (!in.robot_joints.empty() && in.robot.empty()) throw std::invalid_argument("--robot-joints needs --robot");
    if (!html.empty() && three_dir.empty()) {
      three_dir = view::FindThreeJs();
      if (three_dir.empty()) throw msk::ParseError("/usr/share/javascript/three", "three.js not found for --html: install Debian's libjs-three or give --three-dir");
    }
    cli::RefuseOverwrite(output, {in.model, in.coordinates, in.activations, in.markers, in.robot, in.robot_joints});
    cli::RefuseOverwrite(html, {in.model, in.coordinates, output});
    for (const std::string& f : {output, html})  // the folders of the outputs, as the other tools make theirs
      if (!f.empty() && std::filesystem::path(f).has_parent_path()) std::filesystem::create_directories(std::filesystem::path(f).parent_path());
    const auto start = std::chrono::steady_clock::now();
    const view::ExportReport r = view::ExportTrial(in, output);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const std::string& line : r.notes.lines) tool.Warn(line);
    tool.Info("wrote " + output + ": " + std::to_string(r.frames) + " frames (" + std::to_string(r.duration).substr(0, 5) + " s), " +
              std::to_string(r.nodes) + " nodes, " + std::to_string(r.tracks) + " animation channels, " + std::to_string(r.notes.meshes_drawn) +
              " meshes drawn, " + std::to_string(r.notes.meshes_missing) + " missing; " + std::to_string(r.glb.bytes / 1024) + " KiB in " +
              std::to_string(seconds).substr(0, 5) + " s");
    if (!html.empty()) {
      view::WriteViewerPage(output, html, three_dir, "msk-view: " + in.coordinates);
      tool.Info("wrote " + html);
    }
    return cli::kExitOk;
  });
}
