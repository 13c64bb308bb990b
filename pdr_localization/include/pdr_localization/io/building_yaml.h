// building.yaml, read and written by pdr_fusion's building_file.h (the live nodes read it too,
// so it sits in the lowest package they share); these are its names in pdr_localization::io.
#pragma once

#include "pdr_fusion/building/building_file.h"
#include "pdr_localization/building_constants.h"

namespace pdr_localization {
namespace io {

using pdr_fusion::building::BuildingFile;
using pdr_fusion::building::BuildingFileError;
using pdr_fusion::building::readBuildingYaml;
using pdr_fusion::building::writeBuildingYaml;

}  // namespace io
}  // namespace pdr_localization
