#pragma once
// The model's files: the physical tables (luts/data) and the preset atmospheres
// (luts/atmospheres/*.json), compiled into sky::model at build time so that an installed program
// reads no source tree. A folder named by $SKY_DATA_DIR (tables) or $SKY_ATMOSPHERE_DIR (presets)
// is read instead when set, to edit them without a rebuild.
#include <string>
#include <vector>

namespace sky::model {

// The text of a physical table file ("astm_g173.txt", ...). Throws std::runtime_error naming
// the file when neither the override folder nor the library has it.
std::string readDataTable(const std::string& file);

// Names of the preset atmospheres, sorted ("clear-sky-2016", "earth", "hazy-earth", "mars").
std::vector<std::string> presetNames();
// The JSON text of a preset; std::invalid_argument listing the names when it is unknown.
std::string readPresetText(const std::string& name);

}  // namespace sky::model
