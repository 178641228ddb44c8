// Where the repository's robot model files live. HTAMP_MODEL_DIR (environment) overrides the
// source tree's mjcf/ folder, so an installed binary or a test can point at another copy.
#pragma once

#include <string>

namespace htamp::geometry {

std::string model_dir();          // $HTAMP_MODEL_DIR if set and non-empty, else <source>/mjcf
std::string default_urdf_path();  // model_dir() + "/yumi.urdf"
std::string default_mjcf_path();  // model_dir() + "/yumi.xml" (robot + table + floor, loadable alone)

}  // namespace htamp::geometry
