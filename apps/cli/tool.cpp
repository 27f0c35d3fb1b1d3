#include "cli/tool.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "msk/core/error.hpp"
#include "msk/core/version.hpp"
#include "phri/core/error.hpp"

namespace cli {

Tool::Tool(std::string name, const std::string& description) : name_(std::move(name)), app_(description, name_) {
  app_.set_version_flag("--version", std::string(name_) + " (msk toolkit) " + msk::version());
  app_.add_flag("-q,--quiet", quiet_, "Print nothing but errors on stderr");
  app_.add_flag("--progress", progress_, "Show progress on stderr even when it is not a terminal");
  app_.set_help_all_flag("--help-all", "Print help with every subcommand and exit");
  app_.get_formatter()->column_width(36);
}

bool Tool::show_progress() const { return !quiet_ && (progress_ || ::isatty(STDERR_FILENO)); }

CLI::Option* Tool::AddModel(std::string& path, bool required) {
  auto* o = app_.add_option("-m,--model", path, "OpenSim model (.osim)");
  return required ? o->required() : o;
}

CLI::Option* Tool::AddOutput(std::string& path, const std::string& what, bool required) {
  auto* o = app_.add_option("-o,--output", path, what);
  return required ? o->required() : o;
}

CLI::Option* Tool::AddMarkers(std::string& path, bool required) {
  auto* o = app_.add_option("--markers", path, "Marker trajectories (.trc)");
  return required ? o->required() : o;
}

CLI::Option* Tool::AddCoordinates(std::string& path, bool required) {
  auto* o = app_.add_option("--coordinates", path, "Coordinates (.mot/.sto; inDegrees honoured)");
  return required ? o->required() : o;
}

CLI::Option* Tool::AddExternalLoads(std::string& path) {
  return app_.add_option("--external-loads", path, "OpenSim ExternalLoads setup (.xml)");
}

void Tool::Info(const std::string& message) const {
  if (!quiet_) std::cerr << name_ << ": " << message << "\n";
}

void Tool::Warn(const std::string& message) const { std::cerr << name_ << ": warning: " << message << "\n"; }

int Tool::Run(int argc, char** argv, const std::function<int()>& body) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app_.exit(e);  // prints help/version (code 0) or the usage error
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    return body();
  } catch (const msk::ParseError& e) {
    std::cerr << name_ << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const phri::ParseError& e) {
    std::cerr << name_ << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << name_ << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << name_ << ": internal error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace cli
