#include "settle/io/atomic_write.h"

#include <filesystem>
#include <system_error>

#include "settle/error.h"

namespace settle {

void commitWrite(const std::string& path, bool ok) {
  namespace fs = std::filesystem;
  const std::string tmp = temporaryPath(path);
  std::error_code ec;
  if (!ok) {
    fs::remove(tmp, ec);
    throw Error(path + ": writing failed");
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw Error(path + ": cannot write: " + ec.message());
  }
}

}  // namespace settle
