# libmsk: musculoskeletal modelling. One folder per module; dependencies only go one way, as
# declared here and checked at configure time (cmake/ModuleLayering.cmake, docs/architecture.md).
include(ModuleLayering)
layering_module(msk core)
layering_module(msk model DEPENDS core)
layering_module(msk path DEPENDS model)
layering_module(msk muscle DEPENDS model)
layering_module(msk ik DEPENDS model)
layering_module(msk id DEPENDS model)
layering_module(msk emg DEPENDS core)
layering_module(msk so DEPENDS path muscle id)
layering_module(msk scale DEPENDS path ik)
layering_module(msk io DEPENDS so emg ik scale)
layering_module(msk pipeline DEPENDS so ik)
layering_module(msk tool DEPENDS io)
layering_check(msk ${CMAKE_CURRENT_SOURCE_DIR} FORBID phri)

# libmsk does not use Simbody: inverse dynamics is its own Newton-Euler (docs/inverse_dynamics.md).
# Simbody is the independent reference the tests check it against (tests/simbody_reference).

include(ToolkitLibrary)
toolkit_library(msk SOURCES */*.cpp)
target_link_libraries(msk PUBLIC base Eigen3::Eigen PRIVATE tinyxml2::tinyxml2 PkgConfig::IPOPT ZLIB::ZLIB $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_compile_definitions(msk PUBLIC MSK_VERSION_STRING="${PROJECT_VERSION}")
# The one file that includes Ipopt's headers compiles alone, not in a unity batch: their
# configuration macros stay out of the other files, and its file-local TNLP class stays file-local
# (in a batch GCC warns that InteriorPointSolver::Impl holds a type of an anonymous namespace).
set_source_files_properties(so/interior_point.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
layering_link_check(msk msk)
