// All-or-nothing output folders: a failed or killed run leaves the target as it
// was; and the whole-file reads and writes the folders' files are made of.
#pragma once

#include <twolink/io/limits.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace twolink::io {

/// An output that cannot be written once writing began: a full disk (ENOSPC,
/// EDQUOT), a file larger than `ulimit -f` allows (EFBIG), an I/O error, a
/// permission lost on the way. The message names the file and the reason. The CLI
/// exits with code 1 for it; a folder refused before any work is InputError (2).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Written into every folder twolink writes: such a folder may be replaced.
inline constexpr const char* kPlanMarker = ".twolink-plan";
/// Held by a temporary folder while it is written: with the PID in its name, it
/// tells a stale temporary of twolink's (its process gone) from anything else.
inline constexpr const char* kTempMarker = ".twolink-tmp";

/// Throws InputError, and touches nothing, unless `target` may become an output
/// folder: its name is a folder of its own (not empty, ".", ".." or the root), it
/// is not a symbolic link, and it is missing, empty or a twolink folder (it holds
/// kPlanMarker, or a summary.json with a "twolink_version" key, or it is the
/// figures/ folder of one) holding nothing but twolink's own files
/// (foreign_entries is empty; the message names what is not); its nearest
/// existing ancestor must be a writable folder. `overwrite` replaces a non-empty
/// folder whatever it holds (a symbolic link, ".", ".." and the root stay
/// refused). Call it before planning, so a refused folder costs no work.
void check_output_folder(const std::filesystem::path& target, bool overwrite = false);

/// The entries of `dir` (relative paths, a folder with a trailing '/', sorted)
/// that no twolink command writes there (own_files.cpp): for a plan folder or the
/// paper example's, anything but the files of plan_folder.hpp, report.md, the
/// paper's plan folders, simulation/ and figures/ (whose entries must be the
/// figures' own files). Throws InputError when a folder cannot be read.
std::vector<std::string> foreign_entries(const std::filesystem::path& dir);

/// True if `dir` is a folder twolink wrote (see check_output_folder).
bool is_twolink_folder(const std::filesystem::path& dir);

/// check_output_folder(target, overwrite), then creates the missing parents and calls `write` on a
/// fresh temporary folder `TARGET.tmp-PID` beside `target`, adds kPlanMarker, and
/// swaps it into place: one renameat2(RENAME_EXCHANGE) when `target` exists (then
/// the old content, now at the temporary name, is removed), one rename when it
/// does not. A kill at any point leaves `target` either old or new, never missing.
/// Where the file system has no RENAME_EXCHANGE (EINVAL, ENOSYS), the old folder
/// is renamed aside (`TARGET.old-PID`) and the new one into place: two renames, so
/// a kill between them leaves no `target` (not atomic; the old folder survives
/// beside it). If `write` throws, the temporary folder is removed and `target` is
/// untouched. Stale temporaries of earlier twolink runs beside `target` (see
/// remove_stale_temporaries) are removed first.
void write_directory_atomically(const std::filesystem::path& target,
                                const std::function<void(const std::filesystem::path&)>& write,
                                bool overwrite = false);

/// Removes `TARGET.tmp-PID` and `TARGET.old-PID` folders beside `target` whose PID
/// is no longer alive (kill(PID, 0) fails with ESRCH) and that hold a twolink
/// marker or are twolink folders; anything else is left alone. Returns how many.
int remove_stale_temporaries(const std::filesystem::path& target);

/// Writes `text` to `file`, replacing it. Throws OutputError naming the file and the
/// reason (no space, a file-size limit, no permission, a read-only file system).
void write_text(const std::filesystem::path& file, const std::string& text);

/// The whole of `file`, at most `max_bytes` of it. Throws InputError naming the
/// file (as "`what` 'FILE'") when it is missing or unreadable ("cannot be read:
/// REASON"), a folder, not a regular file (a FIFO or a device is never opened, so
/// nothing blocks), or larger than `max_bytes` (also when it grows while read).
std::string read_text(const std::filesystem::path& file,
                      std::uintmax_t max_bytes = kMaxPlanFileBytes, std::string_view what = "file");

namespace detail {
/// The last step of write_directory_atomically: `fresh` takes the place of `target`
/// (exchanged, or with `exchange` false the two-rename fallback), the old content is
/// removed. Exposed for the tests of both ways.
void replace_folder(const std::filesystem::path& fresh, const std::filesystem::path& target,
                    bool exchange);
}  // namespace detail

}  // namespace twolink::io
