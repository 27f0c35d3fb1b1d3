# libview: seeing a trial — an animated glTF 2.0 scene of the arm (bones from the model's
# meshes, muscles coloured by activation, markers), the robot (URDF meshes read with assimp),
# the handle and the hand's load, and the self-contained browser page that plays it. It reads
# what libmsk, libphri and libtrial read; nothing else depends on it (msk-view calls it).

file(GLOB VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(view ${VIEW_SOURCES})
add_library(view::view ALIAS view)
target_include_directories(view PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(view PUBLIC msk::msk phri::phri trial::trial
  PRIVATE assimp::assimp urdfdom::urdfdom_model $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:msk_warnings>)
# Where msk-view finds the bundled bone meshes and three.js when not told: the source tree's
# models/geometry (and, installed, share/msk/geometry), Debian's libjs-three.
target_compile_definitions(view PRIVATE
  VIEW_SOURCE_GEOMETRY_DIR="${PROJECT_SOURCE_DIR}/models/geometry"
  VIEW_INSTALLED_GEOMETRY_DIR="${CMAKE_INSTALL_FULL_DATADIR}/msk/geometry")
set_target_properties(view PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} OUTPUT_NAME mskview)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/geometry/ DESTINATION ${CMAKE_INSTALL_DATADIR}/msk/geometry)

include(InstallPackage)
install_package(view TARGETS view)
