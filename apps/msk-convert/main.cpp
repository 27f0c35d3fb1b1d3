// msk-convert: read OpenSim marker (.trc) and Storage/Motion (.sto/.mot) files and write them
// back in OpenSim 4 layout, converting marker units on request. The first pipeline of the
// demo and a quick check that a file parses.

#include <cstdio>
#include <iostream>

#include "cli/tool.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/io/trc_file.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-convert", "Read a .trc or .sto/.mot file and write it back in OpenSim 4 layout");
  std::string markers, coordinates, output, units;
  tool.AddMarkers(markers, false);
  tool.AddCoordinates(coordinates, false);
  tool.AddOutput(output, "Output file (.trc for --markers, .sto/.mot for --coordinates)");
  tool.app().add_option("--units", units, "Marker units of the output: mm, cm or m (default: as read)");
  tool.app().require_option(1, 3);
  return tool.Run(argc, argv, [&]() {
    if (markers.empty() == coordinates.empty())
      throw std::invalid_argument("give exactly one of --markers and --coordinates");
    cli::RefuseOverwrite(output, {markers, coordinates});
    if (!markers.empty()) {
      msk::MarkerTable m = msk::ReadTrc(markers);
      const std::string from = msk::to_string(m.units);
      if (!units.empty()) m.ConvertUnits(msk::ParseLengthUnit(units));
      msk::WriteTrc(output, m);
      std::printf("%s: %d frames x %d markers at %g Hz, %s -> %s: wrote %s\n", markers.c_str(), m.num_frames(),
                  m.num_markers(), m.data_rate, from.c_str(), msk::to_string(m.units), output.c_str());
    } else {
      if (!units.empty()) throw std::invalid_argument("--units applies to --markers only");
      const msk::Table t = msk::ReadStorage(coordinates);
      msk::WriteStorage(output, t);
      std::printf("%s: %d frames x %d columns, t = %g..%g s, inDegrees=%s: wrote %s\n", coordinates.c_str(),
                  t.num_frames(), t.num_columns(), t.num_frames() ? t.time[0] : 0.0,
                  t.num_frames() ? t.time[t.num_frames() - 1] : 0.0, t.in_degrees ? "yes" : "no", output.c_str());
    }
    return cli::kExitOk;
  });
}
