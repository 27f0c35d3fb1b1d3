# libbase: what libmsk and libphri both need and neither owns, written once: the input error that
# names a file, line and column; the numerics that belong to neither domain — the natural cubic
# spline, Butterworth design, causal and zero-phase filtering, the DFT and power spectra, the t and
# F tails, correlations, ANOVA and linear models; and the files both read and write — time-series
# tables as OpenSim's .sto/.mot, CSV and TRC, each output whole or not at all. It
# includes neither library; both link it. Its modules depend one way, as declared here and
# checked at configure time (cmake/ModuleLayering.cmake, docs/architecture.md).
include(ModuleLayering)
layering_module(base core)
layering_module(base numeric DEPENDS core)
layering_module(base signal DEPENDS core)
layering_module(base stats DEPENDS core)
layering_module(base io DEPENDS core)
layering_check(base ${CMAKE_CURRENT_SOURCE_DIR} FORBID msk phri trial view)
# libmskbase.so beside libmsk, libphri, libmsktrial and libmskview.
include(ToolkitLibrary)
toolkit_library(base SOURCES */*.cpp OUTPUT_NAME mskbase)
layering_link_check(base base)
target_link_libraries(base PUBLIC Eigen3::Eigen)
