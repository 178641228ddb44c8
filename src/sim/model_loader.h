// Compiling MJCF text held in memory. MuJoCo 2.2's mj_loadXML reads a named file, so the text (and any file it
// includes) is placed in a virtual file system first: nothing is written to disk.
#pragma once

#include <string>
#include <vector>

#include "sim/mujoco_handle.h"

namespace htamp::sim {

struct MjcfFile {
  std::string name;      // as referenced by <include file="..."/>; no directory part
  std::string contents;
};

// Compiles `main` (with `includes` resolvable by name). Throws htamp::InputError naming `source_name` and
// carrying MuJoCo's own message when the XML does not compile.
ModelPtr compile_mjcf(const MjcfFile& main, const std::vector<MjcfFile>& includes = {},
                      const std::string& source_name = "");

// Reads a whole text file; throws htamp::InputError naming it when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace htamp::sim
