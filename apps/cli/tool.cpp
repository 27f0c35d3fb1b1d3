#include "cli/tool.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "msk/core/error.hpp"
#include "msk/core/version.hpp"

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

void Tool::Warn(const std::string& message) const { std::cerr << name_ << ": warning: " << Printable(message) << "\n"; }

std::string OneLine(const std::string& message) {
  // Line breaks (third-party messages, CLI11's two-line usage errors) become "; ", and a run of
  // more than 120 characters without a space (a 2 MB number echoed from the input) is cut in
  // the middle, so that every error stays one readable line.
  std::string out;
  out.reserve(std::min<size_t>(message.size(), 4096));
  size_t word = 0;
  for (size_t i = 0; i < message.size(); ++i) {
    char c = message[i];
    if (c == '\r') continue;
    if (c == '\n') {
      while (!out.empty() && out.back() == ' ') out.pop_back();
      if (!out.empty() && i + 1 < message.size()) out += "; ";
      word = 0;
      continue;
    }
    if (c == '\t') c = ' ';
    word = c == ' ' ? 0 : word + 1;
    if (word == 60) {  // keep the first 60 and the last 60 characters of a long run
      size_t end = i;
      while (end < message.size() && message[end] != ' ' && message[end] != '\n') ++end;
      if (end - i > 61) {
        out += "…";
        i = end - 61;
        word = 0;
        continue;
      }
    }
    out += c;
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return Printable(out);
}

std::string Printable(const std::string& text) {
  // Input bytes echoed in a message (a corrupt token) may be control characters — a form feed or
  // vertical tab is a line break on a terminal — or not UTF-8 at all: both become \xNN, valid
  // UTF-8 sequences stay as they are.
  static const char* kHex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  auto escape = [&](unsigned char c) {
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 15];
  };
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7f) escape(c);
      else out += static_cast<char>(c);
      ++i;
      continue;
    }
    // The length of a UTF-8 sequence from its lead byte (RFC 3629: no overlongs, ≤ U+10FFFF).
    const size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    bool ok = n > 0 && i + n <= text.size();
    for (size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    if (ok && n == 3) {
      const unsigned char c1 = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xe0 && c1 < 0xa0) && !(c == 0xed && c1 >= 0xa0);  // overlong, surrogate
    }
    if (ok && n == 4) {
      const unsigned char c1 = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xf0 && c1 < 0x90) && !(c == 0xf4 && c1 >= 0x90);
    }
    if (ok) {
      out.append(text, i, n);
      i += n;
    } else {
      escape(c);
      ++i;
    }
  }
  return out;
}

int Tool::FramesFailed(const std::string& message) const {
  std::cerr << name_ << ": error: " << OneLine(message) << "\n";
  return kExitFailure;
}

int Tool::Run(int argc, char** argv, const std::function<int()>& body) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app_.exit(e) == 0 ? kExitOk : kExitBadInput;
  } catch (const CLI::CallForAllHelp& e) {
    return app_.exit(e) == 0 ? kExitOk : kExitBadInput;
  } catch (const CLI::CallForVersion& e) {
    return app_.exit(e) == 0 ? kExitOk : kExitBadInput;
  } catch (const CLI::ParseError& e) {
    std::cerr << name_ << ": error: " << OneLine(e.what()) << " (see --help)\n";
    return kExitBadInput;
  }
  try {
    return body();
  } catch (const msk::ParseError& e) {  // phri::ParseError too: the same type (base/core/error.hpp)
    std::cerr << name_ << ": error: " << OneLine(e.what()) << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << name_ << ": error: " << OneLine(e.what()) << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << name_ << ": internal error: " << OneLine(e.what()) << "\n";
    return kExitFailure;
  }
}

msk::ToolCallbacks Tool::callbacks() {
  msk::ToolCallbacks cb;
  cb.warn = [this](const std::string& line) { Warn(line); };
  cb.progress = [this](int done, int total) {
    if (!progress_line_) progress_line_ = std::make_unique<Progress>(show_progress(), name_, total);
    progress_line_->Update(done);
  };
  return cb;
}

int Tool::Finish(const msk::ToolRun& run, bool strict) {
  if (progress_line_) progress_line_->Finish();
  if (run.failed > 0 && strict) return FramesFailed(run.failure + " (--strict: nothing written)");
  msk::WriteToolOutputs(run);
  Info(run.summary);
  // The contract of every tool: 1 when some frame failed (the outputs say which).
  if (run.failed > 0) return FramesFailed(run.failure + " (" + run.failure_listed + ")");
  return kExitOk;
}

}  // namespace cli
