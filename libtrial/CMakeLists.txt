# libtrial: the coupled human-arm/robot trial — its manifest, the arm model it was recorded with,
# the interaction the robot logged, the hand's load and grip, the intent inferred from it. It
# joins libmsk and libphri, which do not know each other; the tools (msk-trial, phri-sim,
# phri-mp, phri-robot) call it.

include(ToolkitLibrary)
toolkit_library(trial SOURCES *.cpp OUTPUT_NAME msktrial)
target_link_libraries(trial PUBLIC msk::msk phri::phri PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
