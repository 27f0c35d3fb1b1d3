# libbase: what libmsk and libphri both need and neither owns, written once: the input error that
# names a file, line and column, and the tail probabilities of the t and F distributions. It
# includes neither library; both link it. Its modules depend one way, as declared here and
# checked at configure time (cmake/ModuleLayering.cmake, docs/architecture.md).
include(ModuleLayering)
layering_module(base core)
layering_module(base stats DEPENDS core)
layering_check(base ${CMAKE_CURRENT_SOURCE_DIR} FORBID msk phri trial view)
file(GLOB_RECURSE BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER BASE_SOURCES EXCLUDE REGEX "/include/")
add_library(base ${BASE_SOURCES})
add_library(base::base ALIAS base)
target_include_directories(base PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(base PRIVATE $<BUILD_INTERFACE:msk_warnings>)
# libmskbase.so beside libmsk, libphri, libmsktrial and libmskview.
set_target_properties(base PROPERTIES OUTPUT_NAME mskbase VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

include(InstallPackage)
install_package(base TARGETS base)
