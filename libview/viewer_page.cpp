#include "view/viewer_page.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "msk/io/base64.hpp"
#include "msk/core/error.hpp"
#include "msk/io/atomic_file.hpp"

namespace view {
namespace {
namespace fs = std::filesystem;

std::string Slurp(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw msk::ParseError(path, "cannot read " + what);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A script's text made safe inside <script>: no "</script" can end it early.
std::string Inline(std::string js) {
  for (std::size_t at = js.find("</script"); at != std::string::npos; at = js.find("</script", at + 2)) js.replace(at, 2, "<\\/");
  return js;
}

std::string Escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

// The player. Written for three.js r111's non-module builds (THREE.GLTFLoader, THREE.OrbitControls).
constexpr const char* kPlayer = R"JS(
(function () {
  var status = document.getElementById('status');
  var errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message)); });
  var consoleError = console.error;
  console.error = function () { errors.push(Array.prototype.join.call(arguments, ' ')); consoleError.apply(console, arguments); };
  var params = new URLSearchParams(location.search);
  var background = 0x20242a;
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.setClearColor(background);
  document.body.insertBefore(renderer.domElement, document.body.firstChild);
  var scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 0.9));
  var sun = new THREE.DirectionalLight(0xffffff, 0.7);
  sun.position.set(1, 2, 1.5);
  scene.add(sun);
  var camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.01, 100);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  var slider = document.getElementById('t'), clock = document.getElementById('clock'), play = document.getElementById('play');
  var mixer = null, duration = 0, times = [], muscles = [], playing = !params.has('t'), last = performance.now(), now = 0;
  play.textContent = playing ? 'pause' : 'play';  // a still (?t=) starts paused

  function frameAt(t) {  // the last key at or before t
    var lo = 0, hi = times.length - 1;
    while (lo < hi) { var mid = (lo + hi + 1) >> 1; if (times[mid] <= t) lo = mid; else hi = mid - 1; }
    return lo;
  }
  function setTime(t) {
    now = Math.max(0, Math.min(duration, t));
    if (mixer) mixer.setTime(now);
    var f = frameAt(now);
    for (var i = 0; i < muscles.length; ++i) {  // blue-grey at rest to red through sqrt(a), as libview's first frame
      var a = Math.sqrt(Math.max(0, Math.min(1, muscles[i].userData.activation[f] || 0)));
      muscles[i].color.setRGB(0.35 + 0.55 * a, 0.35 - 0.25 * a, 0.55 - 0.45 * a);
    }
    slider.value = duration > 0 ? Math.round(1000 * now / duration) : 0;
    clock.textContent = now.toFixed(2) + ' / ' + duration.toFixed(2) + ' s';
  }
  function nonBlank() {  // pixels that differ from the background, on a 64 × 64 grid
    var gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight, px = new Uint8Array(4), n = 0;
    var br = (background >> 16) & 255, bg = (background >> 8) & 255, bb = background & 255;
    for (var i = 0; i < 64; ++i) for (var j = 0; j < 64; ++j) {
      gl.readPixels(Math.floor((i + 0.5) * w / 64), Math.floor((j + 0.5) * h / 64), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      if (Math.abs(px[0] - br) + Math.abs(px[1] - bg) + Math.abs(px[2] - bb) > 24) ++n;
    }
    return n;
  }
  // Frames are drawn on demand: every frame while playing, else once after a change (slider,
  // camera, resize). A paused page is idle, so a headless browser's virtual time runs ahead
  // instead of waiting out its budget while a software renderer redraws an unchanged scene.
  var scheduled = false, frames = 0;
  function wake() {
    if (!scheduled) { scheduled = true; requestAnimationFrame(loop); }
  }
  function loop(stamp) {
    scheduled = false;
    if (playing && duration > 0) setTime((now + Math.max(0, stamp - last) / 1000) % duration);
    last = stamp;
    controls.update();
    renderer.render(scene, camera);
    document.body.setAttribute('data-frames', ++frames);  // frames the loop drew (a still: one)
    if (playing) wake();
  }
  controls.addEventListener('change', wake);
  slider.addEventListener('input', function () { playing = false; play.textContent = 'play'; setTime(duration * slider.value / 1000); wake(); });
  play.addEventListener('click', function () {
    playing = !playing; play.textContent = playing ? 'pause' : 'play';
    last = performance.now();  // resume from here, not from the last frame drawn
    wake();
  });
  window.addEventListener('resize', function () {
    camera.aspect = window.innerWidth / window.innerHeight; camera.updateProjectionMatrix(); renderer.setSize(window.innerWidth, window.innerHeight);
    wake();
  });
  var text = document.getElementById('glb').textContent.replace(/\s+/g, '');
  var bytes = atob(text), data = new Uint8Array(bytes.length);
  for (var i = 0; i < bytes.length; ++i) data[i] = bytes.charCodeAt(i);
  new THREE.GLTFLoader().parse(data.buffer, '', function (gltf) {
    scene.add(gltf.scene);
    var seen = {};
    gltf.scene.traverse(function (o) {
      if (o.isMesh && o.material && o.material.userData && o.material.userData.activation && !seen[o.material.uuid]) {
        seen[o.material.uuid] = true; muscles.push(o.material);
      }
    });
    if (gltf.animations.length) {
      var clip = gltf.animations[0];
      duration = clip.duration;
      times = clip.tracks.length ? Array.prototype.slice.call(clip.tracks[0].times) : [0];
      mixer = new THREE.AnimationMixer(gltf.scene);
      mixer.clipAction(clip).play();
    }
    setTime(0);
    // Aim between the person (the arm's bones) and the whole scene, from in front, to the right
    // and above. OpenSim's ground: x forward, y up, z to the right.
    var box = new THREE.Box3().setFromObject(gltf.scene), size = box.getSize(new THREE.Vector3());
    var arm = gltf.scene.getObjectByName('arm'), focus = arm ? new THREE.Box3().setFromObject(arm) : box;
    var centre = focus.getCenter(new THREE.Vector3()).lerp(box.getCenter(new THREE.Vector3()), 0.4);
    var reach = Math.max(size.x, size.y, size.z);
    var dir = new THREE.Vector3(1.0, 0.45, 0.9).normalize();
    if (params.has('view')) { var v = params.get('view').split(',').map(Number); if (v.length === 3) dir.set(v[0], v[1], v[2]).normalize(); }
    camera.position.copy(centre).addScaledVector(dir, 1.7 * reach);
    controls.target.copy(centre);
    camera.near = reach / 100; camera.far = reach * 20; camera.updateProjectionMatrix();
    if (params.has('t')) setTime(duration * parseFloat(params.get('t')));
    controls.update();
    renderer.render(scene, camera);
    status.textContent = 'rendered nonblank=' + nonBlank() + ' muscles=' + muscles.length + ' duration=' + duration.toFixed(3) + ' errors=' + errors.length + (errors.length ? ' first=' + errors[0] : '');
    status.setAttribute('data-state', 'done');
    wake();
  }, function (e) {
    errors.push('GLTFLoader: ' + (e && e.message ? e.message : e));
    status.textContent = 'failed errors=' + errors.length + ' first=' + errors[0];
    status.setAttribute('data-state', 'failed');
  });
})();
)JS";

}  // namespace

std::string FindThreeJs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("MSK_THREE_DIR")) dirs.emplace_back(env);
  dirs.emplace_back("/usr/share/javascript/three");
  std::error_code ec;
  for (const std::string& d : dirs)
    if (fs::is_regular_file(fs::path(d) / "three.min.js", ec) && fs::is_regular_file(fs::path(d) / "examples/js/loaders/GLTFLoader.js", ec)) return d;
  return "";
}

void WriteViewerPage(const std::string& glb_path, const std::string& html_path, const std::string& three_dir, const std::string& title) {
  const fs::path three(three_dir);
  const std::string three_js = Slurp((three / "three.min.js").string(), "three.js (Debian package libjs-three)");
  const std::string loader = Slurp((three / "examples/js/loaders/GLTFLoader.js").string(), "three.js's GLTFLoader (libjs-three)");
  const std::string controls = Slurp((three / "examples/js/controls/OrbitControls.js").string(), "three.js's OrbitControls (libjs-three)");
  const std::string glb = Slurp(glb_path, "the .glb");
  const std::string encoded = msk::EncodeBase64(reinterpret_cast<const std::uint8_t*>(glb.data()), glb.size());
  msk::WriteFileAtomically(html_path, [&](std::ostream& out) {
    out << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>" << Escape(title) << "</title>\n"
        << "<style>body{margin:0;overflow:hidden;background:#20242a;font:13px sans-serif;color:#ddd}"
           "#bar{position:fixed;left:0;right:0;bottom:0;display:flex;gap:10px;align-items:center;padding:8px 12px;background:rgba(0,0,0,.45)}"
           "#t{flex:1}#status{position:fixed;top:6px;left:10px;opacity:.6}#title{position:fixed;top:24px;left:10px;opacity:.8}</style>\n"
        << "<script>" << Inline(three_js) << "</script>\n<script>" << Inline(loader) << "</script>\n<script>" << Inline(controls) << "</script>\n"
        << "</head><body>\n<div id=\"title\">" << Escape(title) << "</div><div id=\"status\" data-state=\"loading\">loading</div>\n"
        << "<div id=\"bar\"><button id=\"play\">pause</button><input id=\"t\" type=\"range\" min=\"0\" max=\"1000\" value=\"0\"><span id=\"clock\"></span></div>\n"
        << "<script id=\"glb\" type=\"application/octet-stream\">";
    for (std::size_t i = 0; i < encoded.size(); i += 120) out << encoded.substr(i, 120) << '\n';
    out << "</script>\n<script>" << kPlayer << "</script>\n</body></html>\n";
  });
}

}  // namespace view
