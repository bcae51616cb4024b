// viewer.html: one self-contained page per plan folder that plays the motion and
// shows every curve at the current time. The page itself (HTML, CSS, JavaScript,
// the vendored uPlot) is built from viewer/ into the library; this side only reads
// the plan folder and writes its data into the page's template.
//
// The data is one JSON object in the page (viewer/README.md lists its keys); the
// samples of trajectory.csv are columns of little-endian IEEE values in base64:
// float64 for t, phi, dphi, ddphi and the tip (y, z), from which the page shows a
// sample exactly and interpolates between samples; float32 for the curves only
// plotted (dddphi, speed, profile_speed, tau).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace twolink::io {

/// The data of the page of plan folder `dir` (JSON text, as embedded); `title`
/// names the plan in the page's header. Throws InputError naming the file and the
/// problem when `dir` is not a readable plan folder or its files disagree.
std::string viewer_data_json(const std::filesystem::path& dir, const std::string& title);

/// The name of the folder `dir` ("out" for "out/" or "a/out"): the page's default title.
std::string viewer_title(const std::filesystem::path& dir);

/// The whole page of plan folder `dir`; `title` empty: viewer_title(dir).
std::string viewer_html(const std::filesystem::path& dir, const std::string& title = "");

/// Writes the page of plan folder `dir` to `file` (default: DIR/viewer.html),
/// atomically: into a temporary file beside it, then renamed over it, so a reader
/// sees the old page or the new one. Reads and checks everything first: on any
/// error (InputError for bad input) nothing is written. Returns the file written.
std::filesystem::path write_viewer(const std::filesystem::path& dir,
                                   const std::optional<std::filesystem::path>& file = {},
                                   const std::string& title = "");

namespace detail {
/// Base64 (RFC 4648, with padding) of `bytes`.
std::string base64(std::string_view bytes);
}  // namespace detail

}  // namespace twolink::io
