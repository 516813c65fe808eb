// Loading and validation of a BodyModel from its data files (body.yaml, joints.yaml, bones.yaml in one
// directory, e.g. data/bodies/am50), read through ped::config so every problem is reported with
// file:line:column and key path; all problems of all three files are reported together.
#pragma once

#include <string>
#include <vector>

#include "bodies/model.h"

namespace ped::bodies {

/// Texts of the three model files (for tests and inline models); `name_*` stand in for file names in messages.
struct BodyModelSources {
  std::string body, joints, bones;
  std::string name_body = "body.yaml", name_joints = "joints.yaml", name_bones = "bones.yaml";
  /// The data directory that bones.yaml's bone_data_file is relative to (load_body_model(): two levels above the
  /// model directory, data/bodies/<model>/ -> data/).
  std::string data_dir = PED_DATA_DIR;
};

/// Loads <dir>/body.yaml, <dir>/joints.yaml and <dir>/bones.yaml. Overrides "file:key.path=value", e.g.
/// "body:subject.mass_kg=80" or "joints:joints.knee.coordinates[0].range_deg=[-5, 130]", are applied to
/// the named file (body, joints or bones). Throws InputError listing every problem found.
BodyModel load_body_model(const std::string& dir, const std::vector<std::string>& overrides = {});

/// Same from texts.
BodyModel parse_body_model(const BodyModelSources& sources, const std::vector<std::string>& overrides = {});

/// The default AM50 model directory (PED_DATA_DIR/bodies/am50).
std::string am50_directory();

}  // namespace ped::bodies
