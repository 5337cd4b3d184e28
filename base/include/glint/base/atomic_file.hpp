// The one write discipline behind every file glint writes (docs/architecture.md,
// "Output files"): the bytes go to a temporary beside the target, the write is
// checked through close, the temporary is renamed over the target, and the
// temporaries of killed runs beside it are swept. A reader never sees a
// half-written file, a failed write (a full disk) leaves the target as it was,
// and every message names the user's path, never a temporary.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

struct WriteOptions {
  // The path messages name; empty: the target itself. A package's files are
  // written into a staging directory but reported under the package's path.
  std::filesystem::path shown_as;
  // Sweep the target's stale temporaries first (remove_stale_temporaries).
  // Off only where the directory is fresh (a package's staging directory).
  bool sweep = true;
};

// A set of output files written together, all or none. add() writes the
// file's temporary at once (checked through close), so only one file's bytes
// need to be in memory; commit() renames every temporary over its target. A
// set destroyed without commit() — a failed add(), an error or an exception
// in between — removes its temporaries and leaves every target untouched.
// (A rename failing after others succeeded, a directory made unwritable
// meanwhile, is reported; the files renamed already stay.)
class OutputSet {
 public:
  OutputSet() = default;
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  bool add(const std::filesystem::path& path, std::string_view bytes, std::string& error,
           const WriteOptions& options = {});
  bool commit(std::string& error);

 private:
  struct Pending {
    std::filesystem::path path, temporary, shown;
  };
  std::vector<Pending> pending_;
};

// One file: a set of one. On failure returns false and sets `error`; the
// destination is untouched and no temporary is left.
bool write_file_atomic(const std::filesystem::path& path, std::string_view bytes, std::string& error,
                       const WriteOptions& options = {});

// Moves the finished directory `staging` (a temporary_sibling of `target`)
// into place as `target` in one step: renameat2(RENAME_EXCHANGE) where the
// file system has it, else the old directory is moved aside, the new one
// in, and the old removed (a crash in between leaves the old one beside
// `target`, never a half-written `target`). On failure `staging` is removed
// and `error` names `shown` (empty: `target`).
bool swap_directory_into_place(const std::filesystem::path& staging, const std::filesystem::path& target,
                               std::string& error, const std::filesystem::path& shown = {});

// A unique temporary name beside `path`: `.<name>.glint-tmp-<pid>-...`.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

// Removes temporaries in `dir` left by processes that no longer run (a kill
// mid-write); `name_prefix` limits it to one target's temporaries.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& name_prefix = "");

}  // namespace glint
