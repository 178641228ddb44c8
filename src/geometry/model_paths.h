// Where the repository's robot model files live: the source tree's mjcf/ folder, unless the program
// points elsewhere at start (the htamp command does so from HTAMP_MODEL_DIR), so an installed binary or a
// test can use another copy.
#pragma once

#include <string>

namespace htamp::geometry {

void set_model_dir(std::string dir);  // empty: back to <source>/mjcf
std::string model_dir();              // the folder set, else <source>/mjcf
std::string default_urdf_path();      // model_dir() + "/yumi.urdf"
std::string default_mjcf_path();      // model_dir() + "/yumi.xml" (robot + table + floor, loadable alone)

}  // namespace htamp::geometry
