#pragma once
/// @file
/// A self-contained HTML page that plays a .glb in any browser with no network: three.js
/// (r111, Debian's libjs-three: three.min.js, GLTFLoader, OrbitControls) and the .glb itself
/// are inlined, so the page works opened from disk (file:// forbids fetching the .glb beside
/// it). A time slider scrubs the animation; muscles take their colour from the activation in
/// their material's extras at the current frame. `?t=0.5` opens paused at half the trial.
/// When the first frame is drawn the page writes into <div id="status"> the count of
/// non-background pixels it read back and the script errors seen, for headless checks.

#include <string>

namespace view {

/// The folder holding Debian's three.js (three.min.js and examples/js/…); "" if none found.
/// Looks at $MSK_THREE_DIR, then /usr/share/javascript/three.
std::string FindThreeJs();

/// Writes `html_path` atomically. Throws msk::ParseError naming a missing three.js file or
/// the unreadable .glb.
void WriteViewerPage(const std::string& glb_path, const std::string& html_path, const std::string& three_dir, const std::string& title);

}  // namespace view
