#include "output_folder.hpp"

#include <filesystem>
#include <stdexcept>

namespace strata::apps {

namespace fs = std::filesystem;

void prepare_output_folder(const std::string& dir, const std::vector<std::string>& outputs,
                           bool force) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw std::runtime_error(dir + ": exists and is not a folder");
  }
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot make the output folder " + dir + ": " + ec.message());
  std::string found;
  for (const std::string& name : outputs) {
    if (fs::exists(fs::path(dir) / name, ec)) found += (found.empty() ? "" : ", ") + name;
  }
  if (!found.empty() && !force) {
    throw std::runtime_error(dir + " already holds a run (" + found +
                             "); give another --out or --force to replace it");
  }
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    for (const std::string& out : outputs) {
      if ((force && name == out) || name.rfind("." + out + ".tmp", 0) == 0) {
        doomed.push_back(entry.path());
        break;
      }
    }
  }
  if (ec) throw std::runtime_error("cannot list the output folder " + dir + ": " + ec.message());
  for (const fs::path& p : doomed) {
    fs::remove_all(p, ec);  // a file, or a folder such as explore's log/
    if (ec) {
      throw std::runtime_error("cannot remove " + p.string() + ": " + ec.message());
    }
  }
}

}  // namespace strata::apps
