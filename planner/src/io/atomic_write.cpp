#include "settle/io/atomic_write.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <system_error>

#include "settle/error.h"

namespace settle {
namespace {

// A file nobody may write (test data, a result kept for reference): not replaced, though a move over it would
// succeed (it needs only the folder writable, and root may write anything).
bool writeProtected(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (ec || !fs::is_regular_file(s)) return false;
  return (s.permissions() & (fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write)) ==
         fs::perms::none;
}

}  // namespace

void commitWrite(const std::string& path, bool ok) {
  namespace fs = std::filesystem;
  const std::string tmp = temporaryPath(path);
  std::error_code ec;
  if (!ok) {
    fs::remove(tmp, ec);
    throw Error(path + ": writing failed");
  }
  if (writeProtected(path)) {
    fs::remove(tmp, ec);
    throw Error(path + ": cannot write: the file is read-only; not replaced");
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw Error(path + ": cannot write: " + ec.message());
  }
}

void writeFileAtomically(const std::string& text, const std::string& path) {
  const std::string tmp = temporaryPath(path);
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(path + ": cannot write (cannot create '" + tmp + "')");
  out << text;
  out.close();
  commitWrite(path, static_cast<bool>(out));
}

namespace {

namespace fs = std::filesystem;

// Why `folder` (existing or not) cannot take new files, or "" when it can.
std::string folderProblem(const fs::path& folder) {
  std::error_code ec;
  const fs::path shown = folder.empty() ? fs::path(".") : folder;
  if (!fs::exists(shown, ec)) return "folder " + shown.string() + " does not exist";
  if (!fs::is_directory(shown, ec)) return shown.string() + " is not a folder";
  if (::access(shown.c_str(), W_OK | X_OK) != 0) return "folder " + shown.string() + " is not writable";
  return "";
}

}  // namespace

void requireWritable(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path + ": cannot write: it is a folder");
  if (writeProtected(path)) throw Error(path + ": cannot write: the file is read-only; not replaced");
  const std::string problem = folderProblem(fs::path(path).parent_path());
  if (!problem.empty()) throw Error(path + ": cannot write: " + problem);
}

void requireCreatableFolder(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder: " + ec.message());
  if (fs::exists(p, ec) && !fs::is_directory(p, ec)) throw Error(dir + ": cannot create the folder: it is a file");
  while (!fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  const std::string problem = folderProblem(p);
  if (!problem.empty()) throw Error(dir + ": cannot create the folder: " + problem);
}

}  // namespace settle
