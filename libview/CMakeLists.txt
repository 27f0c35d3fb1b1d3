# libview: seeing a trial — an animated glTF 2.0 scene of the arm (bones from the model's
# meshes, muscles coloured by activation, markers), the robot (URDF meshes read with assimp),
# the handle and the hand's load, and the self-contained browser page that plays it. It reads
# what libmsk, libphri and libtrial read; nothing else depends on it (msk-view calls it).

include(ToolkitLibrary)
toolkit_library(view SOURCES *.cpp OUTPUT_NAME mskview)
target_link_libraries(view PUBLIC msk::msk phri::phri trial::trial
  PRIVATE assimp::assimp urdfdom::urdfdom_model $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# Where msk-view finds the bundled bone meshes and three.js when not told: the source tree's
# models/geometry (and, installed, share/msk/geometry), Debian's libjs-three.
target_compile_definitions(view PRIVATE
  VIEW_SOURCE_GEOMETRY_DIR="${PROJECT_SOURCE_DIR}/models/geometry"
  VIEW_INSTALLED_GEOMETRY_DIR="${CMAKE_INSTALL_FULL_DATADIR}/msk/geometry")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/geometry/ DESTINATION ${CMAKE_INSTALL_DATADIR}/msk/geometry)
