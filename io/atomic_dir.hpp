// All-or-nothing output folders: a failed run leaves the target as it was.
#pragma once

#include <filesystem>
#include <functional>

namespace twolink::io {

/// Calls `write` on a fresh temporary folder beside `target`, then renames it into
/// place (replacing an existing `target` folder). If `write` throws, the temporary
/// folder is removed and `target` is untouched.
void write_directory_atomically(const std::filesystem::path& target,
                                const std::function<void(const std::filesystem::path&)>& write);

}  // namespace twolink::io
