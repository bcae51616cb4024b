#include <twolink/io/atomic_dir.hpp>

#include <twolink/types.hpp>
#include <twolink/version.hpp>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <csignal>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace twolink::io {

namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// A target refused before any work is invalid input (exit code 2): the user names
// another folder or fixes its permissions.
[[noreturn]] void fail_check(const std::string& what, int error) {
  throw InputError(what + ": " + std::strerror(error));
}

// A write that fails on the way (a full disk, a file-size limit, an I/O error):
// the output cannot be written, OutputError.
[[noreturn]] void fail_io(const std::string& what, int error) {
  throw OutputError(what + ": " + std::strerror(error));
}

// The absolute, normalized target without a trailing separator.
fs::path normalized(const fs::path& target) {
  fs::path clean = fs::absolute(target).lexically_normal();
  return clean.has_filename() ? clean : clean.parent_path();
}

bool has_twolink_version(const fs::path& summary) {
  std::error_code ec;
  if (!fs::is_regular_file(summary, ec)) return false;
  try {
    const auto j = nlohmann::json::parse(read_text(summary));
    return j.is_object() && j.contains("twolink_version");
  } catch (...) {
    return false;
  }
}

// A folder twolink wrote itself: its marker, or the summary of a plan folder or of
// the paper example's folder written before there were markers.
bool holds_twolink_files(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / kPlanMarker, ec) || has_twolink_version(dir / "summary.json") ||
         has_twolink_version(dir / "paper-61" / "summary.json");
}

bool pid_is_gone(long pid) {
  // pid 0 and negative pids name process groups: never a temporary of ours.
  if (pid <= 0 || pid > INT_MAX) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

void require_writable_folder(const fs::path& target, const fs::path& folder) {
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    fail_check("output folder " + quoted(target) + " cannot be written in " + quoted(folder),
               errno);
}

}  // namespace

bool is_twolink_folder(const fs::path& dir) {
  const fs::path clean = normalized(dir);
  return holds_twolink_files(clean) ||
         (clean.filename() == "figures" && holds_twolink_files(clean.parent_path()));
}

void check_output_folder(const fs::path& target, bool overwrite) {
  // The name as given: "", ".", "out/.." or "/" name no folder of its own to replace.
  std::string given = target.string();
  if (given.empty())
    throw InputError("output folder '' is empty: give the name of a folder of its own");
  while (given.size() > 1 && given.back() == '/') given.pop_back();
  const std::string last = fs::path(given).filename().string();
  const fs::path clean = normalized(target);
  if (last == "." || last == ".." || clean == clean.root_path())
    throw InputError("output folder " + quoted(target) +
                     " names no folder of its own (it ends in '.' or '..' or is the root): "
                     "refusing to replace it");
  std::error_code ec;
  const auto status = fs::symlink_status(clean, ec);
  if (ec && status.type() != fs::file_type::not_found)
    fail_check("output folder " + quoted(target) + " cannot be examined", ec.value());
  if (fs::is_symlink(status)) {
    const fs::path to = fs::read_symlink(clean, ec);
    if (!fs::exists(clean, ec))
      throw InputError("output folder " + quoted(target) + " is a dangling symbolic link (to " +
                       quoted(to) + ")");
    throw InputError("output folder " + quoted(target) + " is a symbolic link (to " + quoted(to) +
                     "): give the folder itself");
  }
  if (status.type() == fs::file_type::not_found) {
    // Missing parents are created: the nearest existing one must be a writable folder.
    fs::path ancestor = clean.parent_path();
    while (fs::symlink_status(ancestor, ec).type() == fs::file_type::not_found &&
           ancestor != ancestor.root_path())
      ancestor = ancestor.parent_path();
    if (!fs::is_directory(ancestor, ec))
      fail_check("output folder " + quoted(target) + " cannot be created: " + quoted(ancestor) +
                     " is not a folder",
                 ENOTDIR);
    require_writable_folder(target, ancestor);
    return;
  }
  if (!fs::is_directory(status))
    throw InputError("output " + quoted(target) + " exists and is not a folder");
  const auto entries = fs::directory_iterator(clean, ec);
  if (ec) fail_check("output folder " + quoted(target) + " cannot be read", ec.value());
  if (entries != fs::directory_iterator() && !overwrite) {
    if (!is_twolink_folder(clean))
      throw InputError("output folder " + quoted(target) +
                       " is not empty and not a twolink plan folder: refusing to replace it "
                       "(--overwrite replaces it anyway)");
    // A marker or an old summary.json does not make the user's own files twolink's.
    const std::vector<std::string> foreign = foreign_entries(clean);
    if (!foreign.empty()) {
      constexpr std::size_t kNamed = 8;  // a message line, not a listing of thousands
      std::string names;
      for (std::size_t i = 0; i < std::min(foreign.size(), kNamed); ++i)
        names += (i > 0 ? ", " : "") + foreign[i];
      if (foreign.size() > kNamed)
        names += " and " + std::to_string(foreign.size() - kNamed) + " more";
      throw InputError("output folder " + quoted(target) + " holds files twolink did not write (" +
                       names +
                       "): refusing to replace it; move them out, or pass --overwrite to "
                       "replace the folder and lose them");
    }
  }
  require_writable_folder(target, clean.parent_path());
  require_writable_folder(target, clean);  // its old content is removed
}

int remove_stale_temporaries(const fs::path& target) {
  const fs::path clean = normalized(target);
  const std::string name = clean.filename().string();
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(clean.parent_path(), ec)) {
    const std::string other = entry.path().filename().string();
    std::string digits;
    for (const char* tag : {".tmp-", ".old-"})
      if (other.rfind(name + tag, 0) == 0) digits = other.substr(name.size() + 5);
    // twolink's names only: TARGET.tmp-PID or TARGET.old-PID, PID in decimal.
    if (digits.empty() || digits.size() > 10 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    if (!pid_is_gone(std::stol(digits))) continue;
    std::error_code e;
    if (!entry.is_directory(e) || entry.is_symlink(e)) continue;
    if (!fs::exists(entry.path() / kTempMarker, e) && !holds_twolink_files(entry.path())) continue;
    if (fs::remove_all(entry.path(), e) != static_cast<std::uintmax_t>(-1) && !e) ++removed;
  }
  return removed;
}

namespace detail {

void replace_folder(const fs::path& fresh, const fs::path& target, bool exchange) {
  std::error_code ec;
  if (fs::symlink_status(target, ec).type() == fs::file_type::not_found) {
    if (::rename(fresh.c_str(), target.c_str()) != 0)
      fail_io("cannot move " + quoted(fresh) + " to " + quoted(target), errno);
    return;
  }
  if (exchange) {
    if (::renameat2(AT_FDCWD, fresh.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      fs::remove_all(fresh, ec);  // the old content; a leftover is removed by a later run
      return;
    }
    if (errno != EINVAL && errno != ENOSYS)
      fail_io("cannot exchange " + quoted(fresh) + " with " + quoted(target), errno);
  }
  // No RENAME_EXCHANGE here: two renames, not atomic (a kill between them leaves the
  // old folder at TARGET.old-PID and no target).
  const fs::path old = target.string() + ".old-" + std::to_string(::getpid());
  if (::rename(target.c_str(), old.c_str()) != 0)
    fail_io("cannot move " + quoted(target) + " aside", errno);
  if (::rename(fresh.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::rename(old.c_str(), target.c_str());
    fail_io("cannot move " + quoted(fresh) + " to " + quoted(target), error);
  }
  fs::remove_all(old, ec);
}

}  // namespace detail

void write_directory_atomically(const fs::path& target,
                                const std::function<void(const fs::path&)>& write, bool overwrite) {
  check_output_folder(target, overwrite);
  const fs::path clean = normalized(target);
  std::error_code ec;
  fs::create_directories(clean.parent_path(), ec);
  if (ec) fail_io("cannot create the folder " + quoted(clean.parent_path()), ec.value());
  remove_stale_temporaries(clean);

  const fs::path temporary = clean.string() + ".tmp-" + std::to_string(::getpid());
  if (fs::symlink_status(temporary, ec).type() != fs::file_type::not_found) {
    // Left by an earlier process with this PID, which is gone; only ever ours.
    if (!fs::exists(temporary / kTempMarker, ec) && !holds_twolink_files(temporary))
      throw InputError(quoted(temporary) + " exists and is not twolink's: remove it");
    fs::remove_all(temporary, ec);
  }
  if (!fs::create_directory(temporary, ec) || ec)
    fail_io("cannot create the folder " + quoted(temporary), ec ? ec.value() : EEXIST);
  try {
    write_text(temporary / kTempMarker, std::to_string(::getpid()) + "\n");
    write(temporary);
    write_text(temporary / kPlanMarker, std::string("twolink ") + kVersion + "\n");
    fs::remove(temporary / kTempMarker);  // the plan marker still tells it is ours
    detail::replace_folder(temporary, clean, true);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(temporary, ignored);
    throw;
  }
}

void write_text(const fs::path& file, const std::string& text) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail_io("cannot write " + quoted(file), errno);
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      fail_io("cannot write " + quoted(file), error);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // Some file systems (NFS) report a full disk only here. On Linux the descriptor
  // is closed even when close() is interrupted.
  if (::close(fd) != 0 && errno != EINTR) fail_io("cannot write " + quoted(file), errno);
}

std::string read_text(const fs::path& file, std::uintmax_t max_bytes, std::string_view what) {
  const std::string name = std::string(what) + " " + quoted(file);
  const auto too_large = [&](const std::string& size) {
    const std::string mib = max_bytes >= kMiB && max_bytes % kMiB == 0
                                ? " (" + std::to_string(max_bytes / kMiB) + " MiB)"
                                : "";
    return InputError(name + " " + size + ", more than the " + std::to_string(max_bytes) +
                      " bytes" + mib + " twolink reads from a " + std::string(what));
  };
  // stat first: a FIFO or a device is never opened, so nothing blocks or streams forever.
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0)
    throw InputError(name + " cannot be read: " + std::strerror(errno));
  const auto kind_of = [](mode_t mode) {
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a plain file";
  };
  if (S_ISDIR(st.st_mode)) throw InputError(name + " is a folder, not a file");
  if (!S_ISREG(st.st_mode))
    throw InputError(name + " is not a regular file (" + kind_of(st.st_mode) + ")");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw too_large("is " + std::to_string(st.st_size) + " bytes");
  // O_NONBLOCK: should the file have become a FIFO since stat, open does not wait.
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(name + " cannot be read: " + std::strerror(errno));
  struct stat opened {};
  if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
    ::close(fd);
    throw InputError(name + " is not a regular file");
  }
  // At most max_bytes + 1 bytes: a file growing while read cannot exhaust memory.
  std::string text;
  text.resize(static_cast<std::size_t>(
      std::min<std::uintmax_t>(static_cast<std::uintmax_t>(opened.st_size), max_bytes) + 1));
  std::size_t used = 0;
  for (;;) {
    if (used == text.size()) {
      if (used > max_bytes) break;
      text.resize(static_cast<std::size_t>(
          std::min<std::uintmax_t>(max_bytes + 1, std::uintmax_t{2} * used + 4096)));
    }
    const ssize_t n = ::read(fd, text.data() + used, text.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw InputError(name + " cannot be read: " + std::strerror(error));
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (used > max_bytes) throw too_large("grew while it was read");
  text.resize(used);
  return text;
}

}  // namespace twolink::io
