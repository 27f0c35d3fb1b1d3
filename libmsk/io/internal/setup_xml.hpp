#pragma once
// What the OpenSim setup-file readers (IK, ID, ExternalLoads) share: loading the XML with
// errors that name the file and line, finding the tool element (as the root or under
// <OpenSimDocument>), and resolving file properties against the setup file's folder.

#include <tinyxml2.h>

#include <string>

#include "io/internal/osim_xml.hpp"
#include "msk/io/ik_setup_file.hpp"

namespace msk::internal {

/// Parses `content` (read from `name`) into doc; throws ParseError with the line on bad XML.
void ParseXml(const std::string& name, const std::string& content, tinyxml2::XMLDocument& doc);
/// Reads the file at `path` into doc; `what` names the kind of file in the error if it cannot be opened.
void LoadXml(const std::string& path, const char* what, tinyxml2::XMLDocument& doc);
/// The <tag> element: the root itself or a child of the root; throws ParseError if absent.
const tinyxml2::XMLElement* FindToolElement(const tinyxml2::XMLDocument& doc, const char* tag, const std::string& name);
/// A file-valued property, trimmed, "" when empty or "Unassigned", else resolved against the
/// folder of `setup_path` unless absolute.
std::string SetupFile(const OsimXml& x, const tinyxml2::XMLElement* tool, const char* tag, const std::string& setup_path);
/// `s` without leading and trailing white space.
std::string Trim(const std::string& s);
/// The tool's <time_range>start end</time_range>: false when absent; throws ParseError (with
/// the line) unless it holds two numbers.
bool ReadTimeRange(const OsimXml& x, const tinyxml2::XMLElement* tool, double& start, double& end);

/// The marker and coordinate tasks of the <IKTaskSet> under `tool` (an IK tool or a MarkerPlacer).
std::vector<IkSetupTask> ReadIkTasks(const OsimXml& x, const tinyxml2::XMLElement* tool);

}  // namespace msk::internal
