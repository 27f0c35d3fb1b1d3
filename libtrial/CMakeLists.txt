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

install(TARGETS trial EXPORT trialTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/trial DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT trialTargets NAMESPACE trial:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trial)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/trialConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/trialConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trial)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/trialConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/trialConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/trialConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trial)
