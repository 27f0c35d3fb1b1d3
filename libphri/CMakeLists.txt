# libphri: robot, handle, control, movement primitives and assessment. It never includes
# libmsk and libmsk never includes it; its modules depend one way, as declared here and checked
# at configure time (cmake/ModuleLayering.cmake, docs/architecture.md).
include(ModuleLayering)
layering_module(phri core)
layering_module(phri robot DEPENDS core)
layering_module(phri control DEPENDS robot)
layering_module(phri align DEPENDS core)
layering_module(phri gauss DEPENDS core)
layering_module(phri assess DEPENDS align)
layering_module(phri handle DEPENDS robot assess)
layering_module(phri mp DEPENDS robot gauss assess)
layering_module(phri io DEPENDS handle mp control)
layering_check(phri ${CMAKE_CURRENT_SOURCE_DIR} FORBID msk)
include(ToolkitLibrary)
toolkit_library(phri SOURCES */*.cpp)
layering_link_check(phri phri)
target_link_libraries(phri PUBLIC base Eigen3::Eigen PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2 console_bridge nlohmann_json::nlohmann_json)
target_compile_definitions(phri PUBLIC PHRI_VERSION_STRING="${PROJECT_VERSION}")
