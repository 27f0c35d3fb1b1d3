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

file(GLOB_RECURSE MSK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER MSK_SOURCES EXCLUDE REGEX "/include/")
add_library(msk ${MSK_SOURCES})
add_library(msk::msk ALIAS msk)
target_include_directories(msk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(msk PUBLIC base Eigen3::Eigen PRIVATE tinyxml2::tinyxml2 PkgConfig::IPOPT ZLIB::ZLIB $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
  $<BUILD_INTERFACE:msk_warnings>)
target_compile_definitions(msk PUBLIC MSK_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(msk PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

include(InstallPackage)
install_package(msk TARGETS msk)
