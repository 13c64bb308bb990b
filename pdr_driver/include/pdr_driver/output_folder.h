// The folders the tools' outputs go into, created when they are not there (with their parents),
// so that every tool takes an output in a new folder alike (./pdr offline --out DIR,
// ./pdr make-map --out new/dir/building.yaml, pdr_import IN new/dir/walk.bag, ...).
#pragma once

#include <string>

namespace pdr_driver {

// Creates `folder` and its missing parents. Throws std::runtime_error
// "<folder>: cannot create the folder (<reason>)" when it cannot (a part of it is a file, no
// permission).
void createFolder(const std::string& folder);

// createFolder() of the folder `file` is written into (nothing for a bare file name).
void createParentFolder(const std::string& file);
// The same, the error returned instead: false with *error set to the message.
bool createParentFolder(const std::string& file, std::string* error);

}  // namespace pdr_driver
