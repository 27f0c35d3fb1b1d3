# libtrial: the coupled human-arm/robot trial — its manifest, the arm model it was recorded with,
# the interaction the robot logged, the hand's load and grip, the intent inferred from it. It
# joins libmsk and libphri, which do not know each other; the tools (msk-trial, phri-sim,
# phri-mp, phri-robot) call it.

file(GLOB TRIAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(trial ${TRIAL_SOURCES})
add_library(trial::trial ALIAS trial)
target_include_directories(trial PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(trial PUBLIC msk::msk phri::phri PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:msk_warnings>)
set_target_properties(trial PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} OUTPUT_NAME msktrial)

include(InstallPackage)
install_package(trial TARGETS trial)
