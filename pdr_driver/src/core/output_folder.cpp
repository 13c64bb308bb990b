#include "pdr_driver/output_folder.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace pdr_driver {

void createFolder(const std::string& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  // create_directories reports no error for a folder that is already there, and one for a file
  // of that name.
  if (ec) throw std::runtime_error(folder + ": cannot create the folder (" + ec.message() + ")");
}

void createParentFolder(const std::string& file) {
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  if (!parent.empty()) createFolder(parent.string());
}

bool createParentFolder(const std::string& file, std::string* error) {
  try {
    createParentFolder(file);
    return true;
  } catch (const std::runtime_error& e) {
    *error = e.what();
    return false;
  }
}

}  // namespace pdr_driver
